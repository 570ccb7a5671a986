pddl_add_test(validator_plan_reader_test SOURCES plan_reader_test.cc LIBS pddl_validator)
pddl_add_test(validator_trace_test SOURCES trace_test.cc LIBS pddl_validator)
pddl_add_test(validator_report_test SOURCES report_test.cc LIBS pddl_validator)
pddl_add_rover_test(validator_check_test SOURCES check_test.cc LIBS pddl_validator)
pddl_add_test(validator_cli_test SOURCES validate_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(validator_cli_test validate)
target_compile_definitions(validator_cli_test PRIVATE VALIDATE_EXE="$<TARGET_FILE:validate>")
pddl_add_test(validator_corpus_check_test SOURCES corpus_check_test.cc LIBS pddl_validator)
# The closed loop over a universal plan (validator/policy_run.h); builds its
# tables with the planner's explorer.
pddl_add_test(validator_policy_run_test SOURCES policy_run_test.cc LIBS pddl_validator pddl_planner)
# Universal plans through `planner` and `validate` on the project's rover files.
pddl_add_rover_test(validator_policy_cli_test SOURCES policy_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(validator_policy_cli_test validate planner)
target_compile_definitions(validator_policy_cli_test PRIVATE VALIDATE_EXE="$<TARGET_FILE:validate>"
  PLANNER_EXE="$<TARGET_FILE:planner>")
# Issue #11: the powered descent's reach on the 1 s grid, in continuous time.
pddl_add_test(validator_descent_reach_test SOURCES descent_reach_test.cc LIBS pddl_validator)
