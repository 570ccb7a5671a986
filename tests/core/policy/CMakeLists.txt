# core/policy: the grid key, the packed layout, the table file and its
# checks, states as JSON and perturbations.
pddl_add_test(core_policy_key_test SOURCES key_test.cc LIBS pddl_core)
pddl_add_test(core_policy_table_test SOURCES table_test.cc LIBS pddl_core)
pddl_add_test(core_policy_state_json_test SOURCES state_json_test.cc LIBS pddl_core)
