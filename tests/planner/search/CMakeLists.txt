# planner/search: A* against exhaustive enumeration on the small tasks, the rover end to end.
pddl_add_test(planner_optimality_test SOURCES optimality_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_rover_test SOURCES rover_test.cc LIBS pddl_planner)
pddl_add_test(planner_successors_test SOURCES successors_test.cc LIBS pddl_planner)
pddl_add_test(planner_bounded_test SOURCES bounded_test.cc LIBS pddl_planner)
pddl_add_test(planner_beam_test SOURCES beam_test.cc LIBS pddl_planner)
pddl_add_test(planner_weight_schedule_test SOURCES weight_schedule_test.cc LIBS pddl_planner)
pddl_add_test(planner_hda_test SOURCES hda_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_hda_rover_test SOURCES hda_rover_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_rover_options_test SOURCES rover_options_test.cc LIBS pddl_planner)
# The MPI search's wire format (only when CMake found MPI; mpi_wire needs no running MPI).
if(MPI_CXX_FOUND)
  pddl_add_test(planner_mpi_wire_test SOURCES mpi_wire_test.cc LIBS pddl_planner_search_mpi)
endif()
