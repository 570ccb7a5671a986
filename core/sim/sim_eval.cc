#include "core/sim/sim_eval.h"

#include <algorithm>

#include "core/task/tolerance.h"

namespace pddl::core {

bool holds_slack(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx,
                 double slack) {
  return holds_with(c, atoms, ctx, [slack](double lhs, CmpOp op, double rhs) {
    return compare_with_slack(lhs, op, rhs, slack);
  });
}

bool holds_strictly(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx, double margin) {
  return holds_with(c, atoms, ctx, [margin](double lhs, CmpOp op, double rhs) {
    const bool strict = op == CmpOp::LT || op == CmpOp::GT;
    return compare_with_slack(lhs, op, rhs, strict ? -margin : 0.0);
  });
}

bool explain_failure(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx,
                     double slack, Outcome& out) {
  if (holds_slack(c, atoms, ctx, slack)) return false;
  switch (c.kind) {
    case Condition::Kind::ATOM:
    case Condition::Kind::NOT_ATOM: out.atom = c.atom; return true;
    case Condition::Kind::COMPARE:
      out.has_comparison = true;
      out.comparison = &c.comparison;
      out.lhs = evaluate(c.comparison.lhs, ctx);
      out.op = c.comparison.op;
      out.rhs = evaluate(c.comparison.rhs, ctx);
      return true;
    case Condition::Kind::AND:
      for (const Condition& k : c.kids) {
        if (explain_failure(k, atoms, ctx, slack, out)) return true;
      }
      return true;
    case Condition::Kind::OR:
      if (!c.kids.empty()) explain_failure(c.kids.front(), atoms, ctx, slack, out);
      return true;
    default: return true;
  }
}

void update_derived(const Task& task, std::vector<bool>& atoms, const EvalContext& ctx,
                    double slack) {
  if (task.axioms.empty()) return;
  for (const Axiom& ax : task.axioms) atoms[ax.head.index()] = false;
  bool changed = true;
  while (changed) {
    changed = false;
    for (const Axiom& ax : task.axioms) {
      if (!atoms[ax.head.index()] && holds_slack(ax.body, atoms, ctx, slack)) {
        atoms[ax.head.index()] = true;
        changed = true;
      }
    }
  }
}

namespace {

void collect_vars(const NumExpr& e, std::vector<std::int32_t>& out) {
  for (const Instr& in : e.code) {
    if (in.op == Op::VAR) out.push_back(in.index);
  }
}

void collect(const Condition& c, std::vector<std::int32_t>& atoms,
             std::vector<std::int32_t>& vars) {
  switch (c.kind) {
    case Condition::Kind::ATOM:
    case Condition::Kind::NOT_ATOM: atoms.push_back(c.atom.value()); break;
    case Condition::Kind::COMPARE:
      collect_vars(c.comparison.lhs, vars);
      collect_vars(c.comparison.rhs, vars);
      break;
    case Condition::Kind::AND:
    case Condition::Kind::OR:
      for (const Condition& k : c.kids) collect(k, atoms, vars);
      break;
    default: break;
  }
}

void normalize(std::vector<std::int32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

bool meet(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i < *j) {
      ++i;
    } else if (*j < *i) {
      ++j;
    } else {
      return true;
    }
  }
  return false;
}

}  // namespace

Footprint footprint(const Condition& pre, const std::vector<EffectSet>& effects,
                    const std::vector<DurationConstraint>* duration) {
  Footprint f;
  collect(pre, f.read_atoms, f.read_vars);
  if (duration) {
    for (const DurationConstraint& d : *duration) collect_vars(d.bound, f.read_vars);
  }
  for (const EffectSet& e : effects) {
    collect(e.condition, f.read_atoms, f.read_vars);
    for (AtomId a : e.adds) f.adds.push_back(a.value());
    for (AtomId a : e.dels) f.dels.push_back(a.value());
    for (const NumericEffect& n : e.numeric) {
      collect_vars(n.value, f.read_vars);
      bool additive = n.op == AssignOp::INCREASE || n.op == AssignOp::DECREASE;
      (additive ? f.additive_vars : f.assigned_vars).push_back(n.var.value());
    }
  }
  for (auto* v : {&f.read_atoms, &f.adds, &f.dels, &f.read_vars, &f.assigned_vars,
                  &f.additive_vars}) {
    normalize(*v);
  }
  return f;
}

bool interferes(const Footprint& a, const Footprint& b) {
  auto one_way = [](const Footprint& x, const Footprint& y) {
    return meet(x.adds, y.dels) || meet(x.read_atoms, y.adds) || meet(x.read_atoms, y.dels) ||
           meet(x.read_vars, y.assigned_vars) || meet(x.read_vars, y.additive_vars) ||
           meet(x.assigned_vars, y.assigned_vars) || meet(x.assigned_vars, y.additive_vars);
  };
  return one_way(a, b) || one_way(b, a);
}

bool reads_time(const NumExpr& e) {
  return std::any_of(e.code.begin(), e.code.end(), [](const Instr& in) { return in.op == Op::TIME; });
}

bool reads_time(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::COMPARE: return reads_time(c.comparison.lhs) || reads_time(c.comparison.rhs);
    case Condition::Kind::AND:
    case Condition::Kind::OR:
      return std::any_of(c.kids.begin(), c.kids.end(), [](const Condition& k) { return reads_time(k); });
    default: return false;
  }
}

}  // namespace pddl::core
