#include "planner/heuristics/stretch_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pddl::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kCellsPerStretch = 256;
// The table keeps starts every stride_ slices: 1, or more where the table
// would otherwise fall below kWantCells cells a stretch (a long journey),
// as long as a dwell spans a stride.
constexpr std::size_t kWantCells = 64;
constexpr std::size_t kCurrentStep = 1;  // cells between the current stretch's candidates
// The pairs table holds (resets + 1) x rows x progress cells doubles: on a
// long journey (the 50 m rover: 39 resets, 4096 slices, 5000 cm) that is
// over 10 GB at 256 cells a stretch. Coarser cells keep it within the
// budget; progress is still rounded down, so the bound stays admissible,
// only less tight.
constexpr double kTableBudget = 1 << 26;  // doubles (512 MB)
constexpr std::size_t kMinCellsPerStretch = 8;

std::size_t cells_per_stretch(std::size_t rows, int max_resets, double max_progress, double gain) {
  const double stretches = std::ceil(max_progress / gain) + 2;
  const double per_cell = static_cast<double>(std::max(max_resets, 1) + 1) * static_cast<double>(rows) * stretches;
  const double fit = std::floor(kTableBudget / per_cell);
  return static_cast<std::size_t>(std::clamp(fit, static_cast<double>(kMinCellsPerStretch),
                                             static_cast<double>(kCellsPerStretch)));
}
}  // namespace

StretchSchedule::StretchSchedule(SliceRates rates, KinematicBound& kinematics, double gain, double dwell_seconds,
                                 double max_progress, int max_resets, BrakingEntry braking)
    : rates_(std::move(rates)), kinematics_(kinematics), gain_(gain), dwell_(dwell_seconds), braking_(braking) {
  const std::size_t n = slices();
  const double w = rates_.width;
  const std::size_t lag_slices = static_cast<std::size_t>(std::floor(dwell_ / w + 1e-9));
  auto cells_at = [&](std::size_t stride) {
    return cells_per_stretch((n + stride - 1) / stride, max_resets, max_progress, gain_);
  };
  stride_ = 1;
  while (cells_at(stride_) < kWantCells && 2 * stride_ <= lag_slices) stride_ *= 2;
  const std::size_t cells = cells_at(stride_);
  cell_ = gain_ / static_cast<double>(cells);
  stretch_cells_ = cells + 1;
  progress_cells_ = static_cast<std::size_t>(std::ceil(max_progress / cell_)) + 2;
  max_resets_ = static_cast<std::size_t>(std::max(0, max_resets));
  monotone_ = true;
  for (std::size_t i = 0; i < n; ++i) {
    monotone_ = monotone_ && rates_.kappa[i] >= 0.0;
    for (std::size_t j = 0; j < kRateLines; ++j) monotone_ = monotone_ && rates_.alpha[j][i] >= 0.0 && rates_.gamma[j][i] >= 0.0;
  }
  dwell_prefix_.assign(n + 1, 0.0);
  for (auto& a : alpha_prefix_) a.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    dwell_prefix_[i + 1] = dwell_prefix_[i] + rates_.dwell[i] * w;
    for (std::size_t j = 0; j < kRateLines; ++j) alpha_prefix_[j][i + 1] = alpha_prefix_[j][i] + rates_.alpha[j][i] * w;
  }
  rest_time_.resize(stretch_cells_);
  for (std::size_t i = 0; i < stretch_cells_; ++i) rest_time_[i] = kinematics_.rest_time(static_cast<double>(i) * cell_);
  rest_env_ = kinematics_.rest_envelope(w, n);
  fill_costs();

  // best_[j][row * P + r]: the least cost of at least j dwell-and-stretch
  // pairs from the row's slice covering r cells. At least j pairs are one
  // pair, then at least j - 1 more (at least one more while progress is
  // left); at least none covering r > 0 cells is at least one. Each pair
  // ends in a later slice than it starts (the dwell lasts a slice or more),
  // so the rows are filled from the deadline backwards. Starts are kept every
  // stride_ slices: a start is rounded down to one (earlier, so no dearer:
  // every cost is non-decreasing in time).
  const std::size_t P = progress_cells_;
  const std::size_t lag = static_cast<std::size_t>(std::floor(dwell_ / w + 1e-9));
  const std::size_t rows = (n + stride_ - 1) / stride_;
  best_.assign(std::max<std::size_t>(max_resets_, 1) + 1, std::vector<double>(rows * P, kInf));
  if (lag < stride_) {
    // A dwell shorter than a row of slices: nothing is known beyond "no pairs".
    for (std::size_t row = 0; row < rows; ++row) best_[0][row * P] = 0.0;
    return;
  }
  // Slices from a stretch's start to its earliest end, per cell.
  lag_of_.resize(stretch_cells_);
  for (std::size_t i = 0; i < stretch_cells_; ++i) {
    const double t = rest_time_[i] / w;
    lag_of_[i] = std::isfinite(t) ? static_cast<std::size_t>(std::floor(t)) : n;
  }
  const std::size_t deepest = best_.size() - 1;
  for (std::size_t row = rows; row-- > 0;) {
    const std::size_t s = row * stride_;
    const double dwell = dwell_cost(s, dwell_);
    const std::size_t go = s + lag;
    for (std::size_t j = deepest; j >= 1; --j) {
      double* out = &best_[j][row * P];
      if (!std::isfinite(dwell) || go >= n) continue;  // stays +inf
      for (std::size_t r = 0; r < P; ++r) out[r] = dwell + stretch_then(go, r, j);
    }
    // At least no pairs: nothing if nothing is left, else at least one.
    best_[0][row * P] = 0.0;
    for (std::size_t r = 1; r < P; ++r) best_[0][row * P + r] = best_[1][row * P + r];
  }
}

// cost_ and mid_cost_: per start slice and length, the larger of the lines'
// bound and [TrajectoryCost].
void StretchSchedule::fill_costs() {
  const std::size_t n = slices();
  const double w = rates_.width;
  cost_.assign(n * stretch_cells_, kInf);
  if (!rates_.hulls.empty() && kinematics_.on_lattice()) {
    trajectory_.emplace(kinematics_, w, rates_.hulls, rates_.accel_hulls, cell_, stretch_cells_, braking_);
    if (!trajectory_->usable()) trajectory_.reset();
    rates_.hulls = {};  // sampled into the trajectory's tables
    rates_.accel_hulls = {};
  }
  mid_cost_.assign(n * stretch_cells_, kInf);
  std::vector<double> row;
  for (std::size_t s = 0; s < n; ++s) {
    stretch_costs(s, rest_env_, rest_time_, stretch_cells_, row, cell_, static_cast<double>(s) * w);
    std::vector<double> mid = row;
    if (trajectory_) {
      trajectory_->from_rest(static_cast<double>(s) * w, After::kGoal, own_);
      for (std::size_t i = 0; i < stretch_cells_; ++i) row[i] = std::max(row[i], own_[i]);
      trajectory_->from_rest(static_cast<double>(s) * w, After::kDwell, own_);
      for (std::size_t i = 0; i < stretch_cells_; ++i) mid[i] = std::max(mid[i], own_[i]);
    }
    std::copy(row.begin(), row.end(), cost_.begin() + static_cast<std::ptrdiff_t>(s * stretch_cells_));
    std::copy(mid.begin(), mid.end(), mid_cost_.begin() + static_cast<std::ptrdiff_t>(s * stretch_cells_));
  }

}

double StretchSchedule::stretch_then(std::size_t go, std::size_t r, std::size_t j) const {
  const std::size_t n = slices(), P = progress_cells_;
  const double* cost = &mid_cost_[go * stretch_cells_];  // a dwell follows
  const double* last = j - 1 == 0 ? &cost_[go * stretch_cells_] : cost;
  const std::vector<double>& rest = best_[std::max<std::size_t>(j - 1, 1)];  // pairs after a stretch that leaves progress
  double least = kInf;
  // The stretch covers [i, i + 1) cells, less than r: the rest is for at
  // least max(j - 1, 1) pairs after it.
  const std::size_t top = std::min(r, stretch_cells_);
  for (std::size_t i = 0; i < top; ++i) {
    if (!std::isfinite(cost[i])) break;  // longer stretches only end later
    const std::size_t end = go + lag_of_[i];
    if (end >= n) break;                 // no time for the pairs after it
    least = std::min(least, cost[i] + rest[(end / stride_) * P + (r - i - 1)]);
  }
  // Or all of it: at least r cells, as cheap as exactly r.
  if (r < stretch_cells_ && std::isfinite(last[r])) least = std::min(least, last[r] + later(j - 1, go + lag_of_[r], 0));
  return least;
}

bool StretchSchedule::current_own(const core::State& s, double now, After next) {
  return trajectory_ && trajectory_->current(s, now, next, own_);
}

double StretchSchedule::dwell_cost(std::size_t start, double seconds) const {
  const std::size_t end = start + static_cast<std::size_t>(std::floor(seconds / rates_.width + 1e-9));
  if (end > slices()) return kInf;
  return dwell_prefix_[end] - dwell_prefix_[start];
}

double StretchSchedule::line_time(std::size_t j, double t0, double t1) const {
  const double w = rates_.width;
  auto at = [&](double t) {
    const double q = std::clamp(t / w, 0.0, static_cast<double>(slices()));
    const std::size_t k = std::min(static_cast<std::size_t>(std::floor(q)), slices() - 1);
    return alpha_prefix_[j][k] + rates_.alpha[j][k] * (q - static_cast<double>(k)) * w;
  };
  return t1 > t0 ? at(t1) - at(t0) : 0.0;
}

void StretchSchedule::stretch_costs(std::size_t start, const std::vector<double>& env, const std::vector<double>& times,
                                    std::size_t cells, std::vector<double>& out, double spacing, double from,
                                    double until) const {
  const std::size_t n = slices();
  out.assign(cells, kInf);
  if (cells == 0) return;
  out[0] = 0.0;
  // Walk the envelope once; lengths i * cell_ in increasing order.
  double by_kappa = 0.0, before = 0.0;  // sums over the slices before m
  std::array<double, kRateLines> by_gamma{}, before_from{};
  for (std::size_t j = 0; j < kRateLines && monotone_; ++j) before_from[j] = line_time(j, 0.0, from);
  std::size_t m = 0;
  for (std::size_t i = 1; i < cells; ++i) {
    const double length = static_cast<double>(i) * spacing;
    if (!std::isfinite(times[i])) return;
    // Advance while slice m ends before the length is reached.
    while (start + m < n && m < env.size() && env[m] < length) {
      by_kappa += rates_.kappa[start + m] * (env[m] - before);
      for (std::size_t j = 0; j < kRateLines; ++j) by_gamma[j] += rates_.gamma[j][start + m] * (env[m] - before);
      before = env[m];
      ++m;
    }
    if (start + m >= n || m >= env.size()) return;  // the rest does not fit before the deadline
    const double part = length - before;  // in slice m
    double best = by_kappa + rates_.kappa[start + m] * part;
    const std::size_t end = start + static_cast<std::size_t>(std::floor(times[i] / rates_.width));
    if (end > n) return;
    // [ExactLineTime] with non-negative intercepts the pro rata sum over
    // the stretch's own seconds is no more than its cost; otherwise whole
    // slices from the start, as before.
    const double to = std::clamp(std::max(from + times[i], until) / rates_.width, 0.0, static_cast<double>(n));
    const std::size_t k = std::min(static_cast<std::size_t>(to), n - 1);  // the slice `to` falls in
    const double into = (to - static_cast<double>(k)) * rates_.width;
    for (std::size_t j = 0; j < kRateLines; ++j) {
      const double time_part = monotone_ ? alpha_prefix_[j][k] + rates_.alpha[j][k] * into - before_from[j]
                                         : alpha_prefix_[j][end] - alpha_prefix_[j][start];
      best = std::max(best, time_part + by_gamma[j] + rates_.gamma[j][start + m] * part);
    }
    out[i] = best;
  }
}

double StretchSchedule::later(std::size_t resets, std::size_t slice, std::ptrdiff_t cells) const {
  resets = std::min(resets, best_.size() - 1);  // at least more pairs cost at least as much
  const std::size_t r = std::min<std::size_t>(progress_cells_ - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, cells)));
  if (slice >= slices()) return resets == 0 && r == 0 ? 0.0 : kInf;
  return best_[resets][(slice / stride_) * progress_cells_ + r];
}

double StretchSchedule::estimate(const core::State& s, double now, double progress, int resets, double first_cap,
                                 bool in_dwell, double dwell_left) {
  if (!(progress > 0.0)) return 0.0;
  const double w = rates_.width;
  const std::size_t n = slices();
  const std::size_t here = static_cast<std::size_t>(std::max(0.0, std::floor(now / w)));
  if (here >= n) return kInf;
  const std::ptrdiff_t need = static_cast<std::ptrdiff_t>(std::floor(progress / cell_));
  const std::size_t k = static_cast<std::size_t>(std::max(0, resets));
  if (in_dwell && k >= 1) {
    // The dwell now, then a stretch from rest, then k - 1 more pairs.
    const double dwell = dwell_cost(here, dwell_left);
    const std::size_t go = here + static_cast<std::size_t>(std::floor(dwell_left / w + 1e-9));
    if (!std::isfinite(dwell) || go >= n) return kInf;
    const std::size_t r = std::min<std::size_t>(progress_cells_ - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, need)));
    const double least = dwell + stretch_then(go, r, k);
    return least;
  }
  // The current stretch, then k (or more) pairs. If it covers less than
  // the progress, [i, i + 1) cells, something is left: at least one pair.
  const std::vector<double>& env = kinematics_.progress_envelope(s, w, n - here);
  const std::size_t after = std::max<std::size_t>(k, 1);
  // Candidates every kCurrentStep cells: [i, i + kCurrentStep) of them,
  // costed at the lower end, leaving at least need - i - kCurrentStep.
  const std::size_t cells = std::min<std::size_t>(
      stretch_cells_, static_cast<std::size_t>(std::floor(std::min(first_cap, progress) / cell_)) + 1);
  const std::size_t picks = (cells + kCurrentStep - 1) / kCurrentStep;
  times_.resize(picks);
  {
    const std::vector<double>& table = kinematics_.current_times(s);
    const double grid = kinematics_.grid();
    for (std::size_t p = 0; p < picks; ++p) {
      const std::size_t j = static_cast<std::size_t>(std::floor(static_cast<double>(p * kCurrentStep) * cell_ / grid));
      times_[p] = table[std::min(j, table.size() - 1)];
    }
  }
  stretch_costs(here, env, times_, picks, costs_, cell_ * kCurrentStep, now);
  // [StopDistance] the current stretch travels at least the least stopping
  // distance, whatever progress it is counted for; a longer stretch costs
  // no less (monotone_), so each candidate costs at least that one.
  const double stop = monotone_ ? kinematics_.least_stop(s) : 0.0;
  if (stop > 0.0 && picks > 0) {
    ends_.assign({0.0, times_[0]});
    stretch_costs(here, env, ends_, 2, stop_, stop, now);
    for (std::size_t p = 0; p < picks; ++p) costs_[p] = std::max(costs_[p], stop_[1]);
  }
  // [TrajectoryCost] a candidate leaves progress for later: a dwell follows it.
  if (current_own(s, now, After::kDwell))
    for (std::size_t p = 0; p < picks; ++p) costs_[p] = std::max(costs_[p], own_[std::min(p * kCurrentStep, own_.size() - 1)]);
  double least = kInf;
  for (std::size_t p = 0; p < picks; ++p) {
    const std::size_t i = p * kCurrentStep;
    const double length = static_cast<double>(i) * cell_;
    if (length >= progress) break;
    if (!std::isfinite(costs_[p])) break;
    const std::size_t end = here + static_cast<std::size_t>(std::floor(times_[p] / w));
    least = std::min(least, costs_[p] + later(after, end, need - static_cast<std::ptrdiff_t>(i + kCurrentStep)));
  }
  // Or all of the progress in the current stretch.
  if (progress <= first_cap) {
    const double t = kinematics_.current_time(s, progress);
    double c = kInf;
    if (std::isfinite(t)) {
      // [GoalOnADecisionInstant] the goal's achiever is an action, so when
      // this stretch is the last it lasts to the first decision instant at
      // or after its earliest rest.
      const double dt = kinematics_.step();
      const double until = k == 0 && dt > 0 ? std::ceil((now + t) / dt - 1e-9) * dt : 0.0;
      ends_.assign({0.0, t});
      stretch_costs(here, env, ends_, 2, costs_, std::max(progress, stop), now, until);  // lengths 0 and the progress
      c = costs_[1];
      if (current_own(s, now, k >= 1 ? After::kDwell : After::kGoal))
        c = std::max(c, own_[std::min(own_.size() - 1, static_cast<std::size_t>(std::floor(progress / cell_)))]);
    }
    if (std::isfinite(c)) least = std::min(least, c + later(k, here + static_cast<std::size_t>(std::floor(t / w)), 0));
  }
  return least;
}

}  // namespace pddl::planner
