#include "planner/analysis/task_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/analysis_counts.h"
#include "planner/analysis/effect_blocks.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::Op;

bool is_constant(const core::NumExpr& e, double& value) {
  if (e.code.size() == 1 && e.code[0].op == Op::CONST) {
    value = e.code[0].value;
    return true;
  }
  return false;
}

// Bounds that a global constraint puts on single fluents: x op c, c op x.
void collect_bounds(const Condition& c, std::vector<Interval>& box) {
  if (c.kind == Condition::Kind::AND) {
    for (const Condition& k : c.kids) collect_bounds(k, box);
    return;
  }
  if (c.kind != Condition::Kind::COMPARE) return;
  std::int32_t x = -1;
  double v = 0.0;
  core::CmpOp op = c.comparison.op;
  if (auto f = single_fluent(c.comparison.lhs); f && is_constant(c.comparison.rhs, v)) {
    x = f->value();
  } else if (auto g = single_fluent(c.comparison.rhs); g && is_constant(c.comparison.lhs, v)) {
    x = g->value();
    // c op x  is  x op' c
    switch (op) {
      case core::CmpOp::LT: op = core::CmpOp::GT; break;
      case core::CmpOp::LE: op = core::CmpOp::GE; break;
      case core::CmpOp::GT: op = core::CmpOp::LT; break;
      case core::CmpOp::GE: op = core::CmpOp::LE; break;
      default: break;
    }
  } else {
    return;
  }
  Interval& b = box[static_cast<std::size_t>(x)];
  switch (op) {
    case core::CmpOp::LT: case core::CmpOp::LE: b.hi = std::min(b.hi, v); break;
    case core::CmpOp::GT: case core::CmpOp::GE: b.lo = std::max(b.lo, v); break;
    case core::CmpOp::EQ: b = intersect(b, Interval::point(v)); break;
    case core::CmpOp::NE: break;
  }
}

}  // namespace

std::vector<Interval> constraint_box(const core::Task& task) {
  ++analysis_counts().constraint_box;
  std::vector<Interval> box(task.numvar_names.size(), Interval::everything());
  for (const Condition& c : task.global_constraints) collect_bounds(c, box);
  return box;
}

std::vector<double> clock_rates(const core::Task& task) {
  ++analysis_counts().clock_rates;
  const std::size_t n = task.numvar_names.size();
  std::vector<double> rate(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<int> writers(n, 0);
  std::vector<bool> discrete(n, false);
  for (const core::Process& proc : task.processes) {
    const bool always = proc.precondition.kind == Condition::Kind::TRUE;
    for (const auto& r : proc.rates) {
      ++writers[r.var.index()];
      double v = 0.0;
      if (always && is_constant(r.rate, v)) rate[r.var.index()] = v;
      else discrete[r.var.index()] = true;  // not clock-like
    }
  }
  // Discrete effects and durative actions' continuous effects make a fluent
  // not clock-like too.
  const std::vector<bool> written = discretely_changed(task);
  for (std::size_t x = 0; x < n; ++x) discrete[x] = discrete[x] || written[x];
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous) discrete[r.var.index()] = true;
  for (std::size_t x = 0; x < n; ++x) {
    if (discrete[x] || writers[x] != 1) rate[x] = std::numeric_limits<double>::quiet_NaN();
  }
  return rate;
}

std::vector<std::size_t> sole_action_achievers(const core::Task& task, core::AtomId atom) {
  auto adds = [&](const std::vector<core::EffectSet>& sets) {
    return std::any_of(sets.begin(), sets.end(), [&](const core::EffectSet& es) { return contains(es.adds, atom); });
  };
  for (const auto& e : task.events)
    if (adds(e.effects)) return {};
  for (const auto& d : task.durative_actions)
    if (adds(d.start_effects) || adds(d.end_effects)) return {};
  for (const auto& te : task.timed_effects)
    if (contains(te.effect.adds, atom)) return {};
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < task.actions.size(); ++a)
    if (adds(task.actions[a].effects)) out.push_back(a);
  return out;
}

double goal_deadline(const core::Task& task, const std::vector<double>& rate, double horizon) {
  const std::size_t n = task.numvar_names.size();
  double deadline = horizon;
  for (core::AtomId goal : required_atoms(task.goal)) {
    if (task.initial_atoms[goal.index()]) continue;
    // The latest time any achiever allows.
    double latest = -std::numeric_limits<double>::infinity();
    for (std::size_t a : sole_action_achievers(task, goal)) {
      double by = std::numeric_limits<double>::infinity();
      for (const core::Comparison* cmp : top_level_comparisons(task.actions[a].precondition)) {
        for (std::size_t y = 0; y < n; ++y) {
          if (std::isnan(rate[y]) || rate[y] <= 0 || std::isnan(task.initial_values[y])) continue;
          auto b = bound_on(*cmp, static_cast<std::int32_t>(y), n);
          if (b && !b->lower) by = std::min(by, (b->root - task.initial_values[y]) / rate[y]);
        }
      }
      latest = std::max(latest, by);
    }
    if (latest > -std::numeric_limits<double>::infinity()) deadline = std::min(deadline, latest);
  }
  return deadline;
}

TaskBounds find_task_bounds(const core::Task& task, double horizon) {
  TaskBounds b;
  b.box = constraint_box(task);
  b.clock_rate = clock_rates(task);
  b.horizon = horizon;
  b.deadline = goal_deadline(task, b.clock_rate, horizon);
  b.clock_box = b.box;
  for (std::size_t x = 0; x < b.box.size(); ++x) {
    const double r = b.clock_rate[x];
    if (std::isnan(r) || std::isnan(task.initial_values[x])) continue;
    const double a = task.initial_values[x], end = a + r * b.deadline;
    b.clock_box[x] = intersect(b.clock_box[x], {std::min(a, end), std::max(a, end)});
  }
  return b;
}

bool metric_increments_nonnegative(const core::Task& task, const TaskBounds& bounds) {
  ++analysis_counts().metric_sign;
  if (!task.metric) return true;  // total time
  const auto& code = task.metric->expr.code;
  if (code.size() == 1 && code[0].op == Op::TIME) return task.metric->minimize;
  if (code.size() != 1 || code[0].op != Op::VAR) return false;
  const core::NumVarId m(code[0].index);
  const double sign = task.metric->minimize ? 1.0 : -1.0;  // the searched quantity is sign * m
  IntervalScratch scratch;
  IntervalContext ctx{bounds.clock_box, Interval{0.0, bounds.deadline}, Interval{0.0, bounds.horizon},
                      &task.externals};
  auto nonnegative = [&](const core::NumExpr& e, double s) {
    Interval v = evaluate_interval(e, ctx, scratch);
    return s > 0 ? v.lo >= 0.0 : v.hi <= 0.0;
  };
  for (const auto& p : task.processes)
    for (const auto& r : p.rates)
      if (r.var == m && !nonnegative(r.rate, sign)) return false;
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == m && !nonnegative(r.rate, sign)) return false;
  auto effects_ok = [&](const std::vector<core::EffectSet>& sets) {
    for (const auto& es : sets) {
      for (const auto& ne : es.numeric) {
        if (ne.var != m) continue;
        if (ne.op == core::AssignOp::INCREASE && nonnegative(ne.value, sign)) continue;
        if (ne.op == core::AssignOp::DECREASE && nonnegative(ne.value, -sign)) continue;
        return false;
      }
    }
    return true;
  };
  for (const auto& a : task.actions)
    if (!effects_ok(a.effects)) return false;
  for (const auto& e : task.events)
    if (!effects_ok(e.effects)) return false;
  for (const auto& d : task.durative_actions)
    if (!effects_ok(d.start_effects) || !effects_ok(d.end_effects)) return false;
  for (const auto& te : task.timed_effects)
    if (!effects_ok({te.effect})) return false;
  return true;
}

}  // namespace pddl::planner
