// [TrajectoryCost] A lower bound on what one stretch costs, from the speed
// profiles the command lattice allows, each second costed at its own time.
//
// The ordered bound (stretch_schedule.h) costs a stretch by lines under the
// metric's rate, R >= alpha + gamma rho, one line for the whole stretch, and
// places its progress as early as the speed envelope allows. A real stretch
// spends seconds at low speed (speeding up, braking) where the line tangent
// at cruising speed is far below R, and its last seconds come late, where
// every rate is dearer. This bound follows the speed instead.
//
// Per slice k of time, H_k is the lower convex hull of (0, the least rate
// of any mode) and (largest rho, least rate) of every piece where x
// progresses (progress_bound.h builds it): R >= H_k(rho) in every state of
// the slice, and H_k is non-decreasing in rho (it starts at the least
// rate). Sampled at speeds g * delta and made non-decreasing in time by
// suffix minima, H_k(v) >= Hs[k][floor(v / delta)].
//
// On the command lattice (kinematic_bound.h) a stretch is a sequence of
// intervals between decision instants, each with a in {a - c, a, a + c}
// and v linear, ended by a halt, by reaching rest at an instant, or by the
// switch into the braking mode (a := 0, a' = -jerk) at any moment. A
// dynamic program backwards over the instants gives, for every instant q,
// lattice point (v, a) and progress l still to cover (in lattice units
// c dt^2 / 2, rounded down), the least cost W_q(v, a, l) of coming to rest
// having covered at least l. Each interval costs at least the sum over its
// sub-steps of Hs at the sub-step's start slice and its lowest speed; a
// braking switch in a sub-step costs the interval up to the sub-step's start
// plus the braking from the sub-step's lowest speed from then on (B,
// monotone in both), and covers at most the progress by the sub-step's end
// plus the braking from its highest speed. Every real stretch is one of
// these paths, so W bounds its cost.
//
// Braking is entered by an effect that needs the companion y (s, the
// distance since the last cooling) at least K (the rover: max-distance, s
// >= d-max). Within a stretch y grows with the progress, so a stretch that
// brakes has covered at least `need` = K - y0 by then. Tables: Wf brakes at
// any moment; Wh never brakes and ends where it halts; Wi never brakes and,
// since the goal's achiever is an action, lasts to the decision instant at
// or after its halt (at rest, at no less than H(0), the least rate of any
// state). A stretch covering l costs at least min(Wi(l), Wf(max(l, need)))
// before the goal and min(Wh(l), Wf(max(l, need))) before a dwell, or only
// Wf(max(l, need)) when only a braking mode leads into the dwell (the
// rover's arrest needs braking; Wh is then not kept).
//
// [BrakesAtTheThreshold] Where braking starts the moment y reaches K (the
// rover's max-distance is an event), a stretch that brakes covers exactly
// the distance r still to go to K by commands, then the braking from the
// speed u it has there: r + braking_distance(u). A second program, per
// instant, lattice point and r (in units, closed cells [m, m + 1]), gives
// the least cost of reaching K by commands (halts allowed) and braking from
// there, with u at least each of a few levels; covering l then needs
// braking_distance(u) >= l - r. Wf's switch at any moment is not needed.
//
// Decoupling: the parts after a stretch start no earlier than its least
// time (stretch_schedule.h); this bound is for the stretch's own cost. Both
// are lower bounds of the same plan, so their sum is one.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/dwell_landmark.h"
#include "planner/heuristics/kinematic_bound.h"

namespace pddl::planner {

// The hull per slice: (rho, least R) vertices, rho ascending.
using RateHull = std::vector<std::pair<double, double>>;

// What the task says of when braking can start and what follows it
// (progress_bound.cc reads them off; the defaults assume nothing).
struct BrakingEntry {
  bool known = false;         // every effect entering a braking mode needs y >= threshold
  core::NumVarId companion;   // y
  double threshold = 0.0;     // K
  double after_reset = 0.0;   // the largest value a reset gives y
  bool dwell_after_braking = false;  // only a braking mode leads into the dwell
  // [BrakesAtTheThreshold] braking starts the moment y reaches K while the
  // stretch moves by commands: every effect that adds a braking mode is an
  // event needing only y >= K and atoms every command needs, and only
  // entering braking, the dwell or the goal's achiever deletes those atoms.
  bool at_threshold = false;
};

// Reads it off the task for the chain's braking modes and the landmark's
// companion and dwell: every effect that adds a braking mode needs y >= K
// (K the least such over them), and y changes discretely only by resets to
// constants; whether only effects that need a braking mode enter the dwell.
BrakingEntry read_braking_entry(const core::Task& task, const KinematicChain& chain, const DwellLandmark& landmark);
// [BrakesAtTheThreshold] the at_threshold fact for threshold k
// (stretch_cost_threshold.cc).
bool brakes_at_threshold(const core::Task& task, const KinematicChain& chain, const DwellLandmark& landmark, double k);

// What follows a stretch: the goal's achiever (an action, so at a decision
// instant: a halt between two waits at rest for the next), or a dwell.
enum class After { kGoal, kDwell };

class StretchCost {
 public:
  // width: the slices' width (slice k is [k width, (k + 1) width)); hulls:
  // one per slice; tables hold `cells` entries of `cell` progress each.
  // accel_hulls: per slice, one per acceleration of the lattice (lowest
  // first), or none.
  // fineness (1 to 4): sub-steps of an interval 8 times it, of a braking
  // phase 32, 64, 128 or 256 (finer on journeys of many stretches, where the
  // error is paid once a stretch and the tables' seconds are small beside
  // the search's).
  StretchCost(const KinematicBound& kinematics, double width, const std::vector<RateHull>& hulls,
              const std::vector<std::vector<RateHull>>& accel_hulls, double cell, std::size_t cells,
              const BrakingEntry& braking, int fineness = 1);

  bool usable() const { return usable_; }
  // Entry i of `out`: the least cost of a stretch from rest whose first
  // command comes at the first decision instant at or after `time`, after
  // a reset, covering at least i cells, followed by `next`; +inf where none
  // does before the deadline.
  void from_rest(double time, After next, std::vector<double>& out);
  // The same for the current stretch from state s at time now. False where
  // s is neither on the lattice at a decision instant, at rest between two,
  // nor in the exactly known braking.
  bool current(const core::State& s, double now, After next, std::vector<double>& out);

 private:
  // Hs at the slice holding t (+inf past the last), with the acceleration
  // at lattice index ai (a_bottom_ ...), or any (ai < a_bottom_).
  double rate_at(double t, double v, int ai) const;
  double braking_cost(double t, double v, double a) const;  // exact braking from (v, a) at t to rest
  double brake(double t, double v) const;                   // B: braking from v, switched at t
  void backward();
  // W_q(v, a, .) into scratch_, by a command (or a halt) in the interval
  // from instant q, from W_{q+1}; switches: the braking endings that
  // interval allows, per progress covered (at least).
  // Commands of step lowest..highest (-1..1: any; 0..0: none now).
  void commands(std::size_t q, int vi, int ai, int lowest, int highest);
  void switches(std::size_t q, int vi, int ai, std::vector<double>& ends, int lowest, int highest) const;
  void row_at(std::size_t q, int vi, int ai, int lowest, int highest);  // both, into scratch_
  std::size_t row(std::size_t q, int vi, int ai) const {
    return ((q * vs_ + static_cast<std::size_t>(vi)) * as_ + static_cast<std::size_t>(ai - a_bottom_)) * (units_ + 1);
  }
  static constexpr int kMaxSub = 32;
  // cum[i]: the interval from instant time t0 at speed v with acceleration
  // index nai, costed over its first i sub-steps (both programs).
  void interval_costs(double t0, double v, int nai, std::array<double, kMaxSub + 1>& cum) const;
  // [BrakesAtTheThreshold] (stretch_cost_threshold.cc)
  std::size_t cross_row(std::size_t q, int vi, int ai) const {
    return ((q * vs_ + static_cast<std::size_t>(vi)) * as_ + static_cast<std::size_t>(ai - a_bottom_)) * (to_k_ + 1);
  }
  void plan_threshold();  // the levels and to_k_, or none
  // Per level, the row for (q, v, a) into cross_scratch_, from instant q + 1.
  void crossings(std::size_t q, int vi, int ai, int lowest, int highest);
  // Least braking stretch covering cell j, `need` to go to K, from the row
  // in cross_scratch_; +inf where none. `level`: 0 for the first cell, then
  // kept between calls for ascending j.
  double braking_at_threshold(std::size_t j, double need, std::size_t m, std::size_t& level) const;
  // `command`: one may still be given at instant q.
  void table(std::size_t q, int vi, int ai, bool command, double need, After next, std::vector<double>& out);

  const KinematicBound& kin_;
  bool usable_ = false;
  int sub_ = 8, brake_sub_ = 32;  // sub-steps of an interval, of a braking phase
  double width_ = 0.0, dt_ = 0.0, c_ = 0.0, dv_ = 0.0, unit_ = 0.0, jerk_ = 0.0, v_max_ = 0.0;
  int v_top_ = 0, a_bottom_ = 0, a_top_ = 0;
  std::size_t vs_ = 0, as_ = 0;
  bool braking_ = false;
  std::size_t slices_ = 0, instants_ = 0, units_ = 0;  // units_: the largest l (the tables' last cell)
  double cell_ = 0.0;
  std::size_t cells_ = 0;
  double delta_ = 0.0;                // speed grid of Hs
  std::size_t grid_ = 0;              // speeds per slice in Hs
  std::vector<double> hs_;            // [slice * grid_ + g], any acceleration
  std::vector<double> hs_accel_;      // [(slice * as_ + a) * grid_ + g], or empty
  std::vector<double> brake_;         // [slice * grid_ + g]: braking from speed g * delta at the slice's start
  // W: [row(q, v, a) + l], rounded down to float. kFree brakes at any
  // moment; kHalt never brakes and ends where it halts; kInstant never
  // brakes and lasts to the decision instant at or after its halt.
  enum Table { kFree, kHalt, kInstant, kTables };
  std::array<std::vector<float>, kTables> w_;
  std::array<std::vector<double>, kTables> scratch_;  // one row per table (backward(), table())
  std::vector<double> ends_;
  std::uint64_t rows_key_ = ~std::uint64_t{0};  // the (q, v, a, command) scratch_ holds, for table()
  BrakingEntry braking_entry_;
  // [BrakesAtTheThreshold] cross_[k][cross_row(q, v, a) + m]: reaching K,
  // m to m + 1 units away, at a speed of at least levels_[k], then braking.
  std::vector<double> levels_;
  std::vector<double> level_reach_;  // braking distance from each level
  std::size_t to_k_ = 0;  // the largest m
  std::vector<std::vector<float>> cross_;
  std::vector<std::vector<double>> cross_scratch_;
};

// x rounded down to a float, so that a stored bound stays a bound.
float round_down_to_float(double x);

}  // namespace pddl::planner
