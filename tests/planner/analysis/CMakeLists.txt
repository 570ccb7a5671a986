# planner/analysis: the facts read off a task (roles, groups, landmarks, time shift, safe levels).
pddl_add_rover_test(planner_model_test SOURCES model_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_dwell_landmark_test SOURCES dwell_landmark_test.cc LIBS pddl_planner)
pddl_add_rover_test(planner_task_facts_test SOURCES task_facts_test.cc LIBS pddl_planner)
pddl_add_test(planner_shifted_starts_test SOURCES shifted_starts_test.cc LIBS pddl_planner)
