// Condition evaluation as the simulator does it (internal to core/): with
// the comparison slack of SimOptions, finding the first failed literal for
// reports, keeping derived atoms up to date, and the read/write footprint of
// a snap that the VAL-mode mutex check compares.
#pragma once

#include <cstdint>
#include <vector>

#include "core/task/expression.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::core {

bool holds_slack(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx,
                 double slack);

// Holds with strict comparisons (<, >) wanting `margin` to spare: a value
// that only rounds to the right side of a strict bound does not count; the
// other comparisons are exact [OverAllAtEnd].
bool holds_strictly(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx, double margin);

// Fills the comparison / atom fields of `out` with the first literal that
// makes `c` false (for an OR: the first kid's). Returns false if c holds.
bool explain_failure(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx,
                     double slack, Outcome& out);

// Recomputes derived atoms (Task::axioms) to a fixpoint, from all false.
void update_derived(const Task& task, std::vector<bool>& atoms, const EvalContext& ctx,
                    double slack);

// What a snap reads and writes, as sorted index lists.
struct Footprint {
  std::vector<std::int32_t> read_atoms;     // precondition and effect conditions
  std::vector<std::int32_t> adds, dels;
  std::vector<std::int32_t> read_vars;      // preconditions, effect conditions and values
  std::vector<std::int32_t> assigned_vars;  // assign, scale-up, scale-down
  std::vector<std::int32_t> additive_vars;  // increase, decrease (commute with each other)
};

Footprint footprint(const Condition& pre, const std::vector<EffectSet>& effects,
                    const std::vector<DurationConstraint>* duration = nullptr);

// Interfering footprints: one changes an atom the other reads or changes the
// other way, one writes a fluent the other reads, or both write a fluent in
// a way that does not commute.
bool interferes(const Footprint& a, const Footprint& b);

// Does this expression or condition read Op::TIME?
bool reads_time(const NumExpr& e);
bool reads_time(const Condition& c);

}  // namespace pddl::core
