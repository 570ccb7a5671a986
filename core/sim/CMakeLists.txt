# core/sim: the one PDDL+ simulator (happenings, event cascades, processes,
# durative actions), its integrators, and the replay of a plan through it.
add_library(pddl_core_sim simulator.cc time_passing.cc near_tie.cc sim_eval.cc integrator.cc taylor.cc describe.cc replay.cc)
target_include_directories(pddl_core_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_sim PUBLIC pddl_core_task)
