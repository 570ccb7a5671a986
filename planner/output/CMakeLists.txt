# planner/output: what the planner writes: the plan in VAL's format (with
# same-instant steps spaced so VAL reads them as the search did) and the
# per-second report.
add_library(pddl_planner_output
  plan_writer.cc
  plan_report.cc
)
target_include_directories(pddl_planner_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_planner_output PUBLIC pddl_planner_search pddl_planner_analysis pddl_core_sim)
