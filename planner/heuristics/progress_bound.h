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
#include "planner/analysis/dwell_landmark.h"
#include "planner/analysis/interval.h"
#include "planner/heuristics/kinematic_bound.h"
#include "planner/heuristics/stretch_schedule.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner {

class ProgressBound {
 public:
  static constexpr std::size_t kLines = kRateLines;
  ProgressBound(const core::Task& task, core::NumVarId accumulator, const AtomGroup* modes,
                const std::vector<Interval>& constraint_box, const std::vector<double>& clock_rate,
                double horizon, double dt = 1.0);

  // 0 when nothing is known.
  double estimate(const core::State& s);
  bool active() const { return !candidates_.empty(); }

 private:
  // x must reach `threshold` from below (or above, when !from_below) for an
  // achiever of an unmet goal atom to apply.
  struct Need {
    std::size_t goal_atom;  // index into goal_atoms_
    bool from_below;
    double threshold;
  };
  struct Candidate {
    core::NumVarId x;
    std::vector<Need> needs;               // one list per achiever, flattened
    std::vector<std::size_t> achiever_of;  // achiever index per need
    std::vector<std::int32_t> split_vars;  // fluents rho reads
  };

  // Bounds on one time slice [t0, t1] of absolute time.
  struct Slice {
    double t0 = 0, t1 = 0;
    double kappa = 0;                // least R / rho where rho can be > 0 (inf: no progress)
    double rho = 0;                  // largest rho
    std::vector<double> mode_rate;   // per member of modes_: least R
    // Lines under R: R >= alpha[j] + gamma[j] rho in every mode where x
    // progresses, and R >= alpha[j] in every mode (stretch_schedule.h).
    std::array<double, kLines> alpha{}, gamma{};
  };
  struct Profile {  // per (candidate, goal atom): slices up to the deadline
    std::vector<Slice> slices;
    double rho_max = 0;
    double width = 0;  // of every slice but the last
  };

  Slice slice(const Candidate& c, std::size_t goal, double t0, double t1);
  const Profile& profile(const Candidate& c, std::size_t goal);
  // The bound that keeps the order of stretches and dwells
  // (stretch_schedule.h); 0 when no kinematic chain and landmark apply.
  double in_order(std::size_t ci, std::size_t g, std::size_t k, const Profile& prof, const core::State& s,
                  double progress, double theta);
  double cheapest(const Profile& p, double now, double progress, double dwell, std::size_t dwell_mode);

  const core::Task& task_;
  core::NumVarId accumulator_;
  const AtomGroup* modes_;
  std::vector<Interval> constraint_box_;
  std::vector<double> clock_rate_;
  double horizon_;
  // Per goal atom, per clock-like fluent: the largest value any achiever allows.
  std::vector<std::vector<double>> clock_bound_;
  std::vector<core::AtomId> goal_atoms_;
  std::vector<std::vector<std::size_t>> achievers_;  // per goal atom: action indices
  std::vector<Candidate> candidates_;
  // [candidate][goal atom][achiever]: the dwell landmark, if any.
  std::vector<std::vector<std::vector<std::optional<DwellLandmark>>>> dwell_;
  // [candidate][goal atom][achiever]: the kinematic bound, if any.
  std::vector<std::vector<std::vector<std::optional<KinematicBound>>>> kinematic_;
  std::vector<std::vector<std::vector<double>>> kinematic_progress_;  // the progress it was sized for
  std::vector<std::vector<std::vector<std::optional<StretchSchedule>>>> schedules_;  // built on first use
  // [candidate][goal atom][achiever]: the landmark's dwell mode as an index
  // into the mode group.
  std::vector<std::vector<std::vector<std::size_t>>> dwell_mode_index_;
  // Clock-like fluents are origin + rate * time in every state.
  std::vector<double> clock_origin_;
  bool have_origin_ = false;
  std::vector<std::optional<Profile>> profiles_;  // [candidate * goal atoms + goal atom], built on first use
  std::vector<Interval> box_;
  IntervalScratch scratch_;
  std::vector<std::pair<double, double>> lp_;  // scratch: (cost difference, seconds)
  std::vector<std::pair<double, double>> pieces_, hull_;  // scratch of slice(): (least R, largest rho)
  std::vector<double> gap_, theta_;             // scratch of estimate(), per achiever
};

}  // namespace pddl::planner
