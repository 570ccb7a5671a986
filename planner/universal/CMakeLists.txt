# planner/universal: universal plans (docs/universal.md): every reachable
# state on the grid, its optimal cost to go and decision, written as a table
# (core/policy) and looked up.
add_library(pddl_planner_universal key_store.cc grid_spec.cc explore.cc cost_to_go.cc table_build.cc
  policy_query.cc samples.cc universal.cc)
target_include_directories(pddl_planner_universal PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(pddl_planner_universal PUBLIC pddl_planner_search pddl_core_policy pddl_core_load
  PRIVATE nlohmann_json::nlohmann_json)


