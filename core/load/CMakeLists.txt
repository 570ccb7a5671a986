# core/load: domain and problem files to a Task in one call (parse, check,
# ground), reading inputs and writing outputs safely, the run limits, the
# exit codes of both tools and their shared main() wrapper.
find_package(Threads REQUIRED)

# The deadline, memory ceiling and signals of a run (a watchdog thread).
# Its own library: the planner's search reads it without the loader.
add_library(pddl_core_run_limits run_limits.cc)
target_include_directories(pddl_core_run_limits PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_run_limits PUBLIC Threads::Threads)

add_library(pddl_core_load load.cc input_file.cc output_file.cc)
target_include_directories(pddl_core_load PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_core_load PUBLIC pddl_core_ground pddl_parser pddl_core_run_limits)
