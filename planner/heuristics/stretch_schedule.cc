#include "planner/heuristics/stretch_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pddl::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kCellsPerStretch = 256;
constexpr std::size_t kMinCellsPerStretch = 8;
// Off the lattice the table keeps starts every stride_ slices: 1, or more
// where it would otherwise fall below kWantCells cells a stretch (a long
// journey), as long as a dwell spans a stride.
constexpr std::size_t kWantCells = 64;
constexpr std::size_t kCurrentStep = 1;  // cells between the current stretch's candidates
// The pairs table holds layers x rows x progress cells doubles and takes
// about as many times the cells of a stretch steps to fill. Both are
// bounded (the 50 m rover: 1,501 instants, 5,000 cm): finer cells first,
// then more layers ("at least j pairs" beyond the progress' own count
// only matter where the cells' rounding would let a plan reset less).
constexpr double kTableBudget = 1 << 26;  // doubles (512 MB)
// Inner steps of fill_table(): contiguous passes of a min and an add (the
// 50 m rover: 256 cells a stretch, 2 layers, about 6.4 * 10^9 in 10 s).
constexpr double kFillBudget = 8e9;
// The finer cells alone may take twice that (one layer): on the 100 m rover
// (3,001 instants, 10,000 cm) 256 cells a stretch instead of 128, about
// 1.3 * 10^10 steps. More layers beyond kFillBudget were not worth their
// time (the 50 m rover: 5 layers instead of 2, the same bound at the start).
constexpr double kCellFillBudget = 1.6e10;
// Instants of the lattice as the table's rows, up to this many.
constexpr std::size_t kMaxInstantRows = 1 << 14;
// A located event may leave a time a hair past the instant a bound says.
constexpr double kInstantSlack = 1e-6;
}  // namespace

StretchSchedule::StretchSchedule(SliceRates rates, KinematicBound& kinematics, double gain, double dwell_seconds,
                                 double max_progress, int max_resets, BrakingEntry braking)
    : rates_(std::move(rates)), kinematics_(kinematics), gain_(gain), dwell_(dwell_seconds), braking_(braking) {
  const std::size_t n = slices();
  const double w = rates_.width;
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
  // [RestStartsOnAnInstant] On the lattice a stretch from rest moves only
  // once a command has changed a, at a decision instant; with every rate
  // non-negative (monotone_) the wait before it costs no less than nothing.
  // So its start is rounded up to the instant, and the table's rows are the
  // instants. Elsewhere rows are slices (every stride_), starts rounded down.
  // The stretch programs' sub-steps: finer on journeys of many stretches.
  fineness_ = std::clamp(max_resets / 2, 1, 4);
  const double dt = kinematics_.step();
  const double horizon = static_cast<double>(n) * w;
  instant_rows_ = kinematics_.on_lattice() && monotone_ && dt > 0.0 && horizon / dt <= kMaxInstantRows;
  if (instant_rows_) {
    row_step_ = dt;
    // Instants 0, dt, ... up to the last slice's end: one there may still
    // start a stretch that makes no progress (the goal's action at once).
    rows_ = static_cast<std::size_t>(std::floor(horizon / dt + 1e-9)) + 1;
    size_table(rows_, max_resets, max_progress);
  } else {
    const std::size_t lag_slices = static_cast<std::size_t>(std::floor(dwell_ / w + 1e-9));
    stride_ = 1;
    for (;;) {
      rows_ = (n + stride_ - 1) / stride_;
      size_table(rows_, max_resets, max_progress);
      if (stretch_cells_ - 1 >= kWantCells || 2 * stride_ > lag_slices) break;
      stride_ *= 2;
    }
    row_step_ = w * static_cast<double>(stride_);
  }
  rest_time_.resize(stretch_cells_);
  for (std::size_t i = 0; i < stretch_cells_; ++i) rest_time_[i] = kinematics_.rest_time(static_cast<double>(i) * cell_);
  rest_env_ = kinematics_.rest_envelope(w, n);
  dwell_from_.resize(n);
  for (std::size_t k = 0; k < n; ++k) dwell_from_[k] = dwell_at(static_cast<double>(k) * w, dwell_);
  fill_costs();
  fill_table();
}

void StretchSchedule::size_table(std::size_t rows, int max_resets, double max_progress) {
  const double want = static_cast<double>(std::max(max_resets, 1));
  std::size_t cells = kCellsPerStretch;
  double layers = 1.0;
  for (;; cells /= 2) {
    const double progress = std::ceil(max_progress / (gain_ / static_cast<double>(cells))) + 2.0;
    const double entries = static_cast<double>(rows) * progress;
    const double fill = entries * static_cast<double>(cells);
    layers = std::min({want, std::floor(kTableBudget / entries), std::floor(kCellFillBudget / fill)});
    if (layers >= 1.0) layers = std::max(1.0, std::min(layers, std::floor(kFillBudget / fill)));
    if (layers >= 1.0 || cells / 2 < kMinCellsPerStretch) break;
  }
  layers_ = static_cast<std::size_t>(std::max(1.0, layers));
  cell_ = gain_ / static_cast<double>(cells);
  stretch_cells_ = cells + 1;
  progress_cells_ = static_cast<std::size_t>(std::ceil(max_progress / cell_)) + 2;
}

std::size_t StretchSchedule::start_row(double t) const {
  t = std::max(0.0, t);
  const double q = instant_rows_ ? std::ceil(t / row_step_ - kInstantSlack) : std::floor(t / row_step_);
  return q >= static_cast<double>(rows_) ? rows_ : static_cast<std::size_t>(q);
}

// best_[j - 1][row * P + r]: a stretch from rest moving from the row's time
// (or later) covering [i, i + 1) cells, less than r, then at least
// max(j - 1, 1) pairs covering the rest (a dwell from its earliest end,
// T(i) after its start, then the next stretch from the row at or after the
// dwell's end); or all r cells, then at least j - 1 pairs covering nothing.
// Each pair's next row is later than its first (a dwell lasts a row or
// more), so rows are filled from the deadline backwards; each row is then
// made no dearer than the next (a stretch may start later than its row).
void StretchSchedule::fill_table() {
  const std::size_t P = progress_cells_, C = stretch_cells_;
  best_.assign(layers_, std::vector<double>(rows_ * P, kInf));
  // A dwell shorter than a row: the table cannot move on from a row. Then
  // nothing is known of the pairs but that, with every rate non-negative,
  // they cost no less than nothing (estimate() gives up otherwise).
  table_known_ = row_step_ > 0.0 && (instant_rows_ ? dwell_ > kInstantSlack * row_step_ : dwell_ >= row_step_ * (1.0 - 1e-9));
  if (!table_known_) return;
  std::vector<double> head(C);
  std::vector<std::size_t> next(C);
  // Per layer and row: its last finite entry + 1 (+inf beyond), bounding
  // the passes that read it.
  std::vector<std::vector<std::size_t>> reach(layers_, std::vector<std::size_t>(rows_ + 1, 0));
  for (std::size_t row = rows_; row-- > 0;) {
    const double t = row_time(row);
    const double* mid = &mid_cost_[row * C];
    for (std::size_t i = 0; i < C; ++i) {
      const double end = t + rest_time_[i];
      const double dwell = std::isfinite(end) ? dwell_at(end, dwell_) : kInf;
      head[i] = mid[i] + dwell;
      next[i] = std::isfinite(dwell) ? std::max(row + 1, start_row(end + dwell_)) : rows_;
    }
    for (std::size_t j = layers_; j >= 1; --j) {
      double* out = &best_[j - 1][row * P];
      const double* lastc = j == 1 ? &cost_[row * C] : mid;
      const std::size_t rest_layer = std::max<std::size_t>(j - 1, 1) - 1;
      const std::vector<double>& rest = best_[rest_layer];
      // A stretch of [i, i + 1) cells, then the rest from its next row:
      // for each i, one contiguous pass over r (the loops interchanged,
      // so that the pass reads and writes in order).
      for (std::size_t i = 0; i < C; ++i) {
        if (!std::isfinite(head[i]) || next[i] >= rows_) break;  // longer stretches only end later
        const double* from = &rest[next[i] * P];
        const std::size_t span = reach[rest_layer][next[i]];
        const std::size_t top = std::min(P, i + 1 + span);
        const double hi = head[i];
        for (std::size_t r = i + 1; r < top; ++r) out[r] = std::min(out[r], hi + from[r - i - 1]);
      }
      // Or all of it in this stretch.
      for (std::size_t r = 0; r < std::min(C, P); ++r)
        if (std::isfinite(lastc[r])) out[r] = std::min(out[r], lastc[r] + later(j - 1, t + rest_time_[r], 0));
      if (row + 1 < rows_) {
        const double* after = &best_[j - 1][(row + 1) * P];
        for (std::size_t r = 0; r < P; ++r) out[r] = std::min(out[r], after[r]);
      }
      std::size_t top = P;
      while (top > 0 && !std::isfinite(out[top - 1])) --top;
      reach[j - 1][row] = top;
    }
  }
}

// cost_ and mid_cost_: per row and length, the larger of the lines' bound
// and [TrajectoryCost], for a stretch from rest starting at the row's time.
void StretchSchedule::fill_costs() {
  const std::size_t n = slices();
  const double w = rates_.width;
  cost_.assign(rows_ * stretch_cells_, kInf);
  if (!rates_.hulls.empty() && kinematics_.on_lattice()) {
    trajectory_.emplace(kinematics_, w, rates_.hulls, rates_.accel_hulls, cell_, stretch_cells_, braking_, fineness_);
    if (!trajectory_->usable()) trajectory_.reset();
    rates_.hulls = {};  // sampled into the trajectory's tables
    rates_.accel_hulls = {};
  }
  mid_cost_.assign(rows_ * stretch_cells_, kInf);
  std::vector<double> row;
  for (std::size_t r = 0; r < rows_; ++r) {
    const double t = row_time(r);
    const std::size_t s = std::min(n - 1, static_cast<std::size_t>(std::floor(t / w)));  // the slice holding t
    stretch_costs(s, rest_env_, rest_time_, stretch_cells_, row, cell_, t);
    std::vector<double> mid = row;
    if (trajectory_) {
      // Cell 0 (no progress) is the lines' 0: past the program's last
      // instant it says +inf for every cell.
      trajectory_->from_rest(t, After::kGoal, own_);
      for (std::size_t i = 1; i < stretch_cells_; ++i) row[i] = std::max(row[i], own_[i]);
      trajectory_->from_rest(t, After::kDwell, own_);
      for (std::size_t i = 1; i < stretch_cells_; ++i) mid[i] = std::max(mid[i], own_[i]);
    }
    std::copy(row.begin(), row.end(), cost_.begin() + static_cast<std::ptrdiff_t>(r * stretch_cells_));
    std::copy(mid.begin(), mid.end(), mid_cost_.begin() + static_cast<std::ptrdiff_t>(r * stretch_cells_));
  }

}

bool StretchSchedule::current_own(const core::State& s, double now, After next) {
  return trajectory_ && trajectory_->current(s, now, next, own_);
}

double StretchSchedule::pro_rata(const std::vector<double>& prefix, const std::vector<double>& rate, double t) const {
  const double w = rates_.width;
  const double q = std::clamp(t / w, 0.0, static_cast<double>(slices()));
  const std::size_t k = std::min(static_cast<std::size_t>(std::floor(q)), slices() - 1);
  return prefix[k] + rate[k] * (q - static_cast<double>(k)) * w;
}

double StretchSchedule::dwell_at(double t, double seconds) const {
  const double end = std::max(0.0, t) + seconds;
  if (end > static_cast<double>(slices()) * rates_.width * (1.0 + 1e-12)) return kInf;
  return pro_rata(dwell_prefix_, rates_.dwell, end) - pro_rata(dwell_prefix_, rates_.dwell, std::max(0.0, t));
}

double StretchSchedule::line_time(std::size_t j, double t0, double t1) const {
  return t1 > t0 ? pro_rata(alpha_prefix_[j], rates_.alpha[j], t1) - pro_rata(alpha_prefix_[j], rates_.alpha[j], t0) : 0.0;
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

double StretchSchedule::later(std::size_t resets, double t, std::ptrdiff_t cells, double seconds) const {
  if (seconds < 0.0) seconds = dwell_;
  const std::size_t r = std::min<std::size_t>(progress_cells_ - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, cells)));
  if (resets == 0 && r == 0) return 0.0;
  if (best_.empty()) return kInf;
  // At least more pairs cost at least as much; none covering something is at least one.
  const std::size_t j = std::clamp<std::size_t>(resets, 1, layers_);
  if (!table_known_) return 0.0;  // every cost is non-negative (fill_table())
  t = std::max(0.0, t);
  // A whole dwell from t costs no less than one from the start of t's slice.
  const std::size_t k = static_cast<std::size_t>(std::floor(t / rates_.width));
  const double dwell = seconds != dwell_ ? dwell_at(t, seconds) : k < dwell_from_.size() ? dwell_from_[k] : kInf;
  if (!std::isfinite(dwell)) return kInf;
  const std::size_t row = start_row(t + seconds);
  if (row >= rows_) return kInf;
  return dwell + best_[j - 1][row * progress_cells_ + r];
}

double StretchSchedule::estimate(const core::State& s, double now, double progress, int resets, double first_cap,
                                 bool in_dwell, double dwell_left) {
  if (!(progress > 0.0)) return 0.0;
  if (!table_known_ && !monotone_) return 0.0;
  const double w = rates_.width;
  const std::size_t n = slices();
  const std::size_t here = static_cast<std::size_t>(std::max(0.0, std::floor(now / w)));
  if (here >= n) return kInf;
  const std::ptrdiff_t need = static_cast<std::ptrdiff_t>(std::floor(progress / cell_));
  const std::size_t k = static_cast<std::size_t>(std::max(0, resets));
  // The dwell now (dwell_left of it), then a stretch from rest, then k - 1 more pairs.
  if (in_dwell && k >= 1) return later(k, now, need, dwell_left);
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
    least = std::min(least, costs_[p] + later(after, now + times_[p], need - static_cast<std::ptrdiff_t>(i + kCurrentStep)));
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
    if (std::isfinite(c)) least = std::min(least, c + later(k, now + t, 0));
  }
  return least;
}

}  // namespace pddl::planner
