#include "planner/heuristics/time_relaxation.h"

#include "planner/analysis/effect_blocks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pddl::planner {

namespace {

using core::Condition;
using core::Op;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxClosureRounds = 16;

// Fluents whose box can matter: read by a condition, or by the change of
// one that is. Others (the rover's charge and cost) are not tracked in the
// boxes at all, which saves evaluating their (costly) rates every layer.
std::vector<bool> needed_fluents(const core::Task& task) {
  std::vector<bool> needed(task.numvar_names.size(), false);
  auto read = [&](const core::NumExpr& e) {
    for (const core::Instr& in : e.code) {
      if (in.op == Op::VAR) needed[static_cast<std::size_t>(in.index)] = true;
    }
  };
  auto cond = [&](const Condition& c, auto&& self) -> void {
    if (c.kind == Condition::Kind::COMPARE) {
      read(c.comparison.lhs);
      read(c.comparison.rhs);
    }
    for (const Condition& k : c.kids) self(k, self);
  };
  auto sets = [&](const std::vector<core::EffectSet>& v) {
    for (const auto& es : v) cond(es.condition, cond);
  };
  for (const auto& a : task.actions) { cond(a.precondition, cond); sets(a.effects); }
  for (const auto& e : task.events) { cond(e.precondition, cond); sets(e.effects); }
  for (const auto& p : task.processes) cond(p.precondition, cond);
  for (const auto& d : task.durative_actions) {
    cond(d.at_start, cond); cond(d.over_all, cond); cond(d.at_end, cond);
    sets(d.start_effects); sets(d.end_effects);
    for (const auto& c : d.duration) read(c.bound);
  }
  for (const auto& ax : task.axioms) cond(ax.body, cond);
  cond(task.goal, cond);
  // Whatever changes a needed fluent is needed too.
  for (bool grew = true; grew;) {
    std::vector<bool> before = needed;
    auto feed = [&](core::NumVarId target, const core::NumExpr& e) {
      if (needed[target.index()]) read(e);
    };
    auto feed_sets = [&](const std::vector<core::EffectSet>& v) {
      for (const auto& es : v)
        for (const auto& ne : es.numeric) feed(ne.var, ne.value);
    };
    for (const auto& a : task.actions) feed_sets(a.effects);
    for (const auto& e : task.events) feed_sets(e.effects);
    for (const auto& p : task.processes)
      for (const auto& r : p.rates) feed(r.var, r.rate);
    for (const auto& d : task.durative_actions) {
      feed_sets(d.start_effects);
      feed_sets(d.end_effects);
      for (const auto& r : d.continuous) feed(r.var, r.rate);
    }
    for (const auto& te : task.timed_effects)
      for (const auto& ne : te.effect.numeric) feed(ne.var, ne.value);
    grew = needed != before;
  }
  return needed;
}

}  // namespace

TimeRelaxationHeuristic::TimeRelaxationHeuristic(const core::Task& task, const TaskFacts& facts,
                                                 const HeuristicOptions& options, bool layers)
    : task_(task), options_(options), layers_(layers), facts_(facts) {
  metric_kind_ = facts.metric_kind;
  accumulator_ = facts.accumulator;
  constraint_box_ = facts.bounds.box;
  clock_rate_ = facts.bounds.clock_rate;
  for (std::size_t p = 0; p < task.processes.size(); ++p)
    surely_active_.push_back(task.processes[p].precondition.kind == Condition::Kind::TRUE);
  needed_ = needed_fluents(task);
  index_readers();
  if (facts.progress) {
    mode_group_ = facts.progress->mode_group;
    progress_.emplace(task, facts, options.dt);
  }
  if (!facts.motions.empty()) {
    kinematic_.emplace(facts.motions, options.dt, options.horizon, required_atoms(task.goal));
    if (!kinematic_->active()) kinematic_.reset();
  }
  // One-shot operators apply once, at the first layer where they can, where
  // their numeric effects are constants c: then every real trajectory that
  // applies one later, z + c from then on, is the trajectory z shifted by c
  // from that first layer on, whose rates are rates at points of the box, so
  // the layers' enclosures hold it. (A value read off the box could be
  // larger later, so non-constant effects saturate as usual.)
  auto constant_effects = [&](const std::vector<core::EffectSet>& effects) {
    for (const auto& es : effects)
      for (const auto& ne : es.numeric)
        if (!ne.value.is_constant()) return false;
    return true;
  };
  for (std::size_t a = 0; a < task.actions.size(); ++a)
    once_actions_.push_back(facts.one_shot.actions[a] && constant_effects(task.actions[a].effects));
  for (std::size_t e = 0; e < task.events.size(); ++e)
    once_events_.push_back(facts.one_shot.events[e] && constant_effects(task.events[e].effects));
  for (std::size_t d = 0; d < task.durative_actions.size(); ++d)
    once_starts_.push_back(facts.one_shot.starts[d] && constant_effects(task.durative_actions[d].start_effects));
}

bool TimeRelaxationHeuristic::possible(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return can_true_[c.atom.index()];
    case Condition::Kind::NOT_ATOM: return can_false_[c.atom.index()];
    case Condition::Kind::COMPARE: {
      IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
      Interval l = evaluate_interval(c.comparison.lhs, ctx, scratch_);
      Interval r = evaluate_interval(c.comparison.rhs, ctx, scratch_);
      return possibly(l, c.comparison.op, r);
    }
    case Condition::Kind::AND:
      for (const Condition& k : c.kids) {
        if (!possible(k)) return false;
      }
      return true;
    case Condition::Kind::OR:
      for (const Condition& k : c.kids) {
        if (possible(k)) return true;
      }
      return false;
  }
  return true;
}

void TimeRelaxationHeuristic::apply(const core::EffectSet& es, bool& changed, bool once) {
  if (!possible(es.condition)) return;
  for (core::AtomId a : es.adds) {
    if (can_true_[a.index()]) continue;
    can_true_[a.index()] = changed = true;
    touched_atom(a.index());
  }
  for (core::AtomId a : es.dels) {
    if (can_false_[a.index()]) continue;
    can_false_[a.index()] = changed = true;
    touched_atom(a.index());
  }
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  for (const core::NumericEffect& ne : es.numeric) {
    std::size_t x = ne.var.index();
    if (!needed_[x]) continue;
    Interval v = evaluate_interval(ne.value, ctx, scratch_);
    Interval b = box_[x];
    switch (ne.op) {
      case core::AssignOp::ASSIGN: b = hull(b, v); break;
      case core::AssignOp::INCREASE:
      case core::AssignOp::DECREASE:
        if (once) {  // [OneShotOnce]: the value before or after the one application
          const double sign = ne.op == core::AssignOp::INCREASE ? 1.0 : -1.0;
          b = hull(b, Interval{b.lo + std::min(sign * v.lo, sign * v.hi), b.hi + std::max(sign * v.lo, sign * v.hi)});
          break;
        }
        if (ne.op == core::AssignOp::DECREASE) {
          if (v.hi > 0) b.lo = -kInf;
          if (v.lo < 0) b.hi = kInf;
          break;
        }
        // Applied as often as the relaxation likes: saturate.
        if (v.hi > 0) b.hi = kInf;
        if (v.lo < 0) b.lo = -kInf;
        break;
      case core::AssignOp::SCALE_UP:
      case core::AssignOp::SCALE_DOWN:
        if (!(v.lo == 1.0 && v.hi == 1.0)) b = Interval::everything();
        break;
    }
    b = intersect(b, constraint_box_[x]);
    if (!(b == box_[x])) {
      box_[x] = b;
      changed = true;
      touched_var(x);
    }
  }
}

void TimeRelaxationHeuristic::apply_all(const std::vector<core::EffectSet>& effects, bool& changed, bool one_shot,
                                        std::vector<bool>& used, std::size_t index) {
  if (one_shot) {
    if (used[index]) return;
    used[index] = changed = true;
  }
  for (const auto& es : effects) apply(es, changed, one_shot);
}

// The least ?duration the constraints allow over the current box.
double TimeRelaxationHeuristic::least_duration(const core::DurativeAction& d) {
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  double lo = 0.0;
  for (const core::DurationConstraint& c : d.duration) {
    if (c.op == core::CmpOp::EQ || c.op == core::CmpOp::GE || c.op == core::CmpOp::GT) {
      const double v = evaluate_interval(c.bound, ctx, scratch_).lo;
      if (!std::isnan(v)) lo = std::max(lo, v);
    }
  }
  return lo;
}

void TimeRelaxationHeuristic::closure(double time) {
  bool changed = false;
  while (next_timed_ < task_.timed_effects.size() &&
         task_.timed_effects[next_timed_].time <= time + 1e-9) {
    apply(task_.timed_effects[next_timed_].effect, changed);
    ++next_timed_;
  }
  // [IncrementalClosure] (time_relaxation_reads.cc): an operator is examined
  // only when something it reads changed since it was last examined.
  mark_changes();
  const std::size_t n_actions = task_.actions.size(), n_events = task_.events.size();
  auto take = [&](std::size_t op) {
    if (!dirty_[op]) return false;
    dirty_[op] = 0;
    return true;
  };
  std::vector<Interval> before;
  for (int round = 0; round < kMaxClosureRounds; ++round) {
    changed = false;
    if (round == kMaxClosureRounds - 1) before = box_;
    for (std::size_t a = 0; a < n_actions; ++a) {
      if (!take(a) || !possible(task_.actions[a].precondition)) continue;
      apply_all(task_.actions[a].effects, changed, once_actions_[a], used_actions_, a);
    }
    for (std::size_t e = 0; e < n_events; ++e) {
      if (!take(n_actions + e) || !possible(task_.events[e].precondition)) continue;
      apply_all(task_.events[e].effects, changed, once_events_[e], used_events_, e);
    }
    for (std::size_t d = 0; d < task_.durative_actions.size(); ++d) {
      const core::DurativeAction& da = task_.durative_actions[d];
      if (take(n_actions + n_events + d) && possible(da.at_start)) {
        if (!started_[d]) {
          started_[d] = changed = true;
          earliest_end_[d] = std::min(earliest_end_[d], time + least_duration(da));
        }
        apply_all(da.start_effects, changed, once_starts_[d], used_starts_, d);
      }
      // [EndsAfterDurations]
      if (started_[d] && earliest_end_[d] <= time + 1e-9 && possible(da.at_end)) {
        for (const auto& es : da.end_effects) apply(es, changed);
      }
    }
    if (!changed) return;
  }
  // No fixpoint within the budget: whatever still moves may move anywhere.
  for (std::size_t x = 0; x < box_.size(); ++x) {
    if (!(box_[x] == before[x])) box_[x] = constraint_box_[x];
  }
}

void TimeRelaxationHeuristic::set_clocks(double time, double width) {
  for (std::size_t x = 0; x < box_.size(); ++x) {
    double r = clock_rate_[x];
    if (std::isnan(r)) continue;
    double a = clock_origin_[x] + r * time, b = clock_origin_[x] + r * (time + width);
    box_[x] = {std::min(a, b), std::max(a, b)};
  }
}

// Rates of every fluent over the current box: exact for processes that always
// run, hull with 0 for those that may or may not.
void TimeRelaxationHeuristic::rates(std::vector<Interval>& out) {
  out.assign(box_.size(), Interval::point(0.0));
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  mark_changes();  // [IncrementalClosure]: a process's rates are re-evaluated when its inputs changed
  for (std::size_t p = 0; p < task_.processes.size(); ++p) {
    const core::Process& proc = task_.processes[p];
    Interval* cached = proc_rates_.data() + proc_rate_begin_[p];
    if (dirty_[first_process_op_ + p]) {
      dirty_[first_process_op_ + p] = 0;
      const bool sure = surely_active_[p];
      proc_on_[p] = sure || possible(proc.precondition);
      for (std::size_t k = 0; proc_on_[p] && k < proc.rates.size(); ++k) {
        if (!needed_[proc.rates[k].var.index()]) continue;
        Interval v = evaluate_interval(proc.rates[k].rate, ctx, scratch_);
        cached[k] = sure ? v : hull(v, Interval::point(0.0));
      }
    }
    if (!proc_on_[p]) continue;
    for (std::size_t k = 0; k < proc.rates.size(); ++k) {
      if (!needed_[proc.rates[k].var.index()]) continue;
      const Interval& v = cached[k];
      Interval& o = out[proc.rates[k].var.index()];
      o = {o.lo + v.lo, o.hi + v.hi};
    }
  }
  for (std::size_t d = 0; d < task_.durative_actions.size(); ++d) {
    if (!started_[d]) continue;
    for (const auto& r : task_.durative_actions[d].continuous) {
      if (!needed_[r.var.index()]) continue;
      Interval v = hull(evaluate_interval(r.rate, ctx, scratch_), Interval::point(0.0));
      Interval& o = out[r.var.index()];
      o = {o.lo + v.lo, o.hi + v.hi};
    }
  }
  for (Interval& o : out) {
    if (std::isnan(o.lo)) o.lo = -kInf;
    if (std::isnan(o.hi)) o.hi = kInf;
  }
}

double TimeRelaxationHeuristic::metric_rate_lower_bound() {
  if (metric_kind_ == MetricKind::TIME) return 1.0;
  if (metric_kind_ != MetricKind::ACCUMULATOR) return 0.0;
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  auto rate_lo = [&](const core::Process& proc) {
    double lo = 0.0;
    for (const auto& r : proc.rates) {
      if (r.var == accumulator_) lo += evaluate_interval(r.rate, ctx, scratch_).lo;
    }
    return std::isnan(lo) ? -kInf : lo;
  };
  double durative = 0.0;  // running durative actions may or may not add
  for (std::size_t d = 0; d < task_.durative_actions.size(); ++d) {
    if (!started_[d]) continue;
    for (const auto& r : task_.durative_actions[d].continuous) {
      if (r.var == accumulator_) durative += std::min(0.0, evaluate_interval(r.rate, ctx, scratch_).lo);
    }
  }
  if (mode_group_ < 0) {
    double sum = durative;
    for (std::size_t p = 0; p < task_.processes.size(); ++p) {
      const core::Process& proc = task_.processes[p];
      if (surely_active_[p]) sum += rate_lo(proc);
      else if (possible(proc.precondition)) sum += std::min(0.0, rate_lo(proc));
    }
    return sum;
  }
  // Exactly one member of the mode group holds: the least over the members.
  const AtomGroup& group = facts_.groups[static_cast<std::size_t>(mode_group_)];
  std::vector<bool> saved_true = can_true_, saved_false = can_false_;
  double best = kInf;
  for (core::AtomId m : group) {
    if (!saved_true[m.index()]) continue;
    for (core::AtomId o : group) {
      can_true_[o.index()] = o == m;
      can_false_[o.index()] = o != m;
    }
    double sum = durative;
    for (std::size_t p = 0; p < task_.processes.size(); ++p) {
      const core::Process& proc = task_.processes[p];
      if (surely_active_[p] || implied_by(proc.precondition, m)) sum += rate_lo(proc);
      else if (possible(proc.precondition)) sum += std::min(0.0, rate_lo(proc));
    }
    best = std::min(best, sum);
  }
  can_true_ = saved_true;
  can_false_ = saved_false;
  return best == kInf ? 0.0 : best;
}

}  // namespace pddl::planner
