// Estimates of the metric cost still to pay from a state to a goal state.
//
// The optimal search (A*) needs admissible estimates: never above the true
// cheapest remaining cost on the discretised model. Each heuristic says in
// its own comment why it is admissible; tests/planner checks it against
// exhaustive search on small tasks. Returning +infinity means "no goal
// state is reachable from here" and prunes the state; it must be proven.
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"

namespace pddl::planner {

inline constexpr double kDeadEnd = std::numeric_limits<double>::infinity();

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual double estimate(const core::State& s) = 0;
  virtual bool admissible() const = 0;
  virtual std::string name() const = 0;
};

// 0 everywhere: admissible because metric increments are checked to be
// non-negative along every transition (search.cc), so no remaining cost is
// below 0.
class BlindHeuristic final : public Heuristic {
 public:
  double estimate(const core::State&) override { return 0.0; }
  bool admissible() const override { return true; }
  std::string name() const override { return "blind"; }
};

struct HeuristicOptions {
  double dt = 1.0;
  double horizon = 3600.0;
  bool minimize = true;
  bool layer_jumps = true;  // trr: take layers with no discrete change several at a time
};

// Names: "blind", "trr" (time-relaxed reachability plus the progress bound,
// admissible), "progress" (the progress bound alone: cheaper, admissible),
// "auto" ("progress" where the progress bound applies, else "trr"),
// "goal-count" (inadmissible, for the satisficing mode). nullptr for an
// unknown name.
// The heuristics read the facts of analysis/task_facts.h, which must outlive
// them.
std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const core::Task& task,
                                          const TaskFacts& facts, const HeuristicOptions& options);

}  // namespace pddl::planner
