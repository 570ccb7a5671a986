// Exactly-one invariants over atoms: sets of atoms of which exactly one holds
// in every reachable state (the rover's stopped / running / braking /
// cooling). The relaxation heuristic uses them to know that, at any instant,
// the processes of exactly one mode are active.
//
// A candidate group is proved inductively: exactly one member holds
// initially, and every effect that adds a member either requires that member
// already (no change) or requires and deletes another member; every effect
// that deletes a required member adds one; no other effect (conditional
// effects, timed literals, derived atoms) touches the group.
#pragma once

#include <algorithm>
#include <vector>

#include "core/task/ids.h"
#include "core/task/task.h"

namespace pddl::planner {

using AtomGroup = std::vector<core::AtomId>;

std::vector<AtomGroup> find_exactly_one_groups(const core::Task& task);

inline bool contains(const std::vector<core::AtomId>& atoms, core::AtomId a) {
  return std::find(atoms.begin(), atoms.end(), a) != atoms.end();
}

// Atoms a condition requires to be true (its top-level conjunction).
std::vector<core::AtomId> required_atoms(const core::Condition& c);

// Operators that can happen at most once on any path: each requires an atom
// that it deletes unconditionally and that nothing ever adds (the solar
// rover's switchGenBatteryOn consumes gboff; its sunshine event, night).
// By index into Task::actions, Task::events, and (for the start snap)
// Task::durative_actions.
struct OneShot {
  std::vector<bool> actions, events, starts;
};

OneShot find_one_shot(const core::Task& task);

}  // namespace pddl::planner
