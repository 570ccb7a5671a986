// The kinematic time bound: the least time until a motion (analysis/
// motion.h) can be in one of its target bands, position and speed at once,
// with the speed changing at most as fast as its acceleration bounds allow.
// For total-time metrics it is a lower bound on the time still to pass:
// every real trajectory has x' = k v and v' within [a_lo, a_hi], so the set
// of (x, v) it can reach after tau seconds (the bang-bang envelope) holds
// it, and the goal cannot come before that set meets a target.
//
// The reachable set after tau from (x0, v0) is convex: for a final speed
// vf within v0 + [a_lo, a_hi] tau, x lies between the trajectories that
// brake first and accelerate last and the reverse. It is tested at the
// instants a target can be met in the search's model: the ticks, and a
// tick plus the fractional part of a durative achiever's longest duration
// (its forced end). Jumps of v (a stop that sets v := 0 from |v| < 0.1)
// widen the speed bands they land in.
#pragma once

#include <vector>

#include "core/task/state.h"
#include "planner/analysis/kinematics/motion.h"

namespace pddl::planner {

class KinematicTime {
 public:
  KinematicTime(std::vector<Motion> motions, double dt, double horizon, std::vector<core::AtomId> goal_atoms);

  // Seconds the goal is at least away (0: nothing known; +inf: no target
  // can be reached before the horizon).
  double estimate(const core::State& s) const;
  bool active() const { return !motions_.empty(); }

 private:
  // Can the motion be in target `t` tau seconds after (x0, v0)?
  static bool reachable(const Motion& m, const MotionTarget& t, double x0, double v0, double tau);
  double first_time(const Motion& m, const MotionTarget& t, const core::State& s) const;

  std::vector<Motion> motions_;
  double dt_;
  double horizon_;
  std::vector<core::AtomId> goal_atoms_;
  // Scratch of estimate() and first_time(), kept to spare an allocation a
  // state (estimate() is called on every state the search generates).
  mutable std::vector<char> skip_, used_;
  mutable std::vector<double> least_, starts_;
};

}  // namespace pddl::planner
