// What each numeric fluent is for, as far as search is concerned.
//
// The planner's duplicate detection compares states on a key. A fluent that
// only accumulates the metric (the rover's `cost`) is not part of the key: it
// is the path cost g, and of two states that agree on everything else the
// cheaper one is better. A fluent that is only ever tested one way and never
// read by any dynamics (the rover's `charge`, tested as charge >= c-min) is a
// dominance fluent: of two states that agree on the key, one with at least as
// much (or at most as little) of it and no higher g is at least as good.
// Both are sound reductions: the pruned state's futures are all available,
// at no higher cost, from the state that is kept.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/task/task.h"

namespace pddl::planner {

enum class VarRole : std::uint8_t {
  KEY,            // compared exactly (or on the --precision grid)
  METRIC_ONLY,    // read by nothing but the metric: carried in g
  HIGHER_BETTER,  // more never hurts
  LOWER_BETTER,   // less never hurts
  IRRELEVANT,     // read by nothing at all: states differing only here are equivalent
};

const char* to_string(VarRole role);

struct VariableRoles {
  std::vector<VarRole> role;  // by NumVarId
  // Set when the metric is exactly one METRIC_ONLY fluent, or total-time.
  bool metric_is_accumulated = false;
};

// `use_dominance` false makes every fluent but the metric accumulator KEY.
VariableRoles analyse_variables(const core::Task& task, bool use_dominance);

// Does the expression read fluent x?
bool reads_var(const core::NumExpr& e, std::int32_t x);

// By NumVarId: fluents some discrete effect writes (an action, an event, a
// durative snap, a timed effect).
std::vector<bool> discretely_changed(const core::Task& task);

// By NumVarId: fluents a process or a running durative action changes.
std::vector<bool> continuously_changed(const core::Task& task);

}  // namespace pddl::planner
