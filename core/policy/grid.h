// The planner's grid, and the canonical key of a state on it: what a
// universal plan (policy_table.h) is indexed by. Both the planner, which
// builds the table, and the validator, which runs it as a controller, compute
// keys here, so that they cannot disagree about which cell a state is in.
//
// A key is a fixed list of integer fields (Fields), most significant first:
//   tick            the decision instant, round(time / dt)
//   goal            1 when the goal holds and counts where the state is
//                   (VAL reads the goal at a happening: see GoalReading)
//   atoms           the non-derived atoms, 32 to a field
//   timed           how many timed effects have been applied
//   running         how many durative actions run, then for each slot its
//                   action, whether its duration is still open (and its
//                   bounds' kinds), its longest and least durations and the
//                   time since it started, on a fine grid
//   fluents         for each key fluent a status (value, safe, undefined)
//                   and its cell, round(value / precision)
//   fired           the events fired at this instant, 32 to a field (last,
//                   so that keys equal but for them sort side by side)
//
// Derived atoms are functions of the rest and are left out. So are the
// fluents that nothing but the metric reads (the rover's cost): the cost to
// go does not depend on them. A fluent with a safe level (the rover's
// charge; planner/analysis/safe_levels.h) that is past it is keyed as
// "safe" whatever its value: two such states have the same continuations to
// the goal at the same cost (nothing reads the fluent but the tests it can
// no longer fail), so they have one cost to go and one optimal decision.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/simulator.h"
#include "core/task/ids.h"
#include "core/task/state.h"
#include "core/task/task.h"

namespace pddl::core::policy {

// One key fluent: its grid and, optionally, its safe level.
struct FluentGrid {
  std::string name;
  NumVarId var;
  double precision = 0.0;  // cell width, > 0
  // Safe level: the value no longer matters once it is at least (at most,
  // when !higher_better) safe_bound + safe_rate * max(0, deadline - time).
  bool has_safe_level = false;
  bool higher_better = true;
  double safe_bound = 0.0;
  double safe_rate = 0.0;
};

// A clock-like fluent (planner/analysis/task_bounds.h: changed only by one
// process at a constant rate) equals initial + rate * time in every state,
// so the tick keys it; a lookup checks that a state agrees.
struct ClockFluent {
  std::string name;
  NumVarId var;
  double initial = 0.0;
  double rate = 1.0;
};

// A bound every path to the goal needs (planner/universal/grid_spec.h): the
// goal's achievers need x <= bound (upper) or x >= bound, and x moves
// towards it at most at `rate`. A state past bound + rate * (deadline - t)
// (upper; mirrored for a lower bound) can reach no goal: the table need not
// hold it, and a lookup says so from the header alone.
struct DeadBound {
  std::string name;
  NumVarId var;
  bool upper = true;
  double bound = 0.0;
  double rate = 0.0;
};

enum class FluentStatus : std::uint8_t { VALUE = 0, SAFE = 1, UNDEFINED = 2 };

// How the goal is read (planner/search/search.h, SearchOptions::wait_for_goal):
// VAL checks it at the plan's last happening, so a goal state counts only
// when the step into it was a snap, a durative end falling now, or nothing
// (the start); ENHSP's @PlanEND reading counts every goal state.
enum class GoalReading : std::uint8_t { AT_HAPPENING = 0, ANY = 1 };

// How the state at hand was reached: the goal field depends on it.
enum class Arrival : std::uint8_t { START, SNAP, WAIT, WAIT_ENDING_ACTION };

// Does a goal state reached this way count as reaching the goal?
bool goal_counts(GoalReading reading, Arrival arrival);

// Is the goal reached in `state`, arrived at this way? The one place that
// says so (the explorer, the lookup's callers and the controller all ask
// it): the goal holds, it counts where the state was reached, and no open
// durative instance runs (its end is a decision a plan must still take;
// the search's goal test, planner/search/best_first.cc, reads it the same way).
bool goal_reached(const Simulator& sim, const State& state, GoalReading reading, Arrival arrival);

// What a key holds and at which resolution. Recorded in the table header,
// and checked against the task the table is used with.
struct GridSpec {
  double dt = 1.0;
  double deadline = 0.0;        // the goal deadline: no goal is reached later
  GoalReading goal_reading = GoalReading::AT_HAPPENING;
  std::vector<std::string> atom_names;   // the non-derived atoms, in key order
  std::vector<AtomId> atoms;
  std::vector<std::string> event_names;  // every event, for the fired field
  std::vector<std::string> durative_names;
  std::uint32_t running_slots = 0;  // most durative actions running at once
  double duration_precision = 0.0;  // grid of durations and times left
  std::vector<FluentGrid> fluents;
  std::vector<ClockFluent> clocks;  // not in the key
  std::vector<DeadBound> dead_bounds;

  std::size_t field_count() const;
  // The index of each group's first field, in Fields.
  std::size_t atom_field() const { return 2; }
  std::size_t timed_field() const { return atom_field() + atom_words(); }
  std::size_t running_field() const { return timed_field() + 1; }
  static constexpr std::size_t kSlotFields = 5;  // action, flags, duration, elapsed, least duration
  std::size_t fluent_field() const { return running_field() + 1 + kSlotFields * running_slots; }
  std::size_t fired_field() const { return fluent_field() + 2 * fluents.size(); }
  std::size_t atom_words() const { return (atoms.size() + 31) / 32; }
  std::size_t fired_words() const { return (event_names.size() + 31) / 32; }
};

using Fields = std::vector<std::int64_t>;

// The key of `state` (which must lie on a decision instant, a whole tick).
// `goal_reached`: the goal holds and counts here (goal_counts()); the
// caller knows how the state was reached and evaluates the goal with its
// simulator. False when the state cannot be keyed: more durative actions
// running than the spec has slots (the table cannot hold the state).
bool key_of(const GridSpec& spec, const State& state, bool goal_reached, Fields& out);

// How far each key fluent lies from the centre of its cell, in the fluent's
// units (0 for safe or undefined ones): a state off the grid snaps to its
// cell, and a lookup says by how much.
std::vector<double> cell_offsets(const GridSpec& spec, const State& state);

// The first clock fluent of `state` that disagrees with its time (by more
// than rounding), or -1: such a state is not one the table can key.
int clock_mismatch(const GridSpec& spec, const State& state);

// The first dead bound `state` violates (no goal is reachable), or -1.
int dead_bound_violated(const GridSpec& spec, const State& state);
std::string describe_dead_bound(const GridSpec& spec, int bound, const State& state);

// The value at the centre of cell `cell` of fluent `f`.
inline double cell_centre(const FluentGrid& f, std::int64_t cell) {
  return static_cast<double>(cell) * f.precision;
}

// "tick 12, running ready, d=81.0000 (cell 810000), charge safe, fired control-tick".
std::string describe_key(const GridSpec& spec, const Fields& key);

}  // namespace pddl::core::policy
