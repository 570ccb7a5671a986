# planner/heuristics: estimates of the metric cost still to pay, one to a
# file, behind the Heuristic interface; make_heuristic() is the factory that
# --heuristic and `auto` use. Reads planner/analysis, never planner/search.
add_library(pddl_planner_heuristics
  heuristic.cc
  progress_bound.cc
  stretch_cost.cc
  stretch_cost_threshold.cc
  stretch_schedule.cc
  kinematic_bound.cc
  time_relaxation.cc
  time_relaxation_layers.cc
  time_relaxation_reads.cc
  kinematic_time.cc
)
target_include_directories(pddl_planner_heuristics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pddl_planner_heuristics PUBLIC pddl_planner_analysis pddl_core_task)
