# core/load: domain and problem files to a Task in one call (parse, check,
# ground), the exit codes of both tools and their shared main() wrapper.
add_library(pddl_core_load load.cc)
target_include_directories(pddl_core_load PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_load PUBLIC pddl_core_ground pddl_parser)
