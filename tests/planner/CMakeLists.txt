# planner/ tests, one folder per planner/ folder. The small exhaustive tasks
# (shuttle.h, cart.h) and the helpers (planner_test_util.h, task_lookup.h)
# are shared by all of them.
add_subdirectory(analysis)
add_subdirectory(heuristics)
add_subdirectory(search)
add_subdirectory(universal)
add_subdirectory(output)
