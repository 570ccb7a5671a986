# planner/output: plans written for VAL.
pddl_add_rover_test(planner_plan_writer_test SOURCES plan_writer_test.cc LIBS pddl_planner)
