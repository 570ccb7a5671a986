# core/: what a PDDL+ text means. Depends on parser/ only. One library per
# folder, each declaring what it needs, so that a layering mistake inside
# core fails at link time too:
#   task/       the grounded task, states, compiled expressions, tolerances
#   typecheck/  symbols and types of a parsed domain and problem (parser/)
#   ground/     grounding into a Task, external functions (typecheck/, task/)
#   sim/        the one simulator, its integrators, plan replay (task/)
#   load/       files to Task in one call, exit codes, CLI glue (ground/)
#   policy/     universal plans: grid keys, the table file, lookup (sim/)
add_subdirectory(task)
add_subdirectory(typecheck)
add_subdirectory(ground)
add_subdirectory(sim)
add_subdirectory(load)
add_subdirectory(policy)

# Everything core offers, for the planner, the validator and the tests.
add_library(pddl_core INTERFACE)
target_link_libraries(pddl_core INTERFACE pddl_core_task pddl_core_typecheck pddl_core_ground
  pddl_core_sim pddl_core_load pddl_core_policy)
