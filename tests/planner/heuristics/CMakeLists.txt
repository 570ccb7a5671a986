# planner/heuristics: each bound checked against exact costs to go.
pddl_add_rover_test(planner_kinematic_bound_test SOURCES kinematic_bound_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_stretch_schedule_test SOURCES stretch_schedule_test.cc LIBS pddl_planner)
pddl_add_test(planner_time_relaxation_test SOURCES time_relaxation_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_stretch_cost_test SOURCES stretch_cost_test.cc LIBS pddl_planner)
