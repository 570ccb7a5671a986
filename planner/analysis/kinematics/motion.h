// Motion: a position that moves at a speed that moves at a bounded
// acceleration (the cars' d' = v, v' = a; the lander's d' = v / 2, v' = g
// minus thrust), and where the plan must bring it: the position and speed
// bands at the moment the goal is reached. From these, the kinematic time
// bound (heuristics/kinematic_time.h) says how long getting there takes at
// least: to cover 300 m from rest and stop again at |a| <= 3 takes 20 s,
// whatever else the relaxation allows.
//
// Read off the task, each step checked:
//  1. Position: every rate on x, from processes and running durative
//     actions, is k v for one fluent v and one constant k > 0; nothing
//     discrete changes x.
//  2. Acceleration: every rate on v is bounded over the reachable box
//     (derived_bounds() below); summed, v' lies in [a_lo, a_hi] with
//     a_lo < 0 < a_hi. Discrete changes of v assign a constant c only
//     where the precondition puts v within a band around c (stop_car:
//     |v| < 0.1, v := 0) or below it (a jump up to c from slower); any
//     other discrete change of v, and the pair is not used.
//  3. Targets: where the goal is reached, x and v lie in bands, read from
//     the top-level comparisons of (a) the sole achievers of a goal atom
//     (an action's precondition; a durative end's at-end condition), and
//     (b) the goal itself, whose x-band holds at an achiever's time too
//     when x cannot move after it (every rate on x needs an atom that the
//     achiever ends and the goal excludes; or x's rates belong to the
//     achieving durative action alone, which cannot start again).
#pragma once

#include <optional>
#include <vector>

#include "core/task/task.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/task_bounds.h"

namespace pddl::planner {

// Bounds on fluents that the constraint box does not give, proven from how
// they change (by NumVarId, intersected with the box):
//  - a fluent changed only discretely, by constant increases and decreases
//    whose preconditions cap it (accelerate: a < max, a += 1) and constant
//    assignments, stays within the caps plus the steps; on a lattice (every
//    step and value a multiple of one step c) a strict cap U means at most
//    U - c before the step;
//  - a fluent changed only continuously in one direction stays on its
//    initial side; where every changer is a durative action whose over-all
//    condition bounds it (thrust: M > M_min), it stays within that bound.
std::vector<Interval> derived_bounds(const core::Task& task, const TaskBounds& bounds);

struct MotionTarget {
  Interval x, v;  // both must hold at one instant: the goal's
  std::size_t goal_atom = 0;  // index into required_atoms(goal); SIZE_MAX: the goal itself
  // x cannot move once this achiever has made the goal atom true (step 3
  // (b)): then the atom must be achieved again whenever x must still move.
  bool frozen = false;
  // A durative end: it can come at a tick (an END decision) or at a tick
  // plus `phase` (its longest duration, a constant, reached). 0: ticks only.
  double phase = 0.0;
};

struct Motion {
  core::NumVarId x, v;
  double k = 1.0;                    // x' = k v
  double a_lo = 0.0, a_hi = 0.0;     // v' within [a_lo, a_hi]
  // Discrete jumps of v allowed by step 2: to `to` from values in `from`.
  struct Jump {
    Interval from;
    double to = 0.0;
  };
  std::vector<Jump> jumps;
  std::vector<MotionTarget> targets;
};

std::vector<Motion> find_motions(const core::Task& task, const TaskBounds& bounds, const std::vector<AtomGroup>& groups);

}  // namespace pddl::planner
