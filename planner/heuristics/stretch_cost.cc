#include "planner/heuristics/stretch_cost.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/effect_blocks.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
constexpr std::size_t kGrid = 128;      // speeds of Hs per slice
// Entries of each table W (floats): 2^26, 256 MB each (the 100 m rover
// needs 35 M).
constexpr double kMaxEntries = static_cast<double>(1 << 26);

// H at rho = 0, step, 2 step, ... (count of them) into out: the hull through
// its vertices (rho ascending), flat beyond the last (no state is faster
// than the largest rho of any piece). One walk along the vertices.
void sample_hull(const RateHull& hull, double step, std::size_t count, double* out) {
  std::size_t i = 1;
  for (std::size_t g = 0; g < count; ++g) {
    const double rho = static_cast<double>(g) * step;
    if (hull.empty()) {
      out[g] = 0.0;
      continue;
    }
    if (rho <= hull.front().first) {
      out[g] = hull.front().second;
      continue;
    }
    while (i < hull.size() && hull[i].first < rho) ++i;
    if (i >= hull.size()) {
      out[g] = hull.back().second;
      continue;
    }
    const auto& [x0, y0] = hull[i - 1];
    const auto& [x1, y1] = hull[i];
    out[g] = x1 > x0 ? y0 + (y1 - y0) * (rho - x0) / (x1 - x0) : std::min(y0, y1);
  }
}

// The lower bound on y that `cond`'s top-level comparisons give (-inf: none).
double least_companion(const core::Condition& cond, core::NumVarId y, std::size_t n) {
  double k = -kInf;
  for (const core::Comparison* cmp : top_level_comparisons(cond)) {
    const auto b = bound_on(*cmp, y.value(), n);
    if (b && b->lower) k = std::max(k, b->root);
  }
  return k;
}

}  // namespace

BrakingEntry read_braking_entry(const core::Task& task, const KinematicChain& chain, const DwellLandmark& lm) {
  BrakingEntry out;
  out.companion = lm.companion;
  if (chain.jerk_modes.empty()) return out;
  const std::size_t n = task.numvar_names.size();
  double threshold = kInf, after = -kInf;
  bool only_braking = true, enters_dwell = false;
  for (const Block& b : all_blocks(task)) {
    if (const core::NumericEffect* e = effect_on(*b.effect, lm.companion)) {
      if (!is_constant_assign(*e)) return out;
      after = std::max(after, e->value.code[0].value);
    }
    const bool brakes = std::any_of(chain.jerk_modes.begin(), chain.jerk_modes.end(),
                                    [&](core::AtomId m) { return contains(b.effect->adds, m); });
    if (brakes) {
      double k = b.pre ? least_companion(*b.pre, lm.companion, n) : -kInf;
      if (b.effect->condition.kind != core::Condition::Kind::TRUE)
        k = std::max(k, least_companion(b.effect->condition, lm.companion, n));
      if (!(k > -kInf)) return out;
      threshold = std::min(threshold, k);
    }
    if (contains(b.effect->adds, lm.dwell_mode)) {
      enters_dwell = true;
      const std::vector<core::AtomId> needs = b.pre ? required_atoms(*b.pre) : std::vector<core::AtomId>{};
      only_braking = only_braking && std::any_of(chain.jerk_modes.begin(), chain.jerk_modes.end(),
                                                 [&](core::AtomId m) { return contains(needs, m); });
    }
  }
  if (!std::isfinite(threshold) || !std::isfinite(after)) return out;
  out.known = true;
  out.threshold = threshold;
  out.after_reset = after;
  out.dwell_after_braking = enters_dwell && only_braking;
  out.at_threshold = brakes_at_threshold(task, chain, lm, threshold);
  return out;
}

StretchCost::StretchCost(const KinematicBound& kinematics, double width, const std::vector<RateHull>& hulls,
                         const std::vector<std::vector<RateHull>>& accel_hulls, double cell, std::size_t cells,
                         const BrakingEntry& braking, int fineness)
    : kin_(kinematics), width_(width), cell_(cell), cells_(cells), braking_entry_(braking) {
  fineness = std::clamp(fineness, 1, kMaxSub / 8);
  sub_ = 8 * fineness;
  brake_sub_ = 32 << (fineness - 1);
  const KinematicChain& chain = kin_.chain();
  dt_ = kin_.step();
  c_ = chain.step_up;
  if (!kin_.on_lattice() || !(width_ > 0) || !(dt_ > 0) || hulls.empty() || cells_ < 2 || !(cell_ > 0)) return;
  dv_ = c_ * dt_;
  unit_ = 0.5 * c_ * dt_ * dt_;
  const KinematicBound::Range range = kin_.lattice_range();
  v_top_ = range.v_top, a_bottom_ = range.a_bottom, a_top_ = range.a_top;
  braking_ = !chain.jerk_modes.empty() && chain.jerk > 0;
  jerk_ = chain.jerk;
  v_max_ = chain.v_max;
  if (v_top_ < 1 || a_top_ < a_bottom_) return;
  vs_ = static_cast<std::size_t>(v_top_ + 1);
  as_ = static_cast<std::size_t>(a_top_ - a_bottom_ + 1);
  const double top = static_cast<double>(cells_ - 1) * cell_;
  units_ = static_cast<std::size_t>(std::floor(top / unit_ + kEps));
  slices_ = hulls.size();
  instants_ = static_cast<std::size_t>(std::floor(static_cast<double>(slices_) * width_ / dt_ + kEps)) + 1;
  if (static_cast<double>(instants_) * static_cast<double>(vs_ * as_) * static_cast<double>(units_ + 1) > kMaxEntries)
    return;

  // Hs: H sampled at g * delta, then the least over later slices and
  // faster speeds (both keep it below H, and make it monotone in each).
  grid_ = kGrid + 1;
  delta_ = static_cast<double>(v_top_) * dv_ / static_cast<double>(kGrid);
  auto sample = [&](const RateHull& hull, double* out, const double* later) {
    sample_hull(hull, delta_, grid_, out);
    for (std::size_t g = 0; g < grid_; ++g) {
      if (!(out[g] >= 0.0)) out[g] = 0.0;  // a rate below 0 (or NaN) would count against the bound
      if (later) out[g] = std::min(out[g], later[g]);
    }
    for (std::size_t g = grid_ - 1; g-- > 0;) out[g] = std::min(out[g], out[g + 1]);
  };
  hs_.assign(slices_ * grid_, 0.0);
  for (std::size_t k = slices_; k-- > 0;)
    sample(hulls[k], &hs_[k * grid_], k + 1 < slices_ ? &hs_[(k + 1) * grid_] : nullptr);
  const bool per_accel = accel_hulls.size() == slices_ &&
                         std::all_of(accel_hulls.begin(), accel_hulls.end(), [&](const auto& h) { return h.size() == as_; });
  hs_accel_.clear();
  if (per_accel) {
    hs_accel_.assign(slices_ * as_ * grid_, 0.0);
    for (std::size_t k = slices_; k-- > 0;)
      for (std::size_t a = 0; a < as_; ++a)
        sample(accel_hulls[k][a], &hs_accel_[(k * as_ + a) * grid_],
               k + 1 < slices_ ? &hs_accel_[((k + 1) * as_ + a) * grid_] : nullptr);
  }
  if (braking_) {
    brake_.assign(slices_ * grid_, kInf);
    for (std::size_t k = 0; k < slices_; ++k)
      for (std::size_t g = 0; g < grid_; ++g)
        brake_[k * grid_ + g] = braking_cost(static_cast<double>(k) * width_, static_cast<double>(g) * delta_, 0.0);
    // The least over later slices and faster speeds: B is read as a bound
    // on braking from any speed at or above the grid's, at or after the
    // slice's start (the sub-steps scale with the braking's length, so the
    // sums alone need not be monotone).
    for (std::size_t k = slices_; k-- > 0;)
      for (std::size_t g = grid_; g-- > 0;) {
        double& b = brake_[k * grid_ + g];
        if (g + 1 < grid_) b = std::min(b, brake_[k * grid_ + g + 1]);
        if (k + 1 < slices_) b = std::min(b, brake_[(k + 1) * grid_ + g]);
      }
  }
  plan_threshold();
  backward();
  usable_ = true;
}

double StretchCost::rate_at(double t, double v, int ai) const {
  // Rounded towards the earlier slice: rates only grow with time.
  const double q = std::floor(t / width_ + kEps);
  if (q >= static_cast<double>(slices_)) return kInf;
  const std::size_t k = static_cast<std::size_t>(std::max(0.0, q));
  const std::size_t g = std::min(grid_ - 1, static_cast<std::size_t>(std::floor(std::max(0.0, v) / delta_ + kEps)));
  if (ai >= a_bottom_ && !hs_accel_.empty())
    return hs_accel_[(k * as_ + static_cast<std::size_t>(ai - a_bottom_)) * grid_ + g];
  return hs_[k * grid_ + g];
}

double StretchCost::brake(double t, double v) const {
  const double q = std::floor(t / width_ + kEps);
  if (q >= static_cast<double>(slices_)) return kInf;
  const std::size_t g = std::min(grid_ - 1, static_cast<std::size_t>(std::floor(std::max(0.0, v) / delta_ + kEps)));
  return brake_[static_cast<std::size_t>(std::max(0.0, q)) * grid_ + g];
}

double StretchCost::braking_cost(double t, double v, double a) const {
  if (!(v > 0)) return 0.0;
  const double j = jerk_;
  const double stop = (a + std::sqrt(a * a + 2.0 * j * v)) / j;
  auto speed = [&](double u) { return std::max(0.0, v + a * u - 0.5 * j * u * u); };
  const double h = stop / brake_sub_;
  double sum = 0.0;
  for (int i = 0; i < brake_sub_; ++i) {
    // v(u) is concave: its least over a sub-step is at an end.
    const double lo = std::min(speed(i * h), speed((i + 1) * h));
    sum += rate_at(t + i * h, lo, a_bottom_ - 1) * h;
    if (!std::isfinite(sum)) return kInf;
  }
  return sum * (1.0 - 1e-9);
}

float round_down_to_float(double x) {
  if (!(x < kInf)) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

void StretchCost::backward() {
  const std::size_t L = units_ + 1;
  const std::size_t per_instant = vs_ * as_ * L;
  // A stretch a dwell follows and may halt: kHalt; otherwise it is unused.
  const bool halts_mid = !(braking_entry_.known && braking_entry_.dwell_after_braking);
  for (std::size_t k = 0; k < kTables; ++k) {
    w_[k].clear();
    if (k != kHalt || halts_mid) w_[k].assign(instants_ * per_instant, std::numeric_limits<float>::infinity());
    scratch_[k].assign(L, kInf);
  }
  for (std::size_t q = instants_; q-- > 0;) {
    for (int vi = 0; vi <= v_top_; ++vi) {
      for (int ai = a_bottom_; ai <= a_top_; ++ai) {
        row_at(q, vi, ai, -1, 1);
        const std::size_t at = row(q, vi, ai);
        for (std::size_t k = 0; k < kTables; ++k)
          if (!w_[k].empty())
            for (std::size_t l = 0; l < L; ++l) w_[k][at + l] = round_down_to_float(scratch_[k][l]);
        if (levels_.empty()) continue;
        crossings(q, vi, ai, -1, 1);
        const std::size_t from = cross_row(q, vi, ai);
        for (std::size_t k = 0; k < levels_.size(); ++k)
          for (std::size_t m = 0; m <= to_k_; ++m) cross_[k][from + m] = round_down_to_float(cross_scratch_[k][m]);
      }
    }
  }
}

void StretchCost::row_at(std::size_t q, int vi, int ai, int lowest, int highest) {
  commands(q, vi, ai, lowest, highest);
  if (!braking_) return;
  ends_.resize(units_ + 1);
  switches(q, vi, ai, ends_, lowest, highest);
  for (std::size_t l = 0; l <= units_; ++l) scratch_[kFree][l] = std::min(scratch_[kFree][l], ends_[l]);
}

void StretchCost::commands(std::size_t q, int vi, int ai, int lowest, int highest) {
  const std::size_t L = units_ + 1;
  const double h = dt_ / sub_, t0 = static_cast<double>(q) * dt_, v = vi * dv_;
  const bool last = q + 1 >= instants_;
  const int rest_a = std::max(std::min(0, a_top_), a_bottom_);
  for (std::size_t k = 0; k < kTables; ++k) {
    std::fill(scratch_[k].begin(), scratch_[k].end(), kInf);
    if (vi == 0) scratch_[k][0] = 0.0;  // at rest at an instant: a stretch may end here
  }
  std::array<double, kMaxSub + 1> cum{};
  // Then the interval to the next instant with each command, or a halt in it.
  auto then = [&](std::size_t next, std::size_t covered, double cost) {
    for (std::size_t k = 0; k < kTables; ++k) {
      if (w_[k].empty()) continue;
      std::vector<double>& w = scratch_[k];
      const float* after = &w_[k][next];
      for (std::size_t l = 0; l < L; ++l) w[l] = std::min(w[l], cost + after[l > covered ? l - covered : 0]);
    }
  };
  for (int step = lowest; step <= highest; ++step) {
    const int nai = ai + step;
    const int nvi = vi + nai;
    if (nai < a_bottom_ || nai > a_top_ || nvi > v_top_) continue;
    const double na = nai * c_;
    interval_costs(t0, v, nai, cum);
    if (nvi < 0 || (nvi == 0 && nai <= 0 && vi > 0)) {
      // At rest within the interval or at its end: a halt. It ends the
      // stretch (the cost up to the last sub-step boundary before the stop,
      // or, before the goal, the whole interval: the rest at rest), or the
      // stretch goes on from rest at the next instant.
      const double stop = nai < 0 ? std::min(dt_, -v / na) : dt_;
      const double nd = v * stop + 0.5 * na * stop * stop;
      const std::size_t upto = static_cast<std::size_t>(std::min(sub_, static_cast<int>(std::floor(stop / h + kEps))));
      const std::size_t covered = std::min(units_, static_cast<std::size_t>(std::floor(std::max(0.0, nd) / unit_ + kEps)));
      for (std::size_t l = 0; l <= covered; ++l) {
        scratch_[kFree][l] = std::min(scratch_[kFree][l], cum[upto]);
        scratch_[kHalt][l] = std::min(scratch_[kHalt][l], cum[upto]);
        scratch_[kInstant][l] = std::min(scratch_[kInstant][l], cum[sub_]);
      }
      if (!last && std::isfinite(cum[sub_])) then(row(q + 1, 0, rest_a), covered, cum[sub_]);
      continue;
    }
    if (!last && std::isfinite(cum[sub_])) then(row(q + 1, nvi, nai), static_cast<std::size_t>(2 * vi + nai), cum[sub_]);
  }
}

void StretchCost::interval_costs(double t0, double v, int nai, std::array<double, kMaxSub + 1>& cum) const {
  // Each sub-step at its lowest speed (speeds below 0 count as rest).
  const double h = dt_ / sub_, na = nai * c_;
  cum[0] = 0.0;
  for (int i = 0; i < sub_; ++i) {
    const double ta = i * h, tb = (i + 1) * h;
    const double lo = std::max(0.0, std::min(v + na * ta, v + na * tb));
    cum[static_cast<std::size_t>(i) + 1] = cum[static_cast<std::size_t>(i)] + rate_at(t0 + ta, lo, nai) * h;
  }
}

void StretchCost::switches(std::size_t q, int vi, int ai, std::vector<double>& ends, int lowest, int highest) const {
  // The switch into braking within a sub-step of this interval, with any
  // command applied now: the interval's cost up to the sub-step's start,
  // then braking from its lowest speed; progress at most that by its end
  // plus braking from its highest speed.
  const double t0 = static_cast<double>(q) * dt_, v = vi * dv_;
  std::fill(ends.begin(), ends.end(), kInf);
  for (int step = lowest; step <= highest; ++step) {
    const int nai = ai + step;
    if (nai < a_bottom_ || nai > a_top_) continue;
    const double na = nai * c_;
    // Up to the stop, and no faster than v_max (the constraint).
    const double span = na < 0 ? std::min(dt_, -v / na) : na > 0 ? std::min(dt_, (v_max_ - v) / na) : dt_;
    if (!(span > 0)) continue;
    double before = 0.0;  // the interval's cost up to ta, by sub-steps of span / sub_
    for (int i = 0; i < sub_; ++i) {
      const double ta = span * i / sub_, tb = span * (i + 1) / sub_;
      const double va = std::max(0.0, v + na * ta), vb = std::max(0.0, v + na * tb);
      const double lo = std::min(va, vb), hi = std::max(va, vb);
      const double b = brake(t0 + ta, lo);
      if (!std::isfinite(b)) break;
      const double far = v * tb + 0.5 * std::max(0.0, na) * tb * tb + braking_distance(hi, jerk_);
      const std::size_t covered = std::min(units_, static_cast<std::size_t>(std::floor(far / unit_ + kEps)));
      ends[covered] = std::min(ends[covered], before + b);
      before += rate_at(t0 + ta, lo, nai) * (tb - ta);
    }
  }
  for (std::size_t l = ends.size() - 1; l-- > 0;) ends[l] = std::min(ends[l], ends[l + 1]);
}

void StretchCost::table(std::size_t q, int vi, int ai, bool command, double need, After next,
                        std::vector<double>& out) {
  out.assign(cells_, kInf);
  if (q >= instants_) return;
  // estimate() asks twice per state (before a dwell, before the goal):
  // the rows are the same.
  const std::uint64_t key = ((static_cast<std::uint64_t>(q) * vs_ + static_cast<std::uint64_t>(vi)) * as_ +
                             static_cast<std::uint64_t>(ai - a_bottom_)) * 2 + (command ? 1 : 0);
  if (key != rows_key_) {
    if (command) {
      const std::size_t at = row(q, vi, ai);
      for (std::size_t k = 0; k < kTables; ++k)
        if (!w_[k].empty()) scratch_[k].assign(w_[k].begin() + static_cast<std::ptrdiff_t>(at),
                                               w_[k].begin() + static_cast<std::ptrdiff_t>(at + units_ + 1));
      const std::size_t from = cross_row(q, vi, ai);
      for (std::size_t k = 0; k < levels_.size(); ++k)
        cross_scratch_[k].assign(cross_[k].begin() + static_cast<std::ptrdiff_t>(from),
                                 cross_[k].begin() + static_cast<std::ptrdiff_t>(from + to_k_ + 1));
    } else {
      row_at(q, vi, ai, 0, 0);  // no command before the next instant: a stays
      if (!levels_.empty()) crossings(q, vi, ai, 0, 0);
    }
    rows_key_ = key;
  }
  const std::size_t from = static_cast<std::size_t>(std::clamp(std::floor(need / unit_ + kEps), 0.0, static_cast<double>(units_)));
  // Braking only once `need` is covered; before a dwell only braking leads
  // into, nothing but braking.
  const bool must_brake = next == After::kDwell && braking_entry_.known && braking_entry_.dwell_after_braking;
  const std::vector<double>* halting = next == After::kGoal ? &scratch_[kInstant] : must_brake ? nullptr : &scratch_[kHalt];
  // [BrakesAtTheThreshold] braking from exactly `need` on, m to m + 1 units.
  const bool at_k = !levels_.empty() && need > 0;
  const std::size_t m = at_k ? static_cast<std::size_t>(std::floor(need / unit_ + kEps)) : 0;
  std::size_t level = 0;
  for (std::size_t j = 0; j < cells_; ++j) {
    // Covering j cells covers at least l units (rounded down).
    const std::size_t l = std::min(units_, static_cast<std::size_t>(std::floor(static_cast<double>(j) * cell_ / unit_ + kEps)));
    // Both bound the same braking stretches: the larger counts.
    double w = scratch_[kFree][std::max(l, from)];
    if (at_k && m <= to_k_) w = std::max(w, braking_at_threshold(j, need, m, level));
    if (halting) w = std::min(w, (*halting)[l]);
    out[j] = w;
  }
}

void StretchCost::from_rest(double time, After next, std::vector<double>& out) {
  const double at = std::ceil(std::max(0.0, time) / dt_ - kEps);
  if (!usable_ || at >= static_cast<double>(instants_)) {
    out.assign(cells_, kInf);
    return;
  }
  const double need = braking_entry_.known ? braking_entry_.threshold - braking_entry_.after_reset : 0.0;
  table(static_cast<std::size_t>(at), 0, std::max(std::min(0, a_top_), a_bottom_), true, need, next, out);
}

bool StretchCost::current(const core::State& s, double now, After next, std::vector<double>& out) {
  if (!usable_) return false;
  const KinematicChain& chain = kin_.chain();
  const double v = s.values[chain.speed.index()], a = s.values[chain.accel.index()];
  for (core::AtomId m : chain.jerk_modes) {
    if (!s.atoms[m.index()]) continue;
    if (!chain.jerk_exact) return false;
    // The exact braking: one ending.
    out.assign(cells_, kInf);
    double far = 0.0;
    if (v > 0) {
      const double t = (a + std::sqrt(a * a + 2.0 * jerk_ * v)) / jerk_;
      far = (v * t + 0.5 * a * t * t - jerk_ * t * t * t / 6.0) * (1.0 + 1e-9) + 1e-9;
    }
    const double cost = braking_cost(now, v, a);
    const std::size_t top = far / cell_ >= static_cast<double>(cells_ - 1) ? cells_ - 1
                                                                         : static_cast<std::size_t>(std::floor(far / cell_));
    for (std::size_t j = 0; j <= top; ++j) out[j] = cost;
    return true;
  }
  const auto point = kin_.lattice_point(s);
  if (!point) return false;
  const auto [vi, ai] = *point;
  if (vi > v_top_ || ai < a_bottom_ || ai > a_top_) return false;
  const double qi = std::round(now / dt_);
  double q;
  if (std::fabs(now - qi * dt_) <= 1e-6 * (1.0 + std::fabs(now))) q = qi;
  else if (vi == 0 && ai == 0) q = std::ceil(now / dt_);  // at rest: nothing moves before the next command
  else return false;
  const double need = braking_entry_.known ? braking_entry_.threshold - s.values[braking_entry_.companion.index()] : 0.0;
  // At an instant whose command token is spent, a stays until the next.
  table(static_cast<std::size_t>(std::max(0.0, q)), vi, ai, !kin_.token_spent(s), need, next, out);
  return true;
}

}  // namespace pddl::planner
