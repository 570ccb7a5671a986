// Evaluation of compiled numeric expressions and NNF conditions.
// These are the innermost loops of search and simulation: no allocation.
#pragma once

#include <span>

#include "core/task/task.h"

namespace pddl::core {

// What an expression may read besides the fluent values.
struct EvalContext {
  std::span<const double> values;          // by NumVarId
  double time = 0.0;                       // for Op::TIME
  double duration = 0.0;                   // for Op::DURATION
  const std::vector<ExternalFunction>* externals = nullptr;
};

double evaluate(const NumExpr& expr, const EvalContext& ctx);

// Exact comparison of two evaluated sides, with no slack. Tolerances are the
// caller's business (core/task/tolerance.h).
bool compare(double lhs, CmpOp op, double rhs);

// A condition over atoms (by AtomId) and fluents, with exact comparisons.
bool holds(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx);

// The one traversal of an NNF condition, comparing evaluated sides with
// `cmp(lhs, op, rhs)`: holds() uses exact comparison, the simulator its
// slack-aware one (core/sim/sim_eval.h).
template <class Compare>
bool holds_with(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx,
                const Compare& cmp) {
  switch (c.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return atoms[c.atom.index()];
    case Condition::Kind::NOT_ATOM: return !atoms[c.atom.index()];
    case Condition::Kind::COMPARE:
      return cmp(evaluate(c.comparison.lhs, ctx), c.comparison.op,
                 evaluate(c.comparison.rhs, ctx));
    case Condition::Kind::AND:
      for (const Condition& k : c.kids) {
        if (!holds_with(k, atoms, ctx, cmp)) return false;
      }
      return true;
    case Condition::Kind::OR:
      for (const Condition& k : c.kids) {
        if (holds_with(k, atoms, ctx, cmp)) return true;
      }
      return false;
  }
  return false;
}

const char* to_string(CmpOp op);

}  // namespace pddl::core
