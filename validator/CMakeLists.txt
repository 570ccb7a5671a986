# validator/: replays a plan through core's simulator in continuous time.
# Reading plans, the report model and trace/plot output need no core; the
# checking (check.cc) and the trace/plot of a checked plan (plot_plan.cc) do.
add_library(pddl_validator
  plan_reader.cc
  report.cc
  trace.cc
  check.cc
  check_hints.cc
  plot_plan.cc
  step_limits.cc
  policy_run.cc
  policy_report.cc
)
target_include_directories(pddl_validator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_validator PUBLIC pddl_core pddl_parser nlohmann_json::nlohmann_json)

# validate DOMAIN PROBLEM PLAN [options]
add_executable(validate main.cc)
target_link_libraries(validate PRIVATE pddl_validator CLI11::CLI11)
