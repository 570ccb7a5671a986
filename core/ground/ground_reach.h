// Internal to the grounder: delete-relaxed reachability over atoms, the
// simplifications it allows, and the final renumbering of atoms and fluents
// into sorted order.
#pragma once

#include <functional>
#include <vector>

#include "core/ground/ground_compile.h"
#include "core/task/task.h"

namespace pddl::core::grounding {

// The atoms that some sequence of relaxed happenings (deletes ignored,
// numeric conditions assumed satisfiable) can make true, starting from
// `initial` and every timed initial literal. Indexed by provisional AtomId.
std::vector<bool> relaxed_reachable(const Task& task, std::vector<bool> initial);

// Replaces atoms that can never be true by FALSE (NOT_ATOM by TRUE) and
// simplifies; drops operators, effect sets and axioms that can never apply.
// Returns how many ground operators were removed.
std::size_t prune_unreachable(Task& task, const std::vector<bool>& reachable);

// Calls `atom` on every AtomId and `var` on every NumVarId stored in `task`
// (VAR instructions included), so that ids can be collected or rewritten.
void visit_ids(Task& task, const std::function<void(AtomId&)>& atom,
               const std::function<void(NumVarId&)>& var);

}  // namespace pddl::core::grounding
