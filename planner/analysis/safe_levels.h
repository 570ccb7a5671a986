// Safe levels: when a dominance fluent can no longer matter.
//
// A higher-better fluent x (the rover's charge) is read only by tests of the
// form x >= K_i (charge >= c-min), changed by no discrete effect, and falls
// at most at rate r, the largest total decrease its processes and durative
// actions allow over the constraint box (states outside it are dead). Every
// plan reaches its goal by the goal deadline T (task_bounds.h). So at time t,
// a state with x >= max K_i + r (T - t) passes every test of x on every
// continuation that reaches a goal: its x no longer matters, and it
// dominates a state with the same key, no lower g and any x, not just a
// lower one. Lower-better fluents mirror this. The search uses it to merge
// states that the rover's two accumulators (charge and cost) would otherwise
// keep apart as a Pareto front.
#pragma once

#include <vector>

#include "core/task/task.h"
#include "planner/analysis/task_bounds.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

struct SafeLevel {
  bool known = false;
  double bound = 0.0;     // max K_i (higher-better) or min K_i (lower-better)
  double max_rate = 0.0;  // fastest change towards the bound
};

class SafeLevels {
 public:
  SafeLevels() = default;
  SafeLevels(const core::Task& task, const VariableRoles& roles, const TaskBounds& bounds);

  // Can x at `value` no longer fail a test before the deadline, from time t?
  bool safe(std::size_t x, double value, double time) const {
    if (x >= level_.size() || !level_[x].known) return false;
    const SafeLevel& l = level_[x];
    double margin = l.max_rate * std::max(0.0, deadline_ - time);
    return higher_[x] ? value >= l.bound + margin : value <= l.bound - margin;
  }
  bool any() const { return any_; }
  bool level_known(std::size_t x) const { return x < level_.size() && level_[x].known; }
  double deadline() const { return deadline_; }

 private:
  std::vector<SafeLevel> level_;
  std::vector<bool> higher_;
  double deadline_ = 0.0;
  bool any_ = false;
};

}  // namespace pddl::planner
