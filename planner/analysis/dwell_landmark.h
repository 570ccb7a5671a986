// Dwell landmarks: time a plan must still spend in a mode where it makes no
// progress, found from the structure of events (the rover's forced cooling).
//
// The pattern, each step checked on the grounded task:
//  1. A companion y of the progress fluent x: every process changes x and y
//     at syntactically the same rate, no durative action changes either, x
//     has no discrete effect, and every discrete effect on y is an
//     `assign y c` with c constant (a reset). So x - y is constant except at
//     resets, where it grows by y - c <= ycap - c, with ycap the bound global
//     constraints give y (the rover: d and s; restart sets s := 0).
//  2. A cap at the achiever: the achiever requires mode m of an exactly-one
//     group, and an event whose precondition is m and y >= K deletes m. Events
//     fire the moment their precondition holds and none may stay enabled at a
//     state where an action applies (the event fixpoint, docs/semantics.md),
//     so when the achiever applies, y < K, hence x - y > theta - K where
//     theta is the x the achiever needs. Before that, x - y must grow by
//     gap = theta - K - (x - y), which takes at least ceil(gap / (ycap - c))
//     resets (one when ycap is unknown).
//  3. A dwell per reset: every reset is an event or action that requires mode
//     m2 and z >= T, and deletes m2; the timer z grows at a constant rate r
//     only in processes that require m2, has no other continuous change, and
//     every effect that adds m2 assigns z := c0 (its only discrete changes).
//     So every reset needs (T - c0) / r time units in m2 since the last entry
//     (the first one (T - z) / r if the state is in m2 now), and x makes no
//     progress while in m2 when no process changing x can run there.
// The remaining plan then spends at least `dwell_needed` time in m2, all of
// it disjoint from the time in which x progresses: the progress bound adds
// its cost (progress_bound.h). Any check failing means no landmark.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner {

struct DwellLandmark {
  core::NumVarId companion;  // y
  double cap = 0.0;          // K
  double gain = 0.0;         // most x - y grows at one reset; +inf = unknown
  core::AtomId dwell_mode;   // m2
  core::NumVarId timer;      // z
  double threshold = 0.0;    // T
  double entry = 0.0;        // largest c0
  double rate = 1.0;         // r
  bool one_dwell_per_reset = true;

  // Resets of the companion still needed before the achiever, which needs
  // x >= theta, can apply from state s (0 when none is).
  double resets_needed(const core::State& s, core::NumVarId x, double theta) const;
  // Dwell time each reset needs, and what is left of it in state s (in
  // dwell_mode now: from its timer; otherwise a whole reset's).
  double per_reset() const { return std::max(0.0, (threshold - entry) / rate); }
  double dwell_left(const core::State& s) const;
  // Time still needed in dwell_mode before the achiever, which needs
  // x >= theta, can apply from state s.
  double dwell_needed(const core::State& s, core::NumVarId x, double theta) const;
};

// Could `c` hold while `m` is the member of `group` that holds? Comparisons
// and other atoms are taken as possibly true.
bool could_hold_in_mode(const core::Condition& c, const AtomGroup& group, core::AtomId m);

// The landmark for progress fluent x (needed from below) and the achiever
// `action`, if the pattern above is found.
std::optional<DwellLandmark> find_dwell_landmark(const core::Task& task, core::NumVarId x,
                                                 std::size_t action, const AtomGroup& modes,
                                                 const std::vector<Interval>& constraint_box);

}  // namespace pddl::planner
