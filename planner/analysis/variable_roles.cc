#include "planner/analysis/variable_roles.h"

#include "planner/analysis/analysis_counts.h"

#include <algorithm>
#include <vector>

namespace pddl::planner {

namespace {

using core::Condition;
using core::NumExpr;
using core::Op;

// How an expression depends on one fluent x.
enum class Dep : std::uint8_t { NONE, INC, DEC, UNKNOWN };

Dep flip(Dep d) {
  if (d == Dep::INC) return Dep::DEC;
  if (d == Dep::DEC) return Dep::INC;
  return d;
}

Dep combine(Dep a, Dep b) {
  if (a == Dep::NONE) return b;
  if (b == Dep::NONE) return a;
  return a == b ? a : Dep::UNKNOWN;
}

struct Mono {
  Dep dep = Dep::NONE;
  bool is_const = false;
  double value = 0.0;
};

Dep scale(Dep d, double factor) {
  if (factor == 0.0) return Dep::NONE;
  return factor > 0 ? d : flip(d);
}

// Monotonicity of `e` in fluent `x`, by interpreting the postfix code on
// abstract values. Sound but incomplete: anything not linear-looking in x is
// UNKNOWN.
Dep dependence(const NumExpr& e, std::int32_t x) {
  std::vector<Mono> st;
  auto pop = [&]() { Mono m = st.back(); st.pop_back(); return m; };
  for (const core::Instr& in : e.code) {
    switch (in.op) {
      case Op::CONST: st.push_back({Dep::NONE, true, in.value}); break;
      case Op::VAR: st.push_back({in.index == x ? Dep::INC : Dep::NONE, false, 0.0}); break;
      case Op::TIME:
      case Op::DURATION: st.push_back({}); break;
      case Op::ADD: case Op::SUB: {
        Mono b = pop(), a = pop();
        Dep db = in.op == Op::SUB ? flip(b.dep) : b.dep;
        double v = in.op == Op::SUB ? a.value - b.value : a.value + b.value;
        st.push_back({combine(a.dep, db), a.is_const && b.is_const, v});
        break;
      }
      case Op::NEG: { Mono a = pop(); st.push_back({flip(a.dep), a.is_const, -a.value}); break; }
      case Op::MUL: {
        Mono b = pop(), a = pop();
        Dep d = Dep::UNKNOWN;
        if (a.dep == Dep::NONE && b.dep == Dep::NONE) d = Dep::NONE;
        else if (a.dep == Dep::NONE && a.is_const) d = scale(b.dep, a.value);
        else if (b.dep == Dep::NONE && b.is_const) d = scale(a.dep, b.value);
        st.push_back({d, a.is_const && b.is_const, a.value * b.value});
        break;
      }
      case Op::DIV: {
        Mono b = pop(), a = pop();
        Dep d = Dep::UNKNOWN;
        if (a.dep == Dep::NONE && b.dep == Dep::NONE) d = Dep::NONE;
        else if (b.dep == Dep::NONE && b.is_const && b.value != 0.0) d = scale(a.dep, b.value);
        st.push_back({d, a.is_const && b.is_const && b.value != 0.0,
                      b.value != 0.0 ? a.value / b.value : 0.0});
        break;
      }
      default: {
        // Functions of several arguments: monotone only if they ignore x.
        std::size_t n = 1;
        if (in.op == Op::POW || in.op == Op::ATAN2) n = 2;
        if (in.op == Op::MIN || in.op == Op::MAX || in.op == Op::EXTERNAL) n = in.arity;
        Dep d = Dep::NONE;
        for (std::size_t i = 0; i < n; ++i) {
          if (pop().dep != Dep::NONE) d = Dep::UNKNOWN;
        }
        st.push_back({d, false, 0.0});
      }
    }
  }
  return st.empty() ? Dep::NONE : st.back().dep;
}


// What we learn about one fluent while walking the task.
struct Facts {
  bool read_by_dynamics = false;  // effect values, rates, durations of others; forced conditions
  bool read_by_metric = false;
  bool read_in_tests = false;     // non-forced comparisons
  bool polarity_higher = false;   // some test prefers more
  bool polarity_lower = false;    // some test prefers less
  bool not_monotone = false;      // some test is = / != or non-linear in x
  bool own_assign = false;        // x := e somewhere
  bool own_scale = false;         // scale-up/down of x
  bool own_self_read = false;     // x's own effect or rate reads x
};

class Walker {
 public:
  Walker(const core::Task& task, std::vector<Facts>& facts) : task_(task), facts_(facts) {}

  void run() {
    for (const auto& a : task_.actions) {
      test(a.precondition);
      effects(a.effects);
    }
    for (const auto& e : task_.events) {
      forced(e.precondition);
      effects(e.effects);
    }
    for (const auto& p : task_.processes) {
      forced(p.precondition);
      rates(p.rates);
    }
    for (const auto& d : task_.durative_actions) {
      test(d.at_start);
      test(d.over_all);
      test(d.at_end);
      for (const auto& c : d.duration) dynamics(c.bound);
      effects(d.start_effects);
      effects(d.end_effects);
      rates(d.continuous);
    }
    for (const auto& ax : task_.axioms) forced(ax.body);
    for (const auto& te : task_.timed_effects) effect_set(te.effect);
    for (const auto& gc : task_.global_constraints) test(gc);
    test(task_.goal);
    if (task_.metric) {
      for (std::size_t x = 0; x < facts_.size(); ++x) {
        if (reads_var(task_.metric->expr, static_cast<std::int32_t>(x))) facts_[x].read_by_metric = true;
      }
    }
  }

 private:
  void each_var(const NumExpr& e, auto&& fn) {
    for (const core::Instr& in : e.code) {
      if (in.op == Op::VAR) fn(in.index);
    }
  }

  void dynamics(const NumExpr& e) {
    each_var(e, [&](std::int32_t x) { facts_[static_cast<std::size_t>(x)].read_by_dynamics = true; });
  }

  void forced(const Condition& c) {
    if (c.kind == Condition::Kind::COMPARE) {
      dynamics(c.comparison.lhs);
      dynamics(c.comparison.rhs);
    }
    for (const Condition& k : c.kids) forced(k);
  }

  void test(const Condition& c) {
    if (c.kind == Condition::Kind::COMPARE) {
      const core::Comparison& cmp = c.comparison;
      for (std::size_t x = 0; x < facts_.size(); ++x) {
        auto xi = static_cast<std::int32_t>(x);
        Dep d = combine(dependence(cmp.lhs, xi), flip(dependence(cmp.rhs, xi)));
        if (d == Dep::NONE) continue;
        Facts& f = facts_[x];
        f.read_in_tests = true;
        bool ge = cmp.op == core::CmpOp::GE || cmp.op == core::CmpOp::GT;
        bool le = cmp.op == core::CmpOp::LE || cmp.op == core::CmpOp::LT;
        if (d == Dep::UNKNOWN || (!ge && !le)) {
          f.not_monotone = true;
        } else if ((d == Dep::INC) == ge) {
          f.polarity_higher = true;
        } else {
          f.polarity_lower = true;
        }
      }
    }
    for (const Condition& k : c.kids) test(k);
  }

  void effect_set(const core::EffectSet& es) {
    forced(es.condition);
    for (const core::NumericEffect& ne : es.numeric) {
      Facts& own = facts_[ne.var.index()];
      if (ne.op == core::AssignOp::ASSIGN) own.own_assign = true;
      if (ne.op == core::AssignOp::SCALE_UP || ne.op == core::AssignOp::SCALE_DOWN) own.own_scale = true;
      each_var(ne.value, [&](std::int32_t x) {
        if (x == ne.var.value()) own.own_self_read = true;
        else facts_[static_cast<std::size_t>(x)].read_by_dynamics = true;
      });
    }
  }

  void effects(const std::vector<core::EffectSet>& sets) {
    for (const auto& es : sets) effect_set(es);
  }

  void rates(const std::vector<core::ContinuousEffect>& rs) {
    for (const auto& r : rs) {
      each_var(r.rate, [&](std::int32_t x) {
        if (x == r.var.value()) facts_[r.var.index()].own_self_read = true;
        else facts_[static_cast<std::size_t>(x)].read_by_dynamics = true;
      });
    }
  }

  const core::Task& task_;
  std::vector<Facts>& facts_;
};

}  // namespace

const char* to_string(VarRole role) {
  switch (role) {
    case VarRole::KEY: return "key";
    case VarRole::METRIC_ONLY: return "metric-only";
    case VarRole::HIGHER_BETTER: return "higher-better";
    case VarRole::LOWER_BETTER: return "lower-better";
    case VarRole::IRRELEVANT: return "irrelevant";
  }
  return "?";
}

bool reads_var(const NumExpr& e, std::int32_t x) {
  return std::any_of(e.code.begin(), e.code.end(),
                     [&](const core::Instr& in) { return in.op == Op::VAR && in.index == x; });
}

std::vector<bool> discretely_changed(const core::Task& task) {
  std::vector<bool> out(task.numvar_names.size(), false);
  auto mark = [&](const std::vector<core::EffectSet>& sets) {
    for (const auto& es : sets)
      for (const auto& ne : es.numeric) out[ne.var.index()] = true;
  };
  for (const auto& a : task.actions) mark(a.effects);
  for (const auto& e : task.events) mark(e.effects);
  for (const auto& d : task.durative_actions) {
    mark(d.start_effects);
    mark(d.end_effects);
  }
  for (const auto& te : task.timed_effects)
    for (const auto& ne : te.effect.numeric) out[ne.var.index()] = true;
  return out;
}

std::vector<bool> continuously_changed(const core::Task& task) {
  std::vector<bool> out(task.numvar_names.size(), false);
  for (const auto& p : task.processes)
    for (const auto& r : p.rates) out[r.var.index()] = true;
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous) out[r.var.index()] = true;
  return out;
}

VariableRoles analyse_variables(const core::Task& task, bool use_dominance) {
  ++analysis_counts().variable_roles;
  std::vector<Facts> facts(task.numvar_names.size());
  Walker(task, facts).run();

  VariableRoles roles;
  roles.role.assign(facts.size(), VarRole::KEY);
  const NumExpr* metric = task.metric ? &task.metric->expr : nullptr;
  for (std::size_t x = 0; x < facts.size(); ++x) {
    const Facts& f = facts[x];
    bool isolated = !f.read_by_dynamics && !f.own_self_read && !f.own_scale;
    bool is_metric = metric && metric->code.size() == 1 && metric->code[0].op == Op::VAR &&
                     metric->code[0].index == static_cast<std::int32_t>(x);
    if (is_metric && isolated && !f.read_in_tests && !f.own_assign) {
      roles.role[x] = VarRole::METRIC_ONLY;
      roles.metric_is_accumulated = true;
      continue;
    }
    if (!use_dominance || !isolated || f.read_by_metric || f.not_monotone) continue;
    if (!f.read_in_tests) {
      roles.role[x] = VarRole::IRRELEVANT;
      continue;
    }
    if (f.polarity_higher && !f.polarity_lower) roles.role[x] = VarRole::HIGHER_BETTER;
    if (f.polarity_lower && !f.polarity_higher) roles.role[x] = VarRole::LOWER_BETTER;
  }
  if (metric && metric->code.size() == 1 && metric->code[0].op == Op::TIME) {
    roles.metric_is_accumulated = true;
  }
  return roles;
}

}  // namespace pddl::planner
