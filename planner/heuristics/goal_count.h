// Goal counting: how many top-level goal conjuncts do not hold yet. Not
// admissible (its unit is conjuncts, not metric cost); used only by the
// satisficing mode (greedy best-first search), where any guidance helps.
#pragma once

#include "core/task/expression.h"
#include "planner/heuristics/heuristic.h"

namespace pddl::planner {

class GoalCountHeuristic final : public Heuristic {
 public:
  explicit GoalCountHeuristic(const core::Task& task) : task_(task) {}
  double estimate(const core::State& s) override {
    core::EvalContext ctx{s.values, s.time, 0.0, &task_.externals};
    const core::Condition& goal = task_.goal;
    if (goal.kind != core::Condition::Kind::AND) return core::holds(goal, s.atoms, ctx) ? 0.0 : 1.0;
    double unmet = 0.0;
    for (const core::Condition& c : goal.kids) {
      if (!core::holds(c, s.atoms, ctx)) unmet += 1.0;
    }
    return unmet;
  }
  bool admissible() const override { return false; }
  std::string name() const override { return "goal-count"; }

 private:
  const core::Task& task_;
};

}  // namespace pddl::planner
