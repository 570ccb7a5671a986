// A lower bound on the metric still to pay from the progress the goal still
// needs, for metrics that accumulate through processes (the rover's cost).
//
// Let x be a fluent that only processes change (the rover's distance d),
// with rate rho, and let the goal still need x to grow by D (read from the
// preconditions of the goal's achievers: arrive needs d >= d-final - tol).
// Let R be the metric's rate; R >= 0 everywhere (increments are checked to
// be non-negative). Time from now on is cut into slices. On slice k, with
// kappa_k the least R / rho and rho_max the largest rho over every state the
// rest of a plan may be in then (interval evaluation over the bounds global
// constraints give every fluent, with the clock-like fluents at their values
// in the slice, split into pieces along the fluents rho reads, per mode of
// an exactly-one group when one is known), a unit of progress made in slice
// k costs at least kappa_k and takes at least 1 / rho_max of its time.
//
// A dwell landmark (dwell_landmark.h) may add: the plan must still spend Y
// time units in a mode m2 where x cannot progress (the rover's cooling),
// where R is at least beta_k. The remaining cost is then at least the
// optimum of the linear program
//     minimise  sum_k kappa_k p_k + beta_k q_k
//     s.t.      sum_k p_k = D,  sum_k q_k = Y,  p_k / rho_max + q_k <= |slice k|
// over slices before the achievers' deadline (clock <= t-max). Replacing
// kappa_k and beta_k by their suffix minima makes them non-decreasing in k,
// which only lowers the optimum; then some optimum uses the earliest slices
// (an earlier slice is never dearer), and within them gives progress the
// time where kappa_k rho_max - beta_k is least. Both are computed exactly.
// More time needed than the deadline leaves is a proven dead end.
//
// With a kinematic chain (kinematic_bound.h) and a dwell landmark, the
// estimate is the larger of this LP and the bound that keeps stretches and
// dwells in order (stretch_schedule.h).
//
// Every step is a relaxation, so the bound never exceeds the true cost; if
// anything it needs is missing (unbounded fluents, external functions
// without an interval extension), kappa is 0 and so is the bound.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/kinematic_bound.h"
#include "planner/heuristics/stretch_schedule.h"

namespace pddl::planner {

class ProgressBound {
 public:
  static constexpr std::size_t kLines = kRateLines;
  // `facts.progress` must be set (an accumulator metric). dt: the search's
  // step, which the kinematic bound's command lattice needs.
  ProgressBound(const core::Task& task, const TaskFacts& facts, double dt = 1.0);

  // 0 when nothing is known.
  double estimate(const core::State& s);
  bool active() const { return !fluents().empty(); }

 private:
  // Bounds on one time slice [t0, t1] of absolute time.
  struct Slice {
    double t0 = 0, t1 = 0;
    double kappa = 0;                // least R / rho where rho can be > 0 (inf: no progress)
    double rho = 0;                  // largest rho
    std::vector<double> mode_rate;   // per member of modes_: least R
    std::vector<char> progresses;    // per member of modes_: x may progress there
    // Lines under R: R >= alpha[j] + gamma[j] rho in every mode where x
    // progresses, and R >= alpha[j] in every mode (stretch_schedule.h).
    std::array<double, kLines> alpha{}, gamma{};
    RateHull hull;  // the lower hull the lines are taken from, as (rho, R)
  };
  struct Profile {  // per (progress fluent, goal atom): slices up to the deadline
    std::vector<Slice> slices;
    double rho_max = 0;
    double width = 0;  // of every slice but the last
  };
  // Per (progress fluent, goal atom, achiever): what the kinematic chain and
  // the dwell landmark give, built at construction or on first use.
  struct Achiever {
    std::optional<KinematicBound> kinematic;
    double kinematic_progress = 0.0;  // the progress its tables were sized for
    std::optional<StretchSchedule> schedule;
    std::size_t dwell_mode = 0;       // the landmark's dwell mode, as an index into the group
  };

  const std::vector<ProgressFluent>& fluents() const { return progress_.fluents; }
  Slice slice(const ProgressFluent& c, std::size_t goal, double t0, double t1);
  Slice box_rates(const ProgressFluent& c, const std::vector<core::AtomId>& members, int pieces);
  // The hull of slice `sl` with fluent `fixed` held at `value` (per command
  // lattice acceleration, stretch_cost.h): only the modes where x progressed
  // in `sl` are evaluated again; the floor stays sl's.
  RateHull hull_with(const ProgressFluent& c, std::size_t goal, const Slice& sl, core::NumVarId fixed, double value,
                     int pieces);
  void slice_box(std::size_t goal, double t0, double t1);
  void piece_rates(const ProgressFluent& c, const IntervalContext& ctx, const std::vector<core::AtomId>& members,
                   Slice& out, int pieces);
  void rate_lines(Slice& out);
  Interval rate_of(const core::Process& p, core::NumVarId var, const IntervalContext& ctx);
  bool could_hold(const core::Condition& cond, core::AtomId m, const IntervalContext& ctx);
  bool must_hold(const core::Condition& cond, core::AtomId m, const IntervalContext& ctx);
  bool member(core::AtomId a) const;
  const Profile& profile(std::size_t ci, std::size_t goal);
  // The bound that keeps the order of stretches and dwells
  // (stretch_schedule.h); 0 when no kinematic chain and landmark apply.
  double in_order(std::size_t ci, std::size_t g, std::size_t k, const Profile& prof, const core::State& s,
                  double progress, double theta);
  double cheapest(const Profile& p, double now, double progress, double dwell, std::size_t dwell_mode);
  double goal_atom_bound(std::size_t ci, std::size_t g, const core::State& s);

  const core::Task& task_;
  const ProgressFacts& progress_;
  core::NumVarId accumulator_;
  const AtomGroup* modes_;
  std::vector<Interval> constraint_box_;  // the task's, with proven speed caps
  std::vector<double> clock_rate_;
  double horizon_;
  // [progress fluent][goal atom][achiever]
  std::vector<std::vector<std::vector<Achiever>>> achievers_;
  // Clock-like fluents are origin + rate * time in every state.
  std::vector<double> clock_origin_;
  bool have_origin_ = false;
  std::vector<std::optional<Profile>> profiles_;  // [fluent * goal atoms + goal atom], built on first use
  std::vector<char> is_mode_;  // by AtomId: a member of the mode group
  std::vector<Interval> box_;
  IntervalScratch scratch_;
  std::vector<std::pair<double, double>> lp_;  // scratch: (cost difference, seconds)
  std::vector<std::pair<double, double>> pieces_, hull_;  // scratch of slice(): (least R, largest rho)
  std::vector<double> gap_, theta_;             // scratch of estimate(), per achiever
};

}  // namespace pddl::planner
