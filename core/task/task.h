// The grounded task: what the planner searches and the validator replays.
//
// Produced once by the grounder from a type-checked domain and problem, then
// immutable. Everything is indexed by the strong IDs of ids.h; names are kept
// only for printing. Static fluents are folded into constants by the grounder,
// so that an expression here reads only fluents that can change.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/task/ids.h"

namespace pddl::core {

// ---------------------------------------------------------------------------
// Numeric expressions: a compiled postfix program, evaluated on a stack
// (expression.h). No maps or strings are touched during evaluation.

enum class Op : std::uint8_t {
  CONST,     // push value
  VAR,       // push state value of NumVarId(index)
  TIME,      // push current time (total-time, and #t-free time reads)
  DURATION,  // push the ?duration of the durative action being evaluated
  ADD, SUB, MUL, DIV, NEG, POW,
  SQRT, EXP, LOG, SIN, COS, TAN, ATAN2, ABS, MIN, MAX,
  EXTERNAL,  // pop `arity` arguments, call Task::externals[index]
};

struct Instr {
  Op op = Op::CONST;
  std::uint16_t arity = 0;  // EXTERNAL, MIN, MAX: how many arguments to pop
  std::int32_t index = -1;  // VAR: NumVarId; EXTERNAL: ExternalId
  double value = 0.0;       // CONST
  bool operator==(const Instr&) const = default;
};

struct NumExpr {
  std::vector<Instr> code;
  bool operator==(const NumExpr&) const = default;
  bool is_constant() const { return code.size() == 1 && code[0].op == Op::CONST; }
};

// ---------------------------------------------------------------------------
// Conditions, in negation normal form: quantifiers are expanded, `imply` and
// `not` are pushed down to atoms and comparisons.

enum class CmpOp : std::uint8_t { LT, LE, EQ, NE, GE, GT };

struct Comparison {
  NumExpr lhs;
  CmpOp op = CmpOp::EQ;
  NumExpr rhs;
  bool operator==(const Comparison&) const = default;
};

struct Condition {
  enum class Kind : std::uint8_t { TRUE, FALSE, ATOM, NOT_ATOM, COMPARE, AND, OR };
  Kind kind = Kind::TRUE;
  AtomId atom;             // ATOM, NOT_ATOM
  Comparison comparison;   // COMPARE
  std::vector<Condition> kids;  // AND, OR
  bool operator==(const Condition&) const = default;
};

// ---------------------------------------------------------------------------
// Effects.

enum class AssignOp : std::uint8_t { ASSIGN, INCREASE, DECREASE, SCALE_UP, SCALE_DOWN };

struct NumericEffect {
  NumVarId var;
  AssignOp op = AssignOp::ASSIGN;
  NumExpr value;  // evaluated on the state before the happening
  bool operator==(const NumericEffect&) const = default;
};

// One (possibly conditional) block of discrete effects. An unconditional
// effect has condition.kind == TRUE. Conditions and values are evaluated on
// the state the happening meets; all effects of a happening apply together.
struct EffectSet {
  Condition condition;
  std::vector<AtomId> adds;
  std::vector<AtomId> dels;
  std::vector<NumericEffect> numeric;
  bool operator==(const EffectSet&) const = default;
};

// d(var)/dt += rate while the owner (process or running durative action) is active.
struct ContinuousEffect {
  NumVarId var;
  NumExpr rate;
  bool operator==(const ContinuousEffect&) const = default;
};

// ---------------------------------------------------------------------------
// Ground operators. `name` is the printed ground name: "accelerate" or
// "move rover1 wp1 wp2" (lower case, single spaces, no parentheses).

struct Action {
  std::string name;
  Condition precondition;
  std::vector<EffectSet> effects;
};

struct Event {
  std::string name;
  Condition precondition;
  std::vector<EffectSet> effects;
};

struct Process {
  std::string name;
  Condition precondition;
  std::vector<ContinuousEffect> rates;
};

// ?duration op bound, e.g. (= ?duration 6) or (<= ?duration (max-time)).
struct DurationConstraint {
  CmpOp op = CmpOp::EQ;
  NumExpr bound;  // evaluated at the start of the action
};

struct DurativeAction {
  std::string name;
  std::vector<DurationConstraint> duration;
  Condition at_start;
  Condition over_all;
  Condition at_end;
  std::vector<EffectSet> start_effects;
  std::vector<EffectSet> end_effects;
  std::vector<ContinuousEffect> continuous;  // may read Op::DURATION
};

// A derived predicate rule: head holds when body holds (evaluated to a
// fixpoint; derived atoms are never set by effects).
struct Axiom {
  AtomId head;
  Condition body;
};

// A timed initial literal or fluent: at `time`, apply `effect`.
struct TimedEffect {
  double time = 0.0;
  EffectSet effect;
};

struct Metric {
  bool minimize = true;
  NumExpr expr;
};

// A numeric function implemented in a shared library (C ABI, see
// core/ground/external.h). The Task keeps the library loaded while it lives.
struct ExternalFunction {
  std::string name;
  int arity = 0;
  double (*fn)(const double* args, int n) = nullptr;
  // Optional interval extension (pddl_ext_<name>_bounds, see
  // core/ground/external_abi.h): given argument ranges [lo[i], hi[i]], bounds on the
  // result. Returns 0 on success. Used by the planner's relaxation
  // heuristic; without it an external function's value is unbounded there.
  int (*bounds)(const double* lo, const double* hi, int n, double* out_lo,
                double* out_hi) = nullptr;
};

struct Task {
  std::string domain_name;
  std::string problem_name;

  std::vector<std::string> atom_names;    // by AtomId: "at rover1 wp1"
  std::vector<bool> atom_is_derived;      // by AtomId
  std::vector<std::string> numvar_names;  // by NumVarId: "charge", "energy rover1"

  std::vector<bool> initial_atoms;        // by AtomId
  std::vector<double> initial_values;     // by NumVarId; NaN = undefined

  std::vector<Action> actions;
  std::vector<Event> events;
  std::vector<Process> processes;
  std::vector<DurativeAction> durative_actions;
  std::vector<Axiom> axioms;
  std::vector<TimedEffect> timed_effects;  // sorted by time
  std::vector<Condition> global_constraints;  // a state violating one is dead
  std::vector<std::string> global_constraint_names;  // parallel to global_constraints
  Condition goal;
  std::optional<Metric> metric;

  std::vector<ExternalFunction> externals;  // by ExternalId
  std::vector<std::shared_ptr<void>> library_handles;  // keeps dlopen'ed libraries alive
};

}  // namespace pddl::core
