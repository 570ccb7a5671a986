// Every numeric tolerance of the simulator, in one place.
//
// The simulator compares numbers exactly unless told otherwise: a plan that
// holds only thanks to a slack should be visible as such. VAL compares with a
// fixed slack of 1e-4 (see ../shared/VAL-NOTES.md); SimOptions::slack
// reproduces it when set to kValSlack. All times are in seconds.
#pragma once

#include <cmath>

#include "core/task/task.h"

namespace pddl::core {

namespace tol {

// VAL's fixed comparison slack: (< x 0) holds at x = 0 under VAL.
inline constexpr double kValSlack = 1e-4;

// Width of the bracket in which a zero crossing (an event condition becoming
// true, an invariant becoming false, a process switching) is located.
inline constexpr double kCrossingTime = 1e-9;

// Two scheduled instants (a durative end computed as start + duration, a
// timed literal, the target of advance()) closer than this are the same
// instant. Far below any planning step, far above double rounding at t ~ 1e6.
inline constexpr double kSameInstant = 1e-9;

// [EventAtStep] [ConditionAtStep] An event crossing located at most this
// far from an instant where something is scheduled (a plan step, an end
// snap, a timed effect) is at that instant (and, unless a linear trajectory
// orders it exactly, before what is scheduled there); a step's comparison
// whose sides meet within it holds. A crossing exactly at the instant is
// located up to kCrossingTime late (the upper end of its bracket), and
// rounding of the trajectory moves it by a few ulps more (the vending
// machine's coin, measured: a few 1e-16 s past 4.001): twice the crossing
// tolerance covers both. Far below any time a plan can state (VAL's -t is
// 1e-3 s): a step 1e-6 s before the event still comes first.
inline constexpr double kNearTie = 2 * kCrossingTime;

// The last stretch of a durative action in which its over-all condition is
// not monitored [OverAllEndGrace]. The over-all interval is open at the end,
// and a condition that touches its bound exactly there (a tank that empties
// as the refuelling ends: a double root) reads as false a few ulps of the
// values before it, which is a fraction of a microsecond in time.
inline constexpr double kInvariantEndGrace = 1e-6;

// [OverAllAtEnd] (the planner's search only): the margin by which a strict
// comparison of an over-all condition must hold at its action's end. A
// value that merely rounds to the right side of a strict bound there is what
// VAL rejects; a non-strict bound met exactly is fine for both.
inline constexpr double kOverAllEndMargin = 1e-6;

// A stretch of time passing shorter than this that ends in a crossing counts
// towards the Zeno limit (1000 in a row): chattering processes end with a
// ZENO violation instead of a hang.
inline constexpr double kZenoStretch = 1e-6;

// Default error control of the adaptive integrator (Dormand-Prince 5(4)).
inline constexpr double kAdaptiveRtol = 1e-10;
inline constexpr double kAdaptiveAtol = 1e-10;

// The planner's error control when it simulates its own search steps. The
// validator, and the planner's continuous-time check of the plan it found,
// keep kAdaptiveRtol. Measured on the rover: the same states expanded and
// the same optimal cost bit for bit (3 m and 5 m), and the 3 m search takes
// 0.39 s instead of 0.53 s.
inline constexpr double kPlannerAdaptiveRtol = 1e-7;

// Default substep of the fixed-step integrators (RK4, Euler) in seconds.
inline constexpr double kFixedStep = 1e-3;

// Default longest stretch of time passing between two checks of the watched
// conditions; a condition that becomes true and false again within one such
// stretch can be missed. Crossings found are then located to kCrossingTime.
inline constexpr double kScanStep = 0.1;

// Agreement required by the property test between a coarse and a fine
// simulation of the same random task (fluent values, relative to max(1,|x|)).
inline constexpr double kPropertyValue = 1e-6;

}  // namespace tol

// lhs op rhs, true in a band of width `slack` around the boundary, the way
// VAL reads it: with slack s, (< a b) is a < b + s, (> a b) is a > b - s,
// (= a b) is |a - b| <= s and (!= a b) is |a - b| > s. With s = 0 this is
// the exact comparison of expression.h. NaN (an undefined fluent) makes
// every comparison false.
inline bool compare_with_slack(double lhs, CmpOp op, double rhs, double slack) {
  switch (op) {
    case CmpOp::LT: return lhs < rhs + slack;
    case CmpOp::LE: return lhs <= rhs + slack;
    case CmpOp::EQ: return std::fabs(lhs - rhs) <= slack;
    case CmpOp::NE: return std::fabs(lhs - rhs) > slack;
    case CmpOp::GE: return lhs >= rhs - slack;
    case CmpOp::GT: return lhs > rhs - slack;
  }
  return false;
}

}  // namespace pddl::core
