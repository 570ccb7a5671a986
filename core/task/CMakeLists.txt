# core/task: the grounded task (ids, Task, State), compiled expressions and
# the tolerances every comparison of the project uses.
add_library(pddl_core_task expression.cc)
target_include_directories(pddl_core_task PUBLIC ${PROJECT_SOURCE_DIR})
