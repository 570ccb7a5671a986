#include "planner/analysis/safe_levels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/analysis_counts.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/task_bounds.h"

namespace pddl::planner {

namespace {

using core::Condition;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every comparison reading x in `c` must bound x from the preferred side by
// a constant; fills the tightest bound. False when one does not.
bool collect_tests(const Condition& c, std::int32_t x, std::size_t n, bool higher, double& bound) {
  if (c.kind == Condition::Kind::COMPARE) {
    if (!reads_var(c.comparison.lhs, x) && !reads_var(c.comparison.rhs, x)) return true;
    auto b = bound_on(c.comparison, x, n);
    if (!b || b->lower != higher) return false;
    bound = higher ? std::max(bound, b->root) : std::min(bound, b->root);
    return true;
  }
  return std::all_of(c.kids.begin(), c.kids.end(),
                     [&](const Condition& k) { return collect_tests(k, x, n, higher, bound); });
}

}  // namespace

SafeLevels::SafeLevels(const core::Task& task, const VariableRoles& roles, const TaskBounds& bounds) {
  ++analysis_counts().safe_levels;
  const std::size_t n = task.numvar_names.size();
  level_.assign(n, SafeLevel{});
  higher_.assign(n, false);
  deadline_ = bounds.deadline;
  if (!std::isfinite(deadline_)) return;
  const std::vector<Interval>& box = bounds.box;
  const std::vector<bool> discrete = discretely_changed(task);
  IntervalScratch scratch;
  IntervalContext ctx{box, Interval::everything(), Interval::everything(), &task.externals};
  for (std::size_t x = 0; x < n; ++x) {
    const VarRole role = roles.role[x];
    if (role != VarRole::HIGHER_BETTER && role != VarRole::LOWER_BETTER) continue;
    if (discrete[x]) continue;
    const bool higher = role == VarRole::HIGHER_BETTER;
    const auto xi = static_cast<std::int32_t>(x);
    double bound = higher ? -kInf : kInf;
    bool ok = true;
    auto test = [&](const Condition& c) { ok = ok && collect_tests(c, xi, n, higher, bound); };
    for (const auto& a : task.actions) test(a.precondition);
    for (const auto& e : task.events) test(e.precondition);
    for (const auto& p : task.processes) test(p.precondition);
    for (const auto& d : task.durative_actions) {
      test(d.at_start);
      test(d.over_all);
      test(d.at_end);
    }
    for (const auto& ax : task.axioms) test(ax.body);
    for (const auto& gc : task.global_constraints) test(gc);
    test(task.goal);
    if (!ok || !std::isfinite(bound)) continue;
    // The fastest total change towards the bound: every process and
    // durative effect at its worst at once.
    double rate = 0.0;
    auto add = [&](const core::ContinuousEffect& r) {
      if (r.var.index() != x) return;
      Interval v = evaluate_interval(r.rate, ctx, scratch);
      rate += higher ? std::max(0.0, -v.lo) : std::max(0.0, v.hi);
    };
    for (const auto& p : task.processes)
      for (const auto& r : p.rates) add(r);
    for (const auto& d : task.durative_actions)
      for (const auto& r : d.continuous) add(r);
    if (!std::isfinite(rate)) continue;
    level_[x] = {true, bound, rate};
    higher_[x] = higher;
    any_ = true;
  }
}

}  // namespace pddl::planner
