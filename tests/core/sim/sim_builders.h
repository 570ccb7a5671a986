// Small helpers to write grounded Tasks directly in C++ for the simulator
// tests (no parser or grounder needed): expressions in prefix form that
// compile to the postfix code of core/task/task.h, and a TaskBuilder.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/task/task.h"

namespace pddl::core::testing {

inline NumExpr num(double v) { return NumExpr{{Instr{Op::CONST, 0, -1, v}}}; }
inline NumExpr var(NumVarId v) { return NumExpr{{Instr{Op::VAR, 0, v.value(), 0.0}}}; }
inline NumExpr total_time() { return NumExpr{{Instr{Op::TIME, 0, -1, 0.0}}}; }
inline NumExpr duration() { return NumExpr{{Instr{Op::DURATION, 0, -1, 0.0}}}; }

inline NumExpr op(Op o, NumExpr a, NumExpr b) {
  a.code.insert(a.code.end(), b.code.begin(), b.code.end());
  a.code.push_back(Instr{o, 0, -1, 0.0});
  return a;
}
inline NumExpr op(Op o, NumExpr a) {
  a.code.push_back(Instr{o, 0, -1, 0.0});
  return a;
}
inline NumExpr add(NumExpr a, NumExpr b) { return op(Op::ADD, std::move(a), std::move(b)); }
inline NumExpr sub(NumExpr a, NumExpr b) { return op(Op::SUB, std::move(a), std::move(b)); }
inline NumExpr mul(NumExpr a, NumExpr b) { return op(Op::MUL, std::move(a), std::move(b)); }
inline NumExpr div(NumExpr a, NumExpr b) { return op(Op::DIV, std::move(a), std::move(b)); }
inline NumExpr neg(NumExpr a) { return op(Op::NEG, std::move(a)); }
inline NumExpr external(ExternalId f, std::vector<NumExpr> args) {
  NumExpr r;
  for (NumExpr& a : args) r.code.insert(r.code.end(), a.code.begin(), a.code.end());
  r.code.push_back(Instr{Op::EXTERNAL, static_cast<std::uint16_t>(args.size()), f.value(), 0.0});
  return r;
}

inline Condition truth() { return Condition{}; }
inline Condition atom(AtomId a) {
  Condition c;
  c.kind = Condition::Kind::ATOM;
  c.atom = a;
  return c;
}
inline Condition not_atom(AtomId a) {
  Condition c = atom(a);
  c.kind = Condition::Kind::NOT_ATOM;
  return c;
}
inline Condition cmp(NumExpr lhs, CmpOp o, NumExpr rhs) {
  Condition c;
  c.kind = Condition::Kind::COMPARE;
  c.comparison = Comparison{std::move(lhs), o, std::move(rhs)};
  return c;
}
inline Condition all(std::vector<Condition> kids) {
  Condition c;
  c.kind = Condition::Kind::AND;
  c.kids = std::move(kids);
  return c;
}
inline Condition any(std::vector<Condition> kids) {
  Condition c;
  c.kind = Condition::Kind::OR;
  c.kids = std::move(kids);
  return c;
}

inline NumericEffect assign(NumVarId v, NumExpr e) { return {v, AssignOp::ASSIGN, std::move(e)}; }
inline NumericEffect increase(NumVarId v, NumExpr e) { return {v, AssignOp::INCREASE, std::move(e)}; }
inline NumericEffect decrease(NumVarId v, NumExpr e) { return {v, AssignOp::DECREASE, std::move(e)}; }

inline EffectSet effects(std::vector<AtomId> adds, std::vector<AtomId> dels,
                         std::vector<NumericEffect> numeric = {}) {
  EffectSet e;
  e.adds = std::move(adds);
  e.dels = std::move(dels);
  e.numeric = std::move(numeric);
  return e;
}

class TaskBuilder {
 public:
  AtomId atom(const std::string& name, bool initially = false) {
    task.atom_names.push_back(name);
    task.atom_is_derived.push_back(false);
    task.initial_atoms.push_back(initially);
    return AtomId(static_cast<std::int32_t>(task.atom_names.size() - 1));
  }
  NumVarId fluent(const std::string& name, double initially) {
    task.numvar_names.push_back(name);
    task.initial_values.push_back(initially);
    return NumVarId(static_cast<std::int32_t>(task.numvar_names.size() - 1));
  }
  ActionId action(const std::string& name, Condition pre, std::vector<EffectSet> eff) {
    task.actions.push_back(Action{name, std::move(pre), std::move(eff)});
    return ActionId(static_cast<std::int32_t>(task.actions.size() - 1));
  }
  EventId event(const std::string& name, Condition pre, std::vector<EffectSet> eff) {
    task.events.push_back(Event{name, std::move(pre), std::move(eff)});
    return EventId(static_cast<std::int32_t>(task.events.size() - 1));
  }
  ProcessId process(const std::string& name, Condition pre, std::vector<ContinuousEffect> rates) {
    task.processes.push_back(Process{name, std::move(pre), std::move(rates)});
    return ProcessId(static_cast<std::int32_t>(task.processes.size() - 1));
  }
  DurativeId durative(DurativeAction d) {
    task.durative_actions.push_back(std::move(d));
    return DurativeId(static_cast<std::int32_t>(task.durative_actions.size() - 1));
  }
  ExternalId external(const std::string& name, int arity, double (*fn)(const double*, int)) {
    task.externals.push_back(ExternalFunction{name, arity, fn});
    return ExternalId(static_cast<std::int32_t>(task.externals.size() - 1));
  }
  void timed(double time, EffectSet e) { task.timed_effects.push_back(TimedEffect{time, std::move(e)}); }
  void constraint(Condition c) { task.global_constraints.push_back(std::move(c)); }

  Task task;
};

inline ContinuousEffect rate(NumVarId v, NumExpr e) { return ContinuousEffect{v, std::move(e)}; }

}  // namespace pddl::core::testing
