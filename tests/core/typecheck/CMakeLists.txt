# core/typecheck: located type errors and tolerated untidy input.
pddl_add_test(core_typecheck_test SOURCES typecheck_test.cc LIBS pddl_core)
pddl_add_test(core_typecheck_lenient_test SOURCES lenient_test.cc LIBS pddl_core)
