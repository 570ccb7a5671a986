# planner/analysis: facts about a grounded task, computed once per run
# (task_facts.h) and read by the search and the heuristics.
add_library(pddl_planner_analysis
  affine.cc
  interval.cc
  effect_blocks.cc
  mutex_groups.cc
  variable_roles.cc
  task_bounds.cc
  time_shift.cc
  safe_levels.cc
  dwell_landmark.cc
  kinematics/kinematic_chain.cc
  progress_facts.cc
  kinematics/motion.cc
  task_facts.cc
)
target_include_directories(pddl_planner_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_planner_analysis PUBLIC pddl_core_task)
