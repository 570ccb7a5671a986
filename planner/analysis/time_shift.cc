#include "planner/analysis/time_shift.h"

#include <cmath>
#include <map>
#include <optional>

#include "planner/analysis/analysis_counts.h"
#include "planner/analysis/effect_blocks.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/task_bounds.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::NumExpr;
using core::Op;

// An expression as (linear form in the shifted fluents) + (shift-free rest).
struct Lin {
  bool linear = true;             // false: S appears non-linearly
  std::map<std::int32_t, double> coef;
  bool is_const = false;
  double value = 0.0;
  bool free() const { return coef.empty(); }
};

class Analysis {
 public:
  Analysis(const core::Task& task, std::vector<double>& rate) : task_(task), rate_(rate) {}

  // nullopt: the expression reads the time.
  std::optional<Lin> linear(const NumExpr& e) const {
    std::vector<Lin> st;
    auto pop = [&]() { Lin l = std::move(st.back()); st.pop_back(); return l; };
    auto opaque = [&](std::size_t n) {  // a function of n operands
      Lin out;
      for (std::size_t i = 0; i < n; ++i) {
        Lin a = pop();
        if (!a.free() || !a.linear) out.linear = false;
        if (!a.free()) out.coef[-1] = 1;  // marks "reads S"
      }
      st.push_back(out);
    };
    for (const core::Instr& in : e.code) {
      switch (in.op) {
        case Op::CONST: st.push_back({true, {}, true, in.value}); break;
        case Op::VAR: {
          Lin l;
          if (rate_[static_cast<std::size_t>(in.index)] != 0.0) l.coef[in.index] = 1.0;
          st.push_back(l);
          break;
        }
        case Op::TIME: return std::nullopt;
        case Op::DURATION: st.push_back({}); break;
        case Op::ADD: case Op::SUB: {
          Lin b = pop(), a = pop();
          const double sign = in.op == Op::SUB ? -1.0 : 1.0;
          for (auto [x, k] : b.coef) a.coef[x] += sign * k;
          a.linear = a.linear && b.linear;
          a.value = a.value + sign * b.value;
          a.is_const = a.is_const && b.is_const;
          st.push_back(a);
          break;
        }
        case Op::NEG: {
          Lin a = pop();
          for (auto& [x, k] : a.coef) k = -k;
          a.value = -a.value;
          st.push_back(a);
          break;
        }
        case Op::MUL: case Op::DIV: {
          Lin b = pop(), a = pop();
          if (b.is_const && (in.op == Op::MUL || b.value != 0.0)) {
            const double f = in.op == Op::MUL ? b.value : 1.0 / b.value;
            for (auto& [x, k] : a.coef) k *= f;
            a.value *= f;
            st.push_back(a);
          } else if (a.is_const && in.op == Op::MUL) {
            for (auto& [x, k] : b.coef) k *= a.value;
            b.value *= a.value;
            st.push_back(b);
          } else {
            st.push_back(a);
            st.push_back(b);
            opaque(2);
          }
          break;
        }
        case Op::POW: case Op::ATAN2: opaque(2); break;
        case Op::MIN: case Op::MAX: case Op::EXTERNAL: opaque(in.arity); break;
        default: opaque(1); break;
      }
    }
    return st.empty() ? Lin{} : st.back();
  }

  // How much the expression grows per second of shift (it must be linear).
  double net(const Lin& l) const {
    double s = 0.0;
    for (auto [x, k] : l.coef) s += k * rate_[static_cast<std::size_t>(x)];
    return s;
  }

  bool reads_shifted(const NumExpr& e) const {
    for (const core::Instr& in : e.code)
      if (in.op == Op::VAR && rate_[static_cast<std::size_t>(in.index)] != 0.0) return true;
    return false;
  }

  // Every comparison of c: invariant under the shift, or (must_hold) only
  // harder to satisfy later.
  bool condition_ok(const Condition& c, bool must_hold, std::string& why) const {
    if (c.kind == Condition::Kind::COMPARE) {
      const core::Comparison& cmp = c.comparison;
      auto l = linear(cmp.lhs), r = linear(cmp.rhs);
      if (!l || !r) return fail(why, "a condition reads the time");
      if (l->free() && r->free()) return true;
      if (!l->linear || !r->linear) return fail(why, "a condition reads a clock non-linearly");
      const double moves = net(*l) - net(*r);  // change of lhs - rhs per second of shift
      if (std::fabs(moves) <= 1e-12) return true;
      if (!must_hold) return fail(why, "an event, process or effect condition depends on when it is checked");
      bool harder = ((cmp.op == core::CmpOp::LE || cmp.op == core::CmpOp::LT) && moves > 0) ||
                    ((cmp.op == core::CmpOp::GE || cmp.op == core::CmpOp::GT) && moves < 0);
      return harder || fail(why, "a precondition gets easier later");
    }
    for (const Condition& k : c.kids)
      if (!condition_ok(k, must_hold, why)) return false;
    return true;
  }

  static bool fail(std::string& why, const char* reason) {
    if (why.empty()) why = reason;
    return false;
  }

 private:
  const core::Task& task_;
  std::vector<double>& rate_;
};

// Splits postfix code ending in a binary operator into its two operands.
bool split_binary(const NumExpr& e, NumExpr& left, NumExpr& right) {
  const std::size_t n = e.code.size();
  if (n < 3) return false;
  std::vector<int> depth(n);
  int d = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Instr& in = e.code[i];
    switch (in.op) {
      case Op::CONST: case Op::VAR: case Op::TIME: case Op::DURATION: d += 1; break;
      case Op::ADD: case Op::SUB: case Op::MUL: case Op::DIV: case Op::POW: case Op::ATAN2: d -= 1; break;
      case Op::MIN: case Op::MAX: case Op::EXTERNAL: d += 1 - static_cast<int>(in.arity); break;
      default: break;
    }
    depth[i] = d;
  }
  // The left operand ends at the last point (before the operator) where one
  // value is on the stack.
  for (std::size_t k = n - 2; k-- > 0;) {
    if (depth[k] == 1) {
      left.code.assign(e.code.begin(), e.code.begin() + static_cast<std::ptrdiff_t>(k + 1));
      right.code.assign(e.code.begin() + static_cast<std::ptrdiff_t>(k + 1), e.code.end() - 1);
      return true;
    }
  }
  return false;
}

// Does the rate not decrease under the shift? Recognised: shift-free
// expressions; c * e with a constant c > 0 and e recognised; num / den with
// num shift-free and non-negative and den linear in S, non-negative, and
// falling with the shift (the rover's P^2 / (t-max - clock)).
bool grows_with_shift(const NumExpr& e, const Analysis& an, const IntervalContext& ctx,
                      IntervalScratch& scratch) {
  if (!an.reads_shifted(e)) return true;
  NumExpr left, right;
  if (!split_binary(e, left, right)) return false;
  const Op op = e.code.back().op;
  if (op == Op::MUL) {
    if (left.is_constant() && left.code[0].value > 0) return grows_with_shift(right, an, ctx, scratch);
    if (right.is_constant() && right.code[0].value > 0) return grows_with_shift(left, an, ctx, scratch);
    return false;
  }
  if (op != Op::DIV || an.reads_shifted(left)) return false;
  auto den = an.linear(right);
  if (!den || !den->linear || !(an.net(*den) < 0)) return false;
  return evaluate_interval(left, ctx, scratch).lo >= 0.0 && evaluate_interval(right, ctx, scratch).lo >= 0.0;
}

}  // namespace

namespace {

// The conditions of the task: those the rest of the task reacts to (events,
// processes, effect conditions, axioms) and those that must hold (action
// preconditions, global constraints, the goal).
struct TaskConditions {
  std::vector<const Condition*> reactive, must_hold;
};

TaskConditions task_conditions(const core::Task& task) {
  TaskConditions c;
  for (const auto& a : task.actions) {
    c.must_hold.push_back(&a.precondition);
    for (const auto& e : a.effects) c.reactive.push_back(&e.condition);
  }
  for (const auto& e : task.events) {
    c.reactive.push_back(&e.precondition);
    for (const auto& es : e.effects) c.reactive.push_back(&es.condition);
  }
  for (const auto& p : task.processes) c.reactive.push_back(&p.precondition);
  for (const auto& d : task.durative_actions) {
    for (const Condition* k : {&d.at_start, &d.over_all, &d.at_end}) c.must_hold.push_back(k);
    for (const auto* list : {&d.start_effects, &d.end_effects})
      for (const auto& e : *list) c.reactive.push_back(&e.condition);
  }
  for (const auto& ax : task.axioms) c.reactive.push_back(&ax.body);
  for (const auto& gc : task.global_constraints) c.must_hold.push_back(&gc);
  c.must_hold.push_back(&task.goal);
  return c;
}

// Fills companion[y] with the clock rate of every fluent y compared with a
// clock (0: none). False when a comparison mixes clocks of different rates.
bool find_companions(const Condition& c, const std::vector<double>& rate, const std::vector<double>& clocks,
                     std::vector<double>& companion) {
  if (c.kind != Condition::Kind::COMPARE) {
    for (const Condition& k : c.kids)
      if (!find_companions(k, rate, clocks, companion)) return false;
    return true;
  }
  double clock_rate = 0.0;
  std::vector<std::int32_t> others;
  for (const NumExpr* side : {&c.comparison.lhs, &c.comparison.rhs}) {
    for (const core::Instr& in : side->code) {
      if (in.op != Op::VAR) continue;
      const double r = rate[static_cast<std::size_t>(in.index)];
      if (r > 0 && !std::isnan(clocks[static_cast<std::size_t>(in.index)])) {
        if (clock_rate != 0.0 && clock_rate != r) return false;
        clock_rate = r;
      } else {
        others.push_back(in.index);
      }
    }
  }
  if (clock_rate == 0.0) return true;
  for (std::int32_t y : others) {
    double& c_rate = companion[static_cast<std::size_t>(y)];
    if (c_rate != 0.0 && c_rate != clock_rate) return false;
    c_rate = clock_rate;
  }
  return true;
}

// Discrete effects may not read a shifted fluent or the time, nor reset a
// shifted fluent: only increase or decrease one by a constant.
bool effects_keep_the_shift(const core::Task& task, const Analysis& an, const std::vector<double>& rate) {
  auto ok = [&](const core::EffectSet& es) {
    for (const core::NumericEffect& ne : es.numeric) {
      if (an.reads_shifted(ne.value) || !an.linear(ne.value)) return false;
      if (rate[ne.var.index()] != 0.0 &&
          (ne.op == core::AssignOp::ASSIGN || ne.op == core::AssignOp::SCALE_UP ||
           ne.op == core::AssignOp::SCALE_DOWN || !ne.value.is_constant())) {
        return false;
      }
    }
    return true;
  };
  for (const auto& a : task.actions)
    for (const auto& e : a.effects)
      if (!ok(e)) return false;
  for (const auto& ev : task.events)
    for (const auto& e : ev.effects)
      if (!ok(e)) return false;
  for (const auto& d : task.durative_actions) {
    for (const auto* list : {&d.start_effects, &d.end_effects})
      for (const auto& e : *list)
        if (!ok(e)) return false;
    // A duration that read the time or a clock would make when an instance
    // ends depend on when it started.
    for (const auto& dc : d.duration)
      if (an.reads_shifted(dc.bound) || !an.linear(dc.bound)) return false;
  }
  return true;
}

// Rates are shift-free, except the accumulator's, which may only grow with
// the shift. Empty when they are; else the reason.
std::string rates_keep_the_shift(const core::Task& task, const Analysis& an, std::int32_t accumulator,
                                 const TaskBounds& bounds) {
  IntervalScratch scratch;
  IntervalContext ctx{bounds.clock_box, Interval::everything(), Interval::everything(), &task.externals};
  std::vector<const core::ContinuousEffect*> all;
  for (const auto& p : task.processes)
    for (const auto& r : p.rates) all.push_back(&r);
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous) all.push_back(&r);
  for (const core::ContinuousEffect* r : all) {
    if (!an.linear(r->rate)) return "a rate reads the time";
    if (!an.reads_shifted(r->rate)) continue;
    if (r->var.value() != accumulator) return "a rate other than the metric's reads a clock";
    if (!grows_with_shift(r->rate, an, ctx, scratch)) {
      return "the metric's rate may fall with the shift (only c * numerator / falling denominator is recognised)";
    }
  }
  return "";
}

// The metric's accumulator (-1 for total time), or a reason the metric
// rules the shift out.
std::string shift_metric(const core::Task& task, const VariableRoles& roles, std::int32_t& accumulator) {
  accumulator = -1;
  if (!task.metric) return "";
  const auto& code = task.metric->expr.code;
  if (!task.metric->minimize) return "the metric is maximised";
  if (auto f = single_fluent(task.metric->expr); f && roles.role[f->index()] == VarRole::METRIC_ONLY) {
    accumulator = f->value();
  } else if (!(code.size() == 1 && code[0].op == Op::TIME)) {
    return "the metric is not an accumulator or total-time";
  }
  return "";
}

}  // namespace

TimeShift find_time_shift(const core::Task& task, const VariableRoles& roles, const TaskBounds& bounds) {
  ++analysis_counts().time_shift;
  TimeShift out;
  const std::size_t n = task.numvar_names.size();
  auto off = [&](const std::string& why) {
    out.enabled = false;
    out.why_not = why;
    out.rate.assign(n, 0.0);
    return out;
  };
  if (!task.timed_effects.empty()) return off("timed effects happen at absolute times");
  std::int32_t accumulator = -1;
  if (std::string why = shift_metric(task, roles, accumulator); !why.empty()) return off(why);

  // The shifted fluents: clocks, then what is compared with them.
  const std::vector<double>& clocks = bounds.clock_rate;
  out.rate.assign(n, 0.0);
  for (std::size_t x = 0; x < n; ++x)
    if (!std::isnan(clocks[x]) && clocks[x] > 0) out.rate[x] = clocks[x];
  const TaskConditions conditions = task_conditions(task);
  std::vector<double> companion(n, 0.0);
  for (const auto* list : {&conditions.reactive, &conditions.must_hold})
    for (const Condition* c : *list)
      if (!find_companions(*c, out.rate, clocks, companion)) return off("a comparison mixes clocks of different rates");
  // Companions change only by constant steps, and not continuously.
  const std::vector<bool> continuous = continuously_changed(task);
  for (std::size_t y = 0; y < n; ++y) {
    if (companion[y] == 0.0) continue;
    if (static_cast<std::int32_t>(y) == accumulator || continuous[y]) {
      return off("a fluent compared with a clock changes continuously");
    }
    out.rate[y] = companion[y];
  }
  Analysis an(task, out.rate);
  if (!effects_keep_the_shift(task, an, out.rate)) {
    return off("an effect reads the time or a clock, or resets a shifted fluent");
  }
  std::string why;
  for (const Condition* c : conditions.reactive)
    if (!an.condition_ok(*c, false, why)) return off(why);
  for (const Condition* c : conditions.must_hold)
    if (!an.condition_ok(*c, true, why)) return off(why);
  if (std::string w = rates_keep_the_shift(task, an, accumulator, bounds); !w.empty()) return off(w);
  out.enabled = true;
  return out;
}

}  // namespace pddl::planner
