// Looking a state up in a universal plan (policy_table.h): its cell on the
// grid, the entry there, and what to do.
//
// A state whose fluents are off the grid snaps to its cell, and the result
// says by how much each fluent was off. When its own cell is not in the
// table but the state lies in the outer half of its cell in some fluents,
// the cells across those borders are tried too (the planner's and the
// validator's simulations of one path differ by ~1e-8, which can put the
// two on either side of a border); the result says so. With
// `loose_fired` (states typed in by a person, who cannot know which events
// fired at the instant), a key that matches in everything but the events
// fired now is taken when it is the only one, and the result says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/policy/grid.h"
#include "core/policy/policy_table.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::core::policy {

enum class LookupStatus : std::uint8_t {
  FOUND,          // the state's cell (or a neighbouring one, see note) is in the table
  OUTSIDE,        // no cell of the table holds the state
  PAST_DEADLINE,  // later than the goal deadline: no goal is reachable, and the table stops there
  NOT_KEYABLE,    // the state cannot be keyed (off the tick grid, a clock that disagrees with the time, ...)
};

struct LookupResult {
  LookupStatus status = LookupStatus::OUTSIDE;
  Fields key;                    // the key looked up (of the cell found, when FOUND)
  TableEntry entry;              // FOUND only
  std::vector<double> offsets;   // by key fluent: value - centre of the state's own cell
  double max_offset_cells = 0.0; // the largest |offset| / precision
  bool neighbour = false;        // found in a cell next to the state's own
  bool fired_differs = false;    // found with other events fired now (loose_fired)
  bool by_rule = false;          // dead by a bound of the header (grid.h: DeadBound), not by an entry
  std::string note;              // what was snapped or relaxed, for people

  bool found() const { return status == LookupStatus::FOUND; }
  bool goal() const { return found() && entry.decision == kDecisionGoal; }
  bool dead() const { return found() && entry.decision == kDecisionNone; }
};

class PolicyLookup {
 public:
  // Checks that the table was built for `task` and that every decision
  // label names one of its operators (PolicyError otherwise).
  PolicyLookup(const PolicyTable& table, const Task& task);

  // `goal_reached`: the goal holds at `state` and counts there
  // (goal_reached()); the caller knows how the state was reached.
  LookupResult look_up(const State& state, bool goal_reached, bool loose_fired = false) const;

  // The snap of a decision (not for waiting, the goal or none).
  Snap snap_of(std::uint32_t decision) const { return snaps_.at(decision); }
  bool is_wait(std::uint32_t decision) const {
    return decision < table_.labels.size() && table_.labels[decision].wait;
  }
  std::string decision_name(std::uint32_t decision) const;
  const PolicyTable& table() const { return table_; }

 private:
  std::optional<TableEntry> find_near(Fields& key, const std::vector<double>& offsets, LookupResult& r) const;

  const PolicyTable& table_;
  const Task& task_;
  std::vector<Snap> snaps_;  // by label
};

// A few lines for people: the decision, the cost to go, the cell and how
// far the state was from it.
std::string describe(const PolicyLookup& lookup, const LookupResult& r);

}  // namespace pddl::core::policy
