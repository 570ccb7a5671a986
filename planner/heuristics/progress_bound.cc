#include "planner/heuristics/progress_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/task/expression.h"
#include "planner/analysis/affine.h"
#include "planner/analysis/task_bounds.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::Op;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPieces = 512;

constexpr double kSlice = 0.25;      // seconds per time slice
constexpr std::size_t kMaxSlices = 4096;

}  // namespace

ProgressBound::ProgressBound(const core::Task& task, core::NumVarId accumulator,
                             const AtomGroup* modes, const std::vector<Interval>& constraint_box,
                             const std::vector<double>& clock_rate, double horizon, double dt)
    : task_(task), accumulator_(accumulator), modes_(modes), constraint_box_(constraint_box),
      clock_rate_(clock_rate), horizon_(horizon) {
  const std::size_t n = task.numvar_names.size();
  // Fluents only processes change.
  const std::vector<bool> discrete = discretely_changed(task);
  const std::vector<bool> continuous = continuously_changed(task);

  goal_atoms_ = required_atoms(task.goal);
  achievers_.resize(goal_atoms_.size());
  for (std::size_t g = 0; g < goal_atoms_.size(); ++g) achievers_[g] = sole_action_achievers(task, goal_atoms_[g]);

  for (std::size_t xi = 0; xi < n; ++xi) {
    if (discrete[xi] || !continuous[xi] || !std::isnan(clock_rate_[xi])) continue;
    if (static_cast<std::int32_t>(xi) == accumulator_.value()) continue;
    Candidate cand;
    cand.x = core::NumVarId(static_cast<std::int32_t>(xi));
    for (std::size_t g = 0; g < goal_atoms_.size(); ++g) {
      for (std::size_t k = 0; k < achievers_[g].size(); ++k) {
        std::size_t a = achievers_[g][k];
        for (const core::Comparison* cmp : top_level_comparisons(task.actions[a].precondition)) {
          if (auto b = bound_on(*cmp, static_cast<std::int32_t>(xi), n)) {
            cand.needs.push_back({g, b->lower, b->root});
            cand.achiever_of.push_back(k);
          }
        }
      }
    }
    if (cand.needs.empty()) continue;
    for (const auto& p : task.processes) {
      for (const auto& r : p.rates) {
        if (r.var != cand.x) continue;
        for (const core::Instr& in : r.rate.code) {
          if (in.op == Op::VAR &&
              std::find(cand.split_vars.begin(), cand.split_vars.end(), in.index) == cand.split_vars.end()) {
            cand.split_vars.push_back(in.index);
          }
        }
      }
    }
    candidates_.push_back(std::move(cand));
  }

  // Clock-like fluents that every achiever of a goal atom bounds from above.
  clock_bound_.assign(goal_atoms_.size(), std::vector<double>(n, kInf));
  for (std::size_t g = 0; g < goal_atoms_.size(); ++g) {
    if (achievers_[g].empty()) continue;
    for (std::size_t xi = 0; xi < n; ++xi) {
      if (std::isnan(clock_rate_[xi]) || clock_rate_[xi] <= 0) continue;
      double worst = -kInf;
      for (std::size_t a : achievers_[g]) {
        double best = kInf;
        for (const core::Comparison* cmp : top_level_comparisons(task.actions[a].precondition)) {
          auto b = bound_on(*cmp, static_cast<std::int32_t>(xi), n);
          if (b && !b->lower) best = std::min(best, b->root);
        }
        worst = std::max(worst, best);
      }
      clock_bound_[g][xi] = worst;
    }
  }

  // Dwell landmarks per achiever (needs an exactly-one mode group).
  dwell_.resize(candidates_.size());
  dwell_mode_index_.resize(candidates_.size());
  for (std::size_t ci = 0; ci < candidates_.size(); ++ci) {
    dwell_[ci].resize(goal_atoms_.size());
    dwell_mode_index_[ci].resize(goal_atoms_.size());
    for (std::size_t g = 0; g < goal_atoms_.size(); ++g) {
      dwell_[ci][g].resize(achievers_[g].size());
      dwell_mode_index_[ci][g].assign(achievers_[g].size(), 0);
      if (!modes_) continue;
      for (std::size_t k = 0; k < achievers_[g].size(); ++k) {
        auto& lm = dwell_[ci][g][k];
        lm = find_dwell_landmark(task, candidates_[ci].x, achievers_[g][k], *modes_, constraint_box_);
        if (lm) {
          dwell_mode_index_[ci][g][k] = static_cast<std::size_t>(
              std::find(modes_->begin(), modes_->end(), lm->dwell_mode) - modes_->begin());
        }
      }
    }
  }
  // Kinematic chains per achiever, sized by the progress the initial state needs.
  kinematic_.resize(candidates_.size());
  kinematic_progress_.resize(candidates_.size());
  schedules_.resize(candidates_.size());
  for (std::size_t ci = 0; ci < candidates_.size(); ++ci) {
    const Candidate& c = candidates_[ci];
    kinematic_[ci].resize(goal_atoms_.size());
    kinematic_progress_[ci].resize(goal_atoms_.size());
    schedules_[ci].resize(goal_atoms_.size());
    for (std::size_t g = 0; g < goal_atoms_.size(); ++g) {
      kinematic_[ci][g].resize(achievers_[g].size());
      kinematic_progress_[ci][g].assign(achievers_[g].size(), 0.0);
      schedules_[ci][g].resize(achievers_[g].size());
      for (std::size_t k = 0; k < achievers_[g].size(); ++k) {
        double most = 0.0;
        for (std::size_t i = 0; i < c.needs.size(); ++i) {
          const Need& need = c.needs[i];
          if (need.goal_atom != g || c.achiever_of[i] != k) continue;
          const double x0 = task.initial_values[c.x.index()];
          most = std::max(most, need.from_below ? need.threshold - x0 : x0 - need.threshold);
        }
        if (!(most > 0.0) || !std::isfinite(most)) continue;
        const auto& lm = dwell_[ci][g][k];
        const DwellLandmark* landmark = lm ? &*lm : nullptr;
        auto chain = find_kinematic_chain(task, c.x, achievers_[g][k], landmark, modes_, constraint_box_,
                                          clock_rate_);
        if (!chain) continue;
        const double gain = landmark ? landmark->gain : kInf;
        auto& kin = kinematic_[ci][g][k].emplace(*chain, dt, std::min(gain, 1.01 * most + 1.0));
        // A speed bound the lattice proves holds in every reachable state:
        // it tightens the box every slice is evaluated over.
        const double cap = kin.speed_cap(task.initial_values[chain->speed.index()],
                                         task.initial_values[chain->accel.index()]);
        kin.use_speed_cap(cap);
        Interval& box = constraint_box_[chain->speed.index()];
        box.hi = std::min(box.hi, cap);
        kinematic_progress_[ci][g][k] = 1.01 * most + 1.0;
      }
    }
  }
  profiles_.resize(candidates_.size() * goal_atoms_.size());
}

double ProgressBound::in_order(std::size_t ci, std::size_t g, std::size_t k, const Profile& prof,
                               const core::State& s, double progress, double theta) {
  auto& kin = kinematic_[ci][g][k];
  const auto& lm = dwell_[ci][g][k];
  if (!kin || !lm || !std::isfinite(theta) || prof.slices.empty()) return 0.0;
  auto& schedule = schedules_[ci][g][k];
  if (!schedule) {
    SliceRates rates;
    rates.width = prof.width > 0 ? prof.width : prof.slices.front().t1 - prof.slices.front().t0;
    const std::size_t mode = dwell_mode_index_[ci][g][k];
    for (const Slice& sl : prof.slices) {
      rates.kappa.push_back(std::isfinite(sl.kappa) ? sl.kappa : 0.0);
      rates.dwell.push_back(std::isfinite(sl.mode_rate[mode]) ? sl.mode_rate[mode] : 0.0);
      for (std::size_t j = 0; j < kLines; ++j) {
        rates.alpha[j].push_back(sl.alpha[j]);
        rates.gamma[j].push_back(sl.gamma[j]);
      }
    }
    const double most = kinematic_progress_[ci][g][k];
    const int pairs = static_cast<int>(std::ceil(most / lm->gain));
    schedule.emplace(std::move(rates), *kin, lm->gain, lm->per_reset(), most, pairs);
  }
  const int resets = static_cast<int>(lm->resets_needed(s, candidates_[ci].x, theta));
  const bool in_dwell = s.atoms[lm->dwell_mode.index()];
  const double left = in_dwell ? lm->dwell_left(s) : 0.0;
  const double cap = constraint_box_[lm->companion.index()].hi - s.values[lm->companion.index()];
  return schedule->estimate(s, s.time, progress, resets, cap, in_dwell, left);
}

ProgressBound::Slice ProgressBound::slice(const Candidate& c, std::size_t goal, double t0, double t1) {
  const std::size_t n = task_.numvar_names.size();
  Slice out;
  out.t0 = t0;
  out.t1 = t1;
  box_ = constraint_box_;
  for (std::size_t y = 0; y < n; ++y) {
    double r = clock_rate_[y];
    if (std::isnan(r)) continue;
    double a = clock_origin_[y] + r * t0, b = clock_origin_[y] + r * t1;
    box_[y] = {std::min(a, b), std::max(a, b)};
    if (r > 0) box_[y].hi = std::min(box_[y].hi, clock_bound_[goal][y]);
  }
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  auto rate_of = [&](const core::Process& p, core::NumVarId var) {
    Interval sum = Interval::point(0.0);
    for (const auto& r : p.rates) {
      if (r.var != var) continue;
      Interval v = evaluate_interval(r.rate, ctx, scratch_);
      sum = {sum.lo + v.lo, sum.hi + v.hi};
    }
    return sum;
  };
  // Could a precondition hold (could), or must it hold (must), on the
  // current piece while mode m is the member of the group that holds?
  // Members other than m are false; other atoms may be anything.
  auto member = [&](core::AtomId a) {
    return modes_ && std::find(modes_->begin(), modes_->end(), a) != modes_->end();
  };
  auto sides = [&](const core::Comparison& cmp) {
    return std::pair{evaluate_interval(cmp.lhs, ctx, scratch_), evaluate_interval(cmp.rhs, ctx, scratch_)};
  };
  auto could = [&](const Condition& cond, core::AtomId m, auto&& self) -> bool {
    switch (cond.kind) {
      case Condition::Kind::FALSE: return false;
      case Condition::Kind::ATOM: return !member(cond.atom) || cond.atom == m;
      case Condition::Kind::NOT_ATOM: return !member(cond.atom) || cond.atom != m;
      case Condition::Kind::COMPARE: {
        auto [l, r] = sides(cond.comparison);
        return possibly(l, cond.comparison.op, r);
      }
      case Condition::Kind::AND:
        return std::all_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return self(k, m, self); });
      case Condition::Kind::OR:
        return std::any_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return self(k, m, self); });
      default: return true;
    }
  };
  auto must = [&](const Condition& cond, core::AtomId m, auto&& self) -> bool {
    switch (cond.kind) {
      case Condition::Kind::TRUE: return true;
      case Condition::Kind::ATOM: return member(cond.atom) && cond.atom == m;
      case Condition::Kind::NOT_ATOM: return member(cond.atom) && cond.atom != m;
      case Condition::Kind::COMPARE: {
        // Surely true: its negation cannot hold anywhere on the piece.
        auto [l, r] = sides(cond.comparison);
        switch (cond.comparison.op) {
          case core::CmpOp::LT: return l.hi < r.lo;
          case core::CmpOp::LE: return l.hi <= r.lo;
          case core::CmpOp::GT: return l.lo > r.hi;
          case core::CmpOp::GE: return l.lo >= r.hi;
          case core::CmpOp::EQ: return l.lo == l.hi && r.lo == r.hi && l.lo == r.lo;
          case core::CmpOp::NE: return l.hi < r.lo || r.hi < l.lo;
        }
        return false;
      }
      case Condition::Kind::AND:
        return std::all_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return self(k, m, self); });
      case Condition::Kind::OR:
        return std::any_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return self(k, m, self); });
      default: return false;
    }
  };

  // Pieces along the first bounded fluent rho reads.
  std::int32_t split = -1;
  for (std::int32_t v : c.split_vars) {
    const Interval& b = box_[static_cast<std::size_t>(v)];
    if (std::isfinite(b.lo) && std::isfinite(b.hi)) {
      split = v;
      break;
    }
  }
  const Interval whole = split >= 0 ? box_[static_cast<std::size_t>(split)] : Interval{};
  const int pieces = split >= 0 ? kPieces : 1;
  std::vector<core::AtomId> members;
  if (modes_) members = *modes_;
  else members.push_back(core::AtomId());  // one pseudo-mode: nothing known
  out.kappa = kInf;
  out.mode_rate.assign(members.size(), kInf);
  pieces_.clear();
  for (int k = 0; k < pieces; ++k) {
    if (split >= 0) {
      double w = (whole.hi - whole.lo) / pieces;
      box_[static_cast<std::size_t>(split)] = {whole.lo + k * w, k + 1 == pieces ? whole.hi : whole.lo + (k + 1) * w};
    }
    for (std::size_t mi = 0; mi < members.size(); ++mi) {
      const core::AtomId m = members[mi];
      double r_lo = 0.0, rho_hi = 0.0;
      for (const core::Process& p : task_.processes) {
        bool sure = must(p.precondition, m, must);
        bool may = sure || could(p.precondition, m, could);
        if (!may) continue;
        Interval r = rate_of(p, accumulator_);
        r_lo += sure ? r.lo : std::min(0.0, r.lo);
        rho_hi += std::max(0.0, rate_of(p, c.x).hi);
      }
      for (const auto& d : task_.durative_actions) {
        for (const auto& r : d.continuous) {
          Interval v = evaluate_interval(r.rate, ctx, scratch_);
          if (r.var == accumulator_) r_lo += std::min(0.0, v.lo);
          if (r.var == c.x) rho_hi += std::max(0.0, v.hi);
        }
      }
      if (std::isnan(r_lo)) r_lo = 0.0;
      out.mode_rate[mi] = std::min(out.mode_rate[mi], std::max(0.0, r_lo));
      if (!(rho_hi > 0.0)) continue;  // no progress in this piece and mode
      pieces_.emplace_back(std::max(0.0, r_lo), rho_hi);
      out.rho = std::max(out.rho, rho_hi);
      double ratio = r_lo > 0.0 ? r_lo / rho_hi : 0.0;
      if (std::isnan(ratio)) ratio = 0.0;
      out.kappa = std::min(out.kappa, ratio);
    }
  }
  // Lines under the rate: the lower convex hull of (0, least rate of any
  // mode) and (rho_hi, least R) of every progressing piece lies under R
  // wherever rho can be (a line of slope >= 0 only needs each piece's
  // fastest end); take its edges at a few speeds.
  double floor_rate = *std::min_element(out.mode_rate.begin(), out.mode_rate.end());
  if (!std::isfinite(floor_rate)) floor_rate = 0.0;
  pieces_.emplace_back(floor_rate, 0.0);
  std::sort(pieces_.begin(), pieces_.end(), [](const auto& x, const auto& y) {
    return x.second < y.second || (x.second == y.second && x.first < y.first);
  });
  hull_.clear();
  for (const auto& [r, rho] : pieces_) {
    if (!hull_.empty() && hull_.back().second == rho) continue;  // the lower of equal speeds came first
    while (hull_.size() >= 2) {
      const auto& [r1, x1] = hull_[hull_.size() - 2];
      const auto& [r2, x2] = hull_.back();
      if ((r2 - r1) * (rho - x1) >= (r - r1) * (x2 - x1)) hull_.pop_back();  // not below the chord
      else break;
    }
    hull_.emplace_back(r, rho);
  }
  for (std::size_t j = 0; j < kLines; ++j) {
    const double at = hull_.back().second * static_cast<double>(j) / static_cast<double>(kLines - 1);
    std::size_t e = 0;
    while (e + 2 < hull_.size() && hull_[e + 1].second < at) ++e;
    double alpha = hull_[e].first, gamma = 0.0;
    if (e + 1 < hull_.size()) {
      gamma = (hull_[e + 1].first - hull_[e].first) / (hull_[e + 1].second - hull_[e].second);
      alpha = hull_[e].first - gamma * hull_[e].second;
    }
    if (!(gamma >= 0.0) || !std::isfinite(gamma)) {
      gamma = 0.0;
      alpha = std::min_element(hull_.begin(), hull_.end())->first;
    }
    if (alpha < 0.0) {
      // A negative intercept would count time against the bound, and only
      // a lower bound on time is known: use the line through 0 instead.
      alpha = 0.0;
      gamma = kInf;
      for (const auto& [r, rho] : hull_)
        if (rho > 0) gamma = std::min(gamma, r / rho);
      if (!std::isfinite(gamma)) gamma = 0.0;
    }
    out.alpha[j] = std::min(alpha, floor_rate);
    out.gamma[j] = gamma;
  }
  return out;
}

// Slices of absolute time from 0 to the achievers' deadline (or the
// horizon), each with its bounds, then made non-decreasing by suffix minima.
const ProgressBound::Profile& ProgressBound::profile(const Candidate& c, std::size_t goal) {
  std::optional<Profile>& cached =
      profiles_[static_cast<std::size_t>(&c - candidates_.data()) * goal_atoms_.size() + goal];
  if (cached) return *cached;
  double deadline = horizon_;
  for (std::size_t y = 0; y < clock_rate_.size(); ++y) {
    double r = clock_rate_[y];
    if (std::isnan(r) || r <= 0 || !std::isfinite(clock_bound_[goal][y])) continue;
    deadline = std::min(deadline, (clock_bound_[goal][y] - clock_origin_[y]) / r);
  }
  Profile p;
  if (deadline > 0) {
    const double width = std::max(kSlice, deadline / static_cast<double>(kMaxSlices));
    p.width = width;
    for (double t0 = 0.0; t0 < deadline; t0 += width) {
      p.slices.push_back(slice(c, goal, t0, std::min(deadline, t0 + width)));
    }
  }
  for (std::size_t k = p.slices.size(); k-- > 0;) {
    Slice& s = p.slices[k];
    if (s.kappa < kInf) p.rho_max = std::max(p.rho_max, s.rho);
    if (k + 1 < p.slices.size()) {
      const Slice& next = p.slices[k + 1];
      s.kappa = std::min(s.kappa, next.kappa);
      for (std::size_t j = 0; j < kLines; ++j) {
        s.alpha[j] = std::min(s.alpha[j], next.alpha[j]);
        s.gamma[j] = std::min(s.gamma[j], next.gamma[j]);
      }
      for (std::size_t m = 0; m < s.mode_rate.size(); ++m) s.mode_rate[m] = std::min(s.mode_rate[m], next.mode_rate[m]);
    }
  }
  cached = std::move(p);
  return *cached;
}

// The linear program of the header comment: `progress` units of x and
// `dwell` time units in mode `dwell_mode` (an index into the mode group),
// from time `now` on.
double ProgressBound::cheapest(const Profile& p, double now, double progress, double dwell,
                               std::size_t dwell_mode) {
  const bool timed = p.rho_max > 0 && std::isfinite(p.rho_max);
  const double progress_time = timed ? progress / p.rho_max : 0.0;
  double need = progress_time + dwell;  // seconds of the prefix still to fill
  double base = 0.0;                    // cost if every prefix second were dwell
  lp_.clear();
  const Slice* first = nullptr;
  // Start a slice before the one holding `now` (slice bounds are sums of
  // widths, so they may sit an ulp off k * width); earlier ones end before it.
  std::size_t from = 0;
  if (p.width > 0 && now > 0) {
    const double k = std::floor(now / p.width) - 1.0;
    if (k > 0) from = std::min(p.slices.size(), static_cast<std::size_t>(k));
  }
  for (std::size_t i = from; i < p.slices.size(); ++i) {
    const Slice& s = p.slices[i];
    if (s.t1 <= now) continue;
    if (!first) first = &s;
    if (need <= 0.0) break;
    double seconds = std::min(need, s.t1 - std::max(now, s.t0));
    if (seconds <= 0.0) continue;
    double beta = dwell > 0.0 ? s.mode_rate[dwell_mode] : 0.0;
    double alpha = s.kappa * p.rho_max;
    base += beta * seconds;
    lp_.emplace_back(alpha - beta, seconds);
    need -= seconds;
  }
  if (!first) return kInf;              // past the deadline
  if (need > 1e-9) return kInf;         // not enough time left before it
  if (!timed) {
    // Progress takes no time in the relaxation: all of it at the cheapest
    // rate (the first slice's, by the suffix minima), dwell in the prefix.
    double total = (progress > 0.0 ? first->kappa * progress : 0.0) + base;
    return std::isfinite(total) ? total : kInf;
  }
  // Give progress the seconds where it costs least relative to dwelling.
  bool sorted = std::is_sorted(lp_.begin(), lp_.end());
  if (!sorted) std::sort(lp_.begin(), lp_.end());
  double left = progress_time, extra = 0.0;
  for (const auto& [diff, seconds] : lp_) {
    if (left <= 0.0) break;
    double take = std::min(left, seconds);
    extra += diff * take;
    left -= take;
  }
  double total = base + extra;
  return std::isfinite(total) ? std::max(0.0, total) : kInf;
}

double ProgressBound::estimate(const core::State& s) {
  if (!have_origin_) {
    clock_origin_.assign(clock_rate_.size(), 0.0);
    for (std::size_t y = 0; y < clock_rate_.size(); ++y) {
      if (!std::isnan(clock_rate_[y])) clock_origin_[y] = s.values[y] - clock_rate_[y] * s.time;
    }
    have_origin_ = true;
  }
  double bound = 0.0;
  for (std::size_t ci = 0; ci < candidates_.size(); ++ci) {
    const Candidate& c = candidates_[ci];
    const double x = s.values[c.x.index()];
    for (std::size_t g = 0; g < goal_atoms_.size(); ++g) {
      if (s.atoms[goal_atoms_[g].index()]) continue;
      // Per achiever: the progress it still needs (the largest gap over its
      // needs) and the dwell its landmark demands; the goal atom costs at
      // least the cheapest achiever.
      std::vector<double>& gap = gap_;
      std::vector<double>& theta = theta_;
      gap.assign(achievers_[g].size(), 0.0);
      theta.assign(achievers_[g].size(), -kInf);
      for (std::size_t i = 0; i < c.needs.size(); ++i) {
        const Need& need = c.needs[i];
        if (need.goal_atom != g) continue;
        const std::size_t k = c.achiever_of[i];
        gap[k] = std::max(gap[k], need.from_below ? need.threshold - x : x - need.threshold);
        if (need.from_below) theta[k] = std::max(theta[k], need.threshold);
      }
      const Profile& prof = profile(c, g);
      double least = kInf;
      for (std::size_t k = 0; k < achievers_[g].size(); ++k) {
        double dwell = 0.0;
        const std::size_t mode_index = dwell_mode_index_[ci][g][k];
        if (const auto& lm = dwell_[ci][g][k]; lm && std::isfinite(theta[k])) {
          dwell = lm->dwell_needed(s, c.x, theta[k]);
        }
        double progress = std::max(0.0, gap[k]);
        if (progress <= 0.0 && dwell <= 0.0) {
          least = 0.0;
          break;
        }
        double here = cheapest(prof, s.time, progress, dwell, mode_index);
        if (std::isfinite(here)) here = std::max(here, in_order(ci, g, k, prof, s, progress, theta[k]));
        least = std::min(least, here);
      }
      if (least == kInf) return kInf;
      bound = std::max(bound, least);
    }
  }
  return bound;
}

}  // namespace pddl::planner
