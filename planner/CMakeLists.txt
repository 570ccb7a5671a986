# planner/: discretised search over core's transition function; `planner`.
add_library(pddl_planner
  variable_roles.cc
  state_registry.cc
  successors.cc
  search.cc
  heuristic.cc
  interval.cc
  mutex_groups.cc
  time_relaxation.cc
  progress_bound.cc
  affine.cc
  task_bounds.cc
  safe_levels.cc
  time_shift.cc
  dwell_landmark.cc
  effect_blocks.cc
  kinematic_bound.cc
  stretch_schedule.cc
  plan_writer.cc
  plan_report.cc
  run.cc
)
target_include_directories(pddl_planner PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(pddl_planner PUBLIC pddl_core PRIVATE nlohmann_json::nlohmann_json)

add_executable(planner main.cc)
target_link_libraries(planner PRIVATE pddl_planner CLI11::CLI11)
