# core/ground: a type-checked domain and problem to a grounded Task, with
# static folding, relaxed reachability and external functions (dlopen).
add_library(pddl_core_ground grounder.cc ground_compile.cc ground_effects.cc ground_reach.cc ground_values.cc external.cc)
target_include_directories(pddl_core_ground PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_ground PUBLIC pddl_core_typecheck pddl_core_task ${CMAKE_DL_LIBS})
# Where the project's own external-function libraries are built (domains/),
# searched last, so that `planner` finds them without flags.
target_compile_definitions(pddl_core_ground PRIVATE PDDL_DEFAULT_EXTERNAL_DIR="${CMAKE_BINARY_DIR}/domains")
