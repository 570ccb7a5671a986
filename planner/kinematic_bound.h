// A kinematic lower bound on the time the rest of a plan needs to make its
// progress: the rover cannot reach full speed at once, nor stop at once, and
// every stretch between two coolings starts and ends at rest.
//
// The chain, each step checked on the grounded task (find_kinematic_chain):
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
//
// Stretches. In the modes where commands apply, a changes only at the
// search's decision instants, dt apart, by one command step c at a time, so
// at every instant a is a multiple of c and v one of c dt: a lattice. From a
// lattice point, a dynamic program over the instants (one command per
// instant at most, the box on a and v, the exact motion in between) finds,
// for every way the stretch can come to rest, when and after how much
// progress: a command that brings v to 0 (halt), or the switch into a mode
// where a process lowers a at the constant rate `jerk` from a := 0 (the
// automatic braking), at any moment between instants, then braking to rest.
// Every stretch of the real plan is one of these or later and shorter, so
// the least time among the endings that cover l bounds the time to cover l.
// A stretch after a reset starts at rest, a = 0, at most its first instant
// later. Where the lattice does not hold, v <= min(v0 + a_hi t, v_max,
// -a_lo (T - t)) (full acceleration, then full braking) bounds the progress
// instead.
//
// Speed. On the lattice, v is a multiple of c dt at every instant and linear
// in between, so no reachable state exceeds the largest multiple within
// v_max (the rover: 9 of 10 cm/s): speed_cap().
//
// What it gives: the least time of a stretch from rest or from the current
// state to rest, and an envelope on the progress from now (its integral of
// the speed bound). stretch_schedule.h puts them together into a bound on
// the metric.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/state.h"
#include "core/task.h"
#include "planner/dwell_landmark.h"
#include "planner/interval.h"
#include "planner/mutex_groups.h"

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

class KinematicBound {
 public:
  // dt: the search's step (commands only at its decision instants).
  // longest: the longest stretch the tables must cover (the landmark's
  // gain, or all the progress the plan needs).
  KinematicBound(const KinematicChain& chain, double dt, double longest);

  // Least time for the current stretch from s to come to rest having made
  // `length` of progress (+inf: impossible).
  double current_time(const core::State& s, double length);
  // The table behind it: entry j bounds the time to cover j * grid().
  const std::vector<double>& current_times(const core::State& s) { return current_table(s); }
  // Upper bounds on the progress from s by each of the times step, 2 step,
  // ..., count step from now: entry m bounds the progress by (m + 1) step.
  // Valid for the whole rest of the plan (speed never exceeds the envelope).
  const std::vector<double>& progress_envelope(const core::State& s, double step, std::size_t count);
  // The same for a stretch that starts at rest after a reset (a = 0, a
  // token possibly held and the next due at once).
  std::vector<double> rest_envelope(double step, std::size_t count) const;

  // The speed no reachable state exceeds, when the plan starts at (v0, a0):
  // on the command lattice v is a multiple of c dt at every instant and
  // linear in between, so at most the largest multiple within v_max (the
  // rover: 9 of 10). v_max when the lattice does not hold.
  double speed_cap(double v0, double a0) const;
  // Make the progress envelopes use `cap` (a proven speed bound).
  void use_speed_cap(double cap) { cap_ = std::min(chain_.v_max, cap); }

  const KinematicChain& chain() const { return chain_; }
  double grid() const { return grid_; }
  // Least time to cover `length` from rest to rest (tests).
  double rest_time(double length) const;

 private:
  // (earliest end, most progress) of the ways a stretch can come to rest;
  // every real stretch ends no earlier, with no more progress, than one.
  using Endings = std::vector<std::pair<double, double>>;
  Endings lattice_endings(int v_index, int a_index) const;
  Endings box_endings(double v0) const;
  Endings braking_endings(double v0, double a0) const;
  // Per distance cell j: the least end among endings covering j cells.
  std::vector<double> table(const Endings& endings, std::size_t cells) const;
  // The current stretch's table for state s.
  const std::vector<double>& current_table(const core::State& s);

  std::vector<double> envelope(double v0, double a0, bool held, double phase, double step,
                               std::size_t count) const;
  std::unordered_map<std::uint64_t, std::vector<double>> envelopes_;
  std::vector<double> envelope_scratch_;
  KinematicChain chain_;
  double dt_;
  double grid_ = 0.0;  // distance grid
  double cap_ = 0.0;   // speed bound of the progress envelopes
  double range_ = 0.0; // longest stretch the tables cover
  std::size_t cells_ = 0;       // distance cells of a stretch's table
  bool lattice_ = false;  // the command lattice holds (see above)
  std::vector<double> rest_;  // table from rest
  // Current-stretch tables, by lattice point.
  std::unordered_map<std::uint64_t, std::vector<double>> current_;
  std::vector<double> scratch_;
};

}  // namespace pddl::planner
