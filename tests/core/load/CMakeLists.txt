# core/load: reading inputs, writing outputs, option checks and run limits.
pddl_add_test(core_load_output_file_test SOURCES output_file_test.cc LIBS pddl_core_load)
pddl_add_test(core_load_input_file_test SOURCES input_file_test.cc LIBS pddl_core_load)
pddl_add_test(core_load_cli_checks_test SOURCES cli_checks_test.cc LIBS CLI11::CLI11 pddl_core_run_limits)
# The limits are process-wide: one binary, whose tests share one start.
pddl_add_test(core_load_run_limits_test SOURCES run_limits_test.cc LIBS pddl_core_run_limits)
