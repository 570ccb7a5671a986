# core/policy: universal plans as both tools read them: the planner's grid
# and the canonical key of a state on it, the packed key layout, the table
# file (header, checksum, reader, writer, JSON export), the lookup and the
# perturbed starts of a closed-loop run.
add_library(pddl_core_policy grid.cc key_packer.cc task_digest.cc policy_table.cc table_json.cc state_json.cc lookup.cc)
target_include_directories(pddl_core_policy PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(pddl_core_policy PUBLIC pddl_core_sim nlohmann_json::nlohmann_json)
