# core/typecheck: declared symbols and types of a parsed domain and problem.
add_library(pddl_core_typecheck typecheck.cc typecheck_declare.cc typecheck_symbols.cc typecheck_uses.cc)
target_include_directories(pddl_core_typecheck PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_typecheck PUBLIC pddl_parser)
