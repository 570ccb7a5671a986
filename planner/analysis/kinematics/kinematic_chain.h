// The kinematic chain: the facts about speed, acceleration and a command
// token that make a progress fluent move like a vehicle (the rover: d' = v,
// v' = a, speed commands gated by a 1 s tick, braking at a constant jerk).
// Read off the grounded task once (analysis/task_facts.h); the kinematic
// bound (heuristics/kinematic_bound.h) turns it into least stretch times.
// The steps of the chain, each checked on the grounded task:
//  1. Speed: every process that changes the progress fluent x does so at
//     exactly the rate of one fluent v (the rover: d' = v), and v is bounded
//     above by the global constraints (v <= v-max). Discrete changes of v
//     only set it to a constant <= 0, and only where v <= 0 already holds
//     (halt, arrest), so v never jumps up, and only a stop makes it 0.
//  2. Acceleration: every process that changes v does so at exactly the
//     rate of one fluent a (v' = a), bounded by the constraints to
//     [a_lo, a_hi]. Processes only ever lower a (the automatic braking, at
//     most `jerk` per second). Discrete changes of a are assignments of 0
//     (events), or commands: `increase a c` / `decrease a c`, c constant,
//     in actions that need and consume a token atom (ready).
//  3. Token: only events add the token, each needing clock >= n and adding
//     P to n, the only change n ever sees. So a token comes at most once per
//     P of clock, and (events firing at most once per instant, actions only
//     at the search's decision instants dt apart) at most one command per
//     instant. A command not gated so makes that direction unlimited.
//  4. Rest at the seams: the achiever of the goal needs v <= 0 (arrive: v =
//     0). If a dwell landmark gives the forced stops (dwell_landmark.h),
//     every effect that enters its mode needs v <= 0 and sets a to at most 0,
//     nothing in that mode raises v or a, so each stretch after a reset
//     starts at rest with a <= 0 and covers at most the landmark's gain.

#pragma once

#include <optional>
#include <vector>

#include "core/task/task.h"
#include "planner/analysis/dwell_landmark.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner {

struct KinematicChain {
  core::NumVarId speed;          // v
  core::NumVarId accel;          // a
  double v_max = 0.0;            // upper bound of v
  double a_lo = 0.0, a_hi = 0.0; // bounds of a
  double step_up = 0.0;          // largest command increase of a (inf: not gated)
  double step_down = 0.0;        // largest command decrease of a (inf: not gated)
  double jerk = 0.0;             // largest rate at which processes lower a
  bool instant_stop = false;     // v can be set to <= 0 while still moving
  bool stops_at_zero = true;     // every discrete change of v sets it to exactly 0
  // a changes while moving only by commands or on entering a braking mode,
  // and is 0 when a stretch starts after a reset (the lattice holds).
  bool lattice_safe = true;
  // Commands never apply in the modes where processes lower a, and entering
  // or leaving those modes sets a := 0: a deceleration is shaped by one or
  // the other, not both.
  bool exclusive = false;
  // The processes that lower a do so at one constant rate (the braking is
  // then exactly known), and in those modes nothing else changes a before
  // the rover is at rest.
  bool jerk_exact = false;
  std::vector<core::AtomId> jerk_modes;
  // The token: an atom that gated commands need and consume, added only by
  // events needing clock >= tick and adding period to tick.
  core::AtomId token;
  core::NumVarId tick, clock;
  double period = 0.0;           // of clock
  double clock_rate = 1.0;
  bool has_token = false;
};

// The chain for progress fluent x towards the goal achiever `action`, with
// the landmark's seams checked when `landmark` is given; nullopt when a step
// fails.
std::optional<KinematicChain> find_kinematic_chain(const core::Task& task, core::NumVarId x,
                                                   std::size_t action, const DwellLandmark* landmark,
                                                   const AtomGroup* modes,
                                                   const std::vector<Interval>& constraint_box,
                                                   const std::vector<double>& clock_rate);

}  // namespace pddl::planner
