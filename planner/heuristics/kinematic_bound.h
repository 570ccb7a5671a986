// A kinematic lower bound on the time the rest of a plan needs to make its
// progress: the rover cannot reach full speed at once, nor stop at once, and
// every stretch between two coolings starts and ends at rest.
//
// The chain it rests on (speed, acceleration, token, rest at the seams) is
// read off the task by analysis/kinematic_chain.h.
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

#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/kinematics/kinematic_chain.h"

namespace pddl::planner {

// Braking from speed v at the switch into a braking mode: a := 0, then
// a' = -jerk until rest.
inline double braking_time(double v, double jerk) { return v > 0 ? std::sqrt(2.0 * v / jerk) : 0.0; }
inline double braking_distance(double v, double jerk) { return (2.0 / 3.0) * v * braking_time(v, jerk); }

class KinematicBound {
 public:
  // dt: the search's step (commands only at its decision instants).
  // longest: the longest stretch the tables must cover (the landmark's
  // gain, or all the progress the plan needs).
  KinematicBound(const KinematicChain& chain, double dt, double longest);

  // Least time for the current stretch from s to come to rest having made
  // `length` of progress (+inf: impossible).
  // A lower bound on the progress the current stretch makes before it comes
  // to rest, however it brakes ([StopDistance]): a falls no faster than by
  // one command step per instant (per token) plus `jerk` per second, from
  // min(a0, 0), and never below a_lo; 0 where v can be stopped at once.
  double least_stop(const core::State& s) const;
  // The search's step: the decision instants are its multiples.
  double step() const { return dt_; }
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
  // The command lattice holds (the header comment): the stretch tables come
  // from the dynamic program, not the box.
  bool on_lattice() const { return lattice_; }
  // The lattice's extent in steps: v in [0, v_top] (of c dt), a in
  // [a_bottom, a_top] (of c).
  struct Range {
    int v_top, a_bottom, a_top;
  };
  Range lattice_range() const;
  // The accelerations of the lattice, a_lo to a_hi in command steps (empty
  // off the lattice).
  std::vector<double> lattice_accels() const;
  // State s's (v, a) in lattice steps, when it is a lattice point (within
  // 1e-6 relative; v >= 0).
  std::optional<std::pair<int, int>> lattice_point(const core::State& s) const;
  // s is at a decision instant whose command token is spent: no command
  // before the next instant.
  bool token_spent(const core::State& s) const;
  double grid() const { return grid_; }
  // Least time to cover `length` from rest to rest (tests).
  double rest_time(double length) const;

 private:
  // (earliest end, most progress) of the ways a stretch can come to rest;
  // every real stretch ends no earlier, with no more progress, than one.
  using Endings = std::vector<std::pair<double, double>>;
  // command_now: a command may still be given at the first instant.
  Endings lattice_endings(int v_index, int a_index, bool command_now) const;
  Endings box_endings(double v0) const;
  Endings braking_endings(double v0, double a0) const;
  // Per distance cell j: the least end among endings covering j cells.
  std::vector<double> table(const Endings& endings, std::size_t cells) const;
  // The current stretch's table for state s.
  const std::vector<double>& current_table(const core::State& s);

  // How many commands can have been given by t seconds from now: one per
  // decision instant, and no more than the tokens (`held` now, the next due
  // `phase` seconds from now) allow.
  double commands_by(double t, bool held, double phase) const;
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
