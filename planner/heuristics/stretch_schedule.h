// A lower bound on the metric still to pay that keeps the order of a
// journey with forced stops: drive, dwell, drive, dwell, ..., drive.
//
// The progress bound (progress_bound.h) places progress and dwell in the
// cheapest time slices wherever they fit; it may put the whole journey's
// progress first and every dwell last. But the progress after a reset
// cannot start before the stretch before it has come to rest and the dwell
// has ended, and no stretch can reach full speed at once (kinematic_bound.h).
//
// A plan from the current state is: the current stretch (progress l0, at
// most first_cap), then k times a dwell of d seconds and a stretch from rest
// (progress l_i, at most the gain). Each part starts no earlier than in the
// schedule where every earlier part takes its least time (T(l) for a
// stretch, d for a dwell). Slice rates are non-decreasing in time (suffix
// minima), so each part costs at least what it would in that schedule:
//  - a dwell: the sum of the dwell mode's least rate over its d seconds;
//  - a stretch starting at sigma: its progress by sigma + u is at most the
//    speed envelope's integral U(u), and a unit of progress in slice k costs
//    at least kappa_k, so at least sum_k kappa_k (progress placed as early
//    as U allows); or, by the slices' lines R >= alpha + gamma rho, at least
//    alpha over its T(l) seconds plus gamma over its progress. The larger.
// The bound is the least, over the split l0, l1, ..., of the sum: a dynamic
// program over (start, progress left, resets left), precomputed for the
// stretches from rest, with only the current stretch evaluated per state.
// [RestStartsOnAnInstant] On the command lattice a stretch from rest makes
// no progress before a command changes a, at a decision instant: the
// table's starts are the instants, and a dwell ending at t is followed by a
// stretch from the first instant at or after t. Off the lattice the starts
// are slices, rounded down. Every other rounding (progress cells) goes
// towards less progress, so towards a smaller bound. The table holds "at
// least j pairs" (up to a number its budget allows, then "at least that
// many"), so plans that reset more often than they must are covered too.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/task/state.h"
#include "planner/heuristics/kinematic_bound.h"
#include "planner/heuristics/stretch_cost.h"

namespace pddl::planner {

// Lines under the rate kept per slice (besides kappa, the line through 0).
constexpr std::size_t kRateLines = 5;

// Per slice of `width` seconds from time 0 to the deadline, suffix-minimised
// lower bounds on the metric's rate: per unit of progress (kappa), per second
// in the dwell mode (dwell), and lines R >= alpha[j] + gamma[j] rho.
struct SliceRates {
  double width = 0.25;
  std::vector<double> kappa, dwell;
  std::array<std::vector<double>, kRateLines> alpha, gamma;
  // Per slice, the hull under the rate as a function of the progress rate
  // (stretch_cost.h); empty: the stretches are costed by the lines only.
  std::vector<RateHull> hulls;
  // Per slice and per acceleration of the command lattice (lowest first),
  // the same with the acceleration held there; empty: not known.
  std::vector<std::vector<RateHull>> accel_hulls;
};

class StretchSchedule {
 public:
  StretchSchedule(SliceRates rates, KinematicBound& kinematics, double gain, double dwell_seconds,
                  double max_progress, int max_resets, BrakingEntry braking = {});

  // From state s at time `now`: `progress` still to make, `resets` still
  // needed, the current stretch making at most `first_cap`; `in_dwell` with
  // `dwell_left` seconds of it to go. +inf: no schedule fits the deadline.
  double estimate(const core::State& s, double now, double progress, int resets, double first_cap,
                  bool in_dwell, double dwell_left);

 private:
  std::size_t slices() const { return rates_.kappa.size(); }
  // Cost of a stretch over the slices from `start`, with progress envelope
  // `env` (entry m: progress by the end of slice start + m), for every length
  // i * spacing, i < cells, lasting at least times[i] seconds; +inf past the
  // deadline.
  // The lines' time terms are taken over [from, max(from + times[i],
  // until)] exactly (from >= start's slice start is the stretch's earliest
  // start; until, an instant it must last to).
  void stretch_costs(std::size_t start, const std::vector<double>& env, const std::vector<double>& times,
                     std::size_t cells, std::vector<double>& out, double spacing, double from,
                     double until = 0.0) const;
  // A per-slice rate's prefix sums read at t, the slice holding t pro rata.
  double pro_rata(const std::vector<double>& prefix, const std::vector<double>& rate, double t) const;
  // Sum of line j's intercept over [t0, t1] seconds, slices taken pro rata.
  double line_time(std::size_t j, double t0, double t1) const;
  // Least cost of at least `resets` dwell-and-stretch pairs whose first
  // dwell starts at `t` or later, covering `cells` ([RestStartsOnAnInstant]:
  // on the lattice the stretch after it moves from the first decision
  // instant at or after the dwell's end). `seconds`: the first dwell's
  // length (negative: a whole dwell).
  double later(std::size_t resets, double t, std::ptrdiff_t cells, double seconds = -1.0) const;
  // The dwell of `seconds` from t, its rate summed pro rata over the slices
  // (+inf past the deadline).
  double dwell_at(double t, double seconds) const;
  // The table's row for a stretch from rest that may start moving no
  // earlier than t: the first instant at or after t on the lattice, else
  // the row of starts at or before t.
  std::size_t start_row(double t) const;
  double row_time(std::size_t row) const { return static_cast<double>(row) * row_step_; }
  // The table's parameters for `rows` rows: cells a stretch and pair layers.
  void size_table(std::size_t rows, int max_resets, double max_progress);
  void fill_table();

  SliceRates rates_;
  KinematicBound& kinematics_;
  double gain_, dwell_;
  double cell_ = 0.0;               // progress cell
  std::size_t stride_ = 1;          // slices between the table's starts (off the lattice)
  bool instant_rows_ = false;       // the table's rows are the decision instants
  double row_step_ = 0.0;           // seconds between the table's rows
  std::size_t rows_ = 0;
  std::size_t layers_ = 1;          // "at least j pairs" kept for j = 1 .. layers_
  bool table_known_ = false;        // the table says more than "pairs cost at least nothing"
  int fineness_ = 1;                // of the stretch programs (stretch_cost.h)
  bool monotone_ = false;           // kappa, alpha, gamma >= 0: longer, later stretches cost no less
  std::size_t stretch_cells_ = 0;   // cells of one stretch (to the gain)
  std::size_t progress_cells_ = 0;  // cells of the largest progress
  std::vector<double> dwell_prefix_;                              // per slice boundary: sum of rate * width
  std::vector<double> dwell_from_;                                // per slice: a whole dwell from its start
  std::array<std::vector<double>, kRateLines> alpha_prefix_;      // the same per line
  std::vector<double> times_, costs_, stop_, ends_;               // scratch of estimate()
  std::vector<double> rest_time_;                    // per cell: T from rest
  std::vector<double> rest_env_;                     // progress envelope from rest, per slice
  // cost_[row * stretch_cells_ + i]: a stretch from rest starting at the
  // row's time, i cells, the last of the plan; mid_cost_: one a dwell follows.
  std::vector<double> cost_, mid_cost_;
  // best_[j - 1][row * progress_cells_ + r]: a stretch from rest moving from
  // the row's time or later, then at least j - 1 more dwell-and-stretch
  // pairs (at least one while progress is left), covering r cells in all
  // (see fill_table()); j above layers_ reads layer layers_.
  std::vector<std::vector<double>> best_;
  // [TrajectoryCost] the stretches' own costs along the lattice's speed
  // profiles; the larger of it and the lines counts.
  std::optional<StretchCost> trajectory_;
  BrakingEntry braking_;
  std::vector<double> own_;  // scratch of estimate()
  void fill_costs();
  // [TrajectoryCost] of the current stretch from s into own_; false: none known.
  bool current_own(const core::State& s, double now, After next);
};

}  // namespace pddl::planner
