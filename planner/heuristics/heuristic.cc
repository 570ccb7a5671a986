#include "planner/heuristics/heuristic.h"

#include "planner/heuristics/goal_count.h"
#include "planner/heuristics/time_relaxation.h"

namespace pddl::planner {

std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const core::Task& task,
                                          const TaskFacts& facts, const HeuristicOptions& options) {
  if (name == "blind") return std::make_unique<BlindHeuristic>();
  if (name == "goal-count") return std::make_unique<GoalCountHeuristic>(task);
  if (name == "trr") return std::make_unique<TimeRelaxationHeuristic>(task, facts, options);
  if (name == "progress") return std::make_unique<TimeRelaxationHeuristic>(task, facts, options, false);
  if (name == "auto") {
    // The layers cost more than they add where the progress bound applies
    // (the rover: 3x the time for 2% fewer states); elsewhere they are the
    // only informed part.
    auto progress = std::make_unique<TimeRelaxationHeuristic>(task, facts, options, false);
    if (progress->has_progress_bound()) return progress;
    return std::make_unique<TimeRelaxationHeuristic>(task, facts, options);
  }
  return nullptr;
}

}  // namespace pddl::planner
