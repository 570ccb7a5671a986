// [BrakesAtTheThreshold] (stretch_cost.h): where braking starts the moment
// the companion y reaches K, a stretch that brakes is a run by commands
// (halts allowed) to exactly K, then the braking from the speed it has
// there. This program costs those runs; StretchCost::table() takes the
// larger of it and Wf, whose switch may come at any moment.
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
// The tables' entries (floats) together: 2^26, 256 MB (the 50 m rover, four
// levels, needs 59 M).
constexpr double kMaxEntries = static_cast<double>(1 << 26);
// Levels of the speed at K, as fractions of the lattice's top speed, by how
// much they say: a full stretch reaches K near the top speed, so the levels
// near it come first.
constexpr std::array<double, 5> kLevelOrder{0.0, 0.95, 0.9, 0.75, 0.5};
}  // namespace

// [BrakesAtTheThreshold] Does braking start the moment y reaches K while
// the stretch moves by commands? Every effect that adds a braking mode is
// an event's, unconditional, whose precondition is a conjunction of atoms R
// and comparisons that bound y below by K; every command (an action
// changing a) needs every atom of R; and every effect that deletes one of R
// enters braking or the dwell, or needs v <= 0 (the stretch is over). A
// stretch moves only once a command has applied, so R holds from then until
// braking, and the event fires as soon as y >= K. The braking is exactly
// known (jerk_exact).
bool brakes_at_threshold(const core::Task& task, const KinematicChain& chain, const DwellLandmark& lm, double k) {
  if (!chain.jerk_exact) return false;
  const std::size_t n = task.numvar_names.size();
  auto brakes = [&](const core::EffectSet& e) {
    return std::any_of(chain.jerk_modes.begin(), chain.jerk_modes.end(), [&](core::AtomId m) { return contains(e.adds, m); });
  };
  for (const auto& a : task.actions)
    for (const auto& e : a.effects)
      if (brakes(e)) return false;
  for (const auto& d : task.durative_actions) {
    for (const auto& e : d.start_effects) if (brakes(e)) return false;
    for (const auto& e : d.end_effects) if (brakes(e)) return false;
  }
  for (const auto& t : task.timed_effects) if (brakes(t.effect)) return false;
  std::vector<core::AtomId> needed;  // R
  bool any = false;
  for (const auto& ev : task.events) {
    for (const auto& e : ev.effects) {
      if (!brakes(e)) continue;
      if (e.condition.kind != core::Condition::Kind::TRUE) return false;
      const core::Condition& pre = ev.precondition;
      const std::vector<core::Condition> single{pre};
      const std::vector<core::Condition>& parts = pre.kind == core::Condition::Kind::AND ? pre.kids : single;
      for (const core::Condition& c : parts) {
        if (c.kind == core::Condition::Kind::ATOM) {
          needed.push_back(c.atom);
        } else if (c.kind == core::Condition::Kind::COMPARE) {
          const auto b = bound_on(c.comparison, lm.companion.value(), n);
          if (!b || !b->lower || b->root > k + 1e-9) return false;
        } else {
          return false;
        }
      }
      any = true;
    }
  }
  if (!any) return false;
  bool commands = false;
  for (const auto& a : task.actions) {
    if (!std::any_of(a.effects.begin(), a.effects.end(), [&](const core::EffectSet& e) { return effect_on(e, chain.accel); }))
      continue;
    commands = true;
    const std::vector<core::AtomId> req = required_atoms(a.precondition);
    for (core::AtomId r : needed)
      if (!contains(req, r)) return false;
  }
  if (!commands) return false;
  for (const Block& b : all_blocks(task)) {
    const bool deletes = std::any_of(needed.begin(), needed.end(), [&](core::AtomId r) { return contains(b.effect->dels, r); });
    if (!deletes || brakes(*b.effect) || contains(b.effect->adds, lm.dwell_mode)) continue;
    bool stopped = false;  // needs v <= 0
    if (b.pre)
      for (const core::Comparison* cmp : top_level_comparisons(*b.pre)) {
        double slope = 0, c0 = 0;
        if (cmp->op == core::CmpOp::EQ && affine_in(*cmp, chain.speed.value(), n, slope, c0)) {
          stopped = stopped || -c0 / slope <= 0.0;  // v = root
          continue;
        }
        const auto bound = bound_on(*cmp, chain.speed.value(), n);
        stopped = stopped || (bound && !bound->lower && bound->root <= 0.0);
      }
    if (!stopped) return false;
  }
  return true;
}

void StretchCost::plan_threshold() {
  levels_.clear();
  cross_.clear();
  if (!braking_ || !braking_entry_.known || !braking_entry_.at_threshold || brake_.empty()) return;
  const double need = braking_entry_.threshold - braking_entry_.after_reset;
  if (!(need > 0)) return;
  to_k_ = static_cast<std::size_t>(std::floor(need / unit_ + kEps)) + 1;
  const double per_level = static_cast<double>(instants_) * static_cast<double>(vs_ * as_) * static_cast<double>(to_k_ + 1);
  const std::size_t fit = static_cast<std::size_t>(std::min<double>(kLevelOrder.size(), std::floor(kMaxEntries / per_level)));
  if (fit < 2) return;  // a level of "any speed" alone says little
  const double top = static_cast<double>(v_top_) * dv_;
  for (std::size_t k = 0; k < fit; ++k) levels_.push_back(kLevelOrder[k] * top);
  std::sort(levels_.begin(), levels_.end());
  level_reach_.clear();
  for (double u : levels_) level_reach_.push_back(braking_distance(u, jerk_));
  cross_.assign(levels_.size(), std::vector<float>(instants_ * vs_ * as_ * (to_k_ + 1), std::numeric_limits<float>::infinity()));
  cross_scratch_.assign(levels_.size(), std::vector<double>(to_k_ + 1, kInf));
}

// Entry m of level k: from instant q at (v, a), K is r away, r in
// [m unit, (m + 1) unit] (closed: a located crossing may be a hair off).
// Each command (or a halt) in the interval to the next instant: K is
// reached in it, at tau with x(tau) = r, costing at least the sub-steps
// wholly before the earliest such tau and the braking from the lowest speed
// at the earliest tau (B is monotone in time and speed), and only if the
// highest speed at the latest tau is at least the level; or the interval
// ends short of K (the interval covers 2 v + a units exactly) and the run
// goes on from the next instant, m less what it covered.
void StretchCost::crossings(std::size_t q, int vi, int ai, int lowest, int highest) {
  const std::size_t M = to_k_;
  for (auto& row : cross_scratch_) std::fill(row.begin(), row.end(), kInf);
  const double h = dt_ / sub_, t0 = static_cast<double>(q) * dt_, v = vi * dv_;
  const bool last = q + 1 >= instants_;
  const int rest_a = std::max(std::min(0, a_top_), a_bottom_);
  std::array<double, kMaxSub + 1> cum{};
  for (int step = lowest; step <= highest; ++step) {
    const int nai = ai + step;
    if (nai < a_bottom_ || nai > a_top_) continue;
    const double na = nai * c_;
    const int nvi = vi + nai;
    // How long the motion lasts in this interval: to a halt, to v_max, or
    // the whole interval.
    const bool halts = nvi < 0 || (nvi == 0 && nai <= 0 && vi > 0);
    double span = dt_;
    if (halts) span = nai < 0 ? std::min(dt_, -v / na) : dt_;
    const double fast = na > 0 ? (v_max_ - v) / na : kInf;  // v exceeds v_max after this
    const double x_end = v * span + 0.5 * na * span * span;
    interval_costs(t0, v, nai, cum);
    // tau with x(tau) = r, within [0, span] (+inf: not reached).
    auto when = [&](double r) {
      if (r <= 0) return 0.0;
      if (r > x_end * (1.0 + 1e-12) + 1e-12) return kInf;
      if (std::fabs(na) < 1e-12) return v > 0 ? r / v : kInf;
      const double disc = v * v + 2.0 * na * r;
      return std::clamp((-v + std::sqrt(std::max(0.0, disc))) / na, 0.0, span);
    };
    for (std::size_t m = 0; m <= M; ++m) {
      const double r_lo = static_cast<double>(m) * unit_, r_hi = static_cast<double>(m + 1) * unit_;
      const double tau_lo = when(r_lo);
      if (std::isfinite(tau_lo) && tau_lo <= fast) {
        const double tau_hi = std::min({when(std::min(r_hi, x_end)), fast, span});
        const double v_lo = std::max(0.0, std::min(v + na * tau_lo, v + na * tau_hi));
        const double v_hi = std::max(v + na * tau_lo, v + na * tau_hi);
        const std::size_t before = std::min<std::size_t>(sub_, static_cast<std::size_t>(std::floor(tau_lo / h + kEps)));
        const double cost = cum[before] + brake(t0 + tau_lo, v_lo);
        for (std::size_t k = 0; k < levels_.size(); ++k)
          if (v_hi >= levels_[k] - 1e-9) cross_scratch_[k][m] = std::min(cross_scratch_[k][m], cost);
      }
      if (last || !std::isfinite(cum[sub_])) continue;
      if (halts) {
        // At rest within the interval, short of K: on from rest at the next
        // instant, r less the halt's progress (two cells at most).
        if (r_hi <= x_end) continue;
        const double left = std::max(0.0, r_lo - x_end) / unit_;
        const std::size_t m2 = std::min(M, static_cast<std::size_t>(std::floor(left + kEps)));
        const std::size_t at = cross_row(q + 1, 0, rest_a);
        for (std::size_t k = 0; k < levels_.size(); ++k) {
          double next = cross_[k][at + m2];
          if (m2 + 1 <= M && left > static_cast<double>(m2) + kEps) next = std::min(next, static_cast<double>(cross_[k][at + m2 + 1]));
          cross_scratch_[k][m] = std::min(cross_scratch_[k][m], cum[sub_] + next);
        }
        continue;
      }
      const std::size_t covered = static_cast<std::size_t>(2 * vi + nai);
      if (nvi > v_top_ || covered > m) continue;  // the next instant is off the lattice, or K is reached
      const std::size_t at = cross_row(q + 1, nvi, nai) + (m - covered);
      for (std::size_t k = 0; k < levels_.size(); ++k)
        cross_scratch_[k][m] = std::min(cross_scratch_[k][m], cum[sub_] + static_cast<double>(cross_[k][at]));
    }
  }
}

double StretchCost::braking_at_threshold(std::size_t j, double need, std::size_t m, std::size_t& level) const {
  if (m > to_k_) return kInf;
  // The stretch covers r + braking_distance(u) >= j cell: u at least the
  // speed whose braking covers the rest; the highest level not above it
  // (level: where the last cell's search ended, cells ascending).
  const double extra = static_cast<double>(j) * cell_ - need;
  while (level + 1 < levels_.size() && level_reach_[level + 1] <= extra) ++level;
  return cross_scratch_[level][m];
}

}  // namespace pddl::planner
