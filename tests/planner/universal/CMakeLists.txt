# planner/universal: universal plans against exhaustive enumeration on small
# tasks, the table file and its queries, the rover on a tiny trip.
pddl_add_test(planner_universal_test SOURCES universal_test.cc LIBS pddl_planner)
