// A state of the PDDL+ simulation: what holds at one instant.
//
// Plain values, cheap to copy, compared with ==. The planner keeps many of
// them; the simulator (simulator.h) moves one forward. For duplicate
// detection hash atoms, values, running and next_timed_effect (and time if
// it matters); fired_now is bookkeeping of the current instant only.
#pragma once

#include <cstdint>
#include <vector>

#include "core/task/ids.h"

namespace pddl::core {

// One running instance of a durative action, started at `start` with the
// ?duration `duration`. Its end snap is due at end().
//
// An open instance (the planner's: its duration is a decision taken later)
// may end by an explicit end snap at any instant its duration constraints
// allow, evaluated when it started: elapsed time >= min_duration (> when
// min_open) and <= duration (< when max_open). If nothing ends it, it ends
// at end(), its longest duration (never, when that is infinite).
struct RunningAction {
  DurativeId action;
  double start = 0.0;
  double duration = 0.0;
  double min_duration = 0.0;  // open only
  bool open = false;
  bool min_open = false;
  bool max_open = false;
  double end() const { return start + duration; }
  bool operator==(const RunningAction&) const = default;
};

struct State {
  std::vector<bool> atoms;     // by AtomId, derived atoms included (kept up to date)
  std::vector<double> values;  // by NumVarId; NaN = undefined
  // Absolute time in seconds. advance(state, until) sets it to `until`
  // exactly (never by accumulating steps), so a planner that passes
  // until = tick * dt gets decision points without drift.
  double time = 0.0;
  std::vector<RunningAction> running;  // in start order
  // Task::timed_effects is sorted by time: entries [0, next_timed_effect)
  // have been applied.
  std::uint32_t next_timed_effect = 0;
  // Events that fired at `time` (an event may fire at most once per
  // instant); cleared as soon as time moves on.
  std::vector<EventId> fired_now;
  // With SimOptions::val_happenings only: the plan snaps applied at `time`
  // (kind << 30 | index), and how many events had fired at `time` before
  // the first of them; cleared as soon as time moves on [ValHappenings].
  std::vector<std::uint32_t> snapped_now;
  std::uint32_t fired_before_snaps = 0;

  bool operator==(const State&) const = default;
};

}  // namespace pddl::core
