#include "planner/heuristics/progress_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/task/expression.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::Op;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPieces = 512;
// Pieces per lattice acceleration (the trajectory cost's speed grid): 128,
// and up to 4 times as many on journeys of many stretches, where the hull's
// error is paid once a stretch and the finer tables' cost (seconds) is small
// against the search's; on the short ones they cost more than they save.
constexpr int kAccelPieces = 128;
constexpr int kMostAccelPieces = 512;
int accel_pieces(int stretches) { return std::clamp(kAccelPieces * (stretches / 2), kAccelPieces, kMostAccelPieces); }

constexpr double kSlice = 0.25;      // seconds per time slice
constexpr std::size_t kMaxSlices = 4096;

}  // namespace

ProgressBound::ProgressBound(const core::Task& task, const TaskFacts& facts, double dt)
    : task_(task), progress_(*facts.progress), accumulator_(facts.progress->accumulator),
      modes_(progress_.mode_group >= 0 ? &facts.groups[static_cast<std::size_t>(progress_.mode_group)] : nullptr),
      constraint_box_(facts.bounds.box), clock_rate_(facts.bounds.clock_rate), horizon_(facts.bounds.horizon) {
  const std::size_t goals = progress_.goal_atoms.size();
  achievers_.resize(fluents().size());
  for (std::size_t ci = 0; ci < fluents().size(); ++ci) {
    const ProgressFluent& c = fluents()[ci];
    achievers_[ci].resize(goals);
    for (std::size_t g = 0; g < goals; ++g) {
      achievers_[ci][g].resize(progress_.achievers[g].size());
      for (std::size_t k = 0; k < progress_.achievers[g].size(); ++k) {
        Achiever& ach = achievers_[ci][g][k];
        const auto& lm = c.landmark[g][k];
        if (lm && modes_) {
          ach.dwell_mode = static_cast<std::size_t>(std::find(modes_->begin(), modes_->end(), lm->dwell_mode) -
                                                    modes_->begin());
        }
        const auto& chain = c.chain[g][k];
        if (!chain) continue;
        // Kinematic tables sized by the progress the initial state needs.
        const double most = 1.01 * c.initial_need[g][k] + 1.0;
        const double gain = lm ? lm->gain : kInf;
        auto& kin = ach.kinematic.emplace(*chain, dt, std::min(gain, most));
        // A speed bound the lattice proves holds in every reachable state:
        // it tightens the box every slice is evaluated over.
        const double cap = kin.speed_cap(task.initial_values[chain->speed.index()],
                                         task.initial_values[chain->accel.index()]);
        kin.use_speed_cap(cap);
        Interval& box = constraint_box_[chain->speed.index()];
        box.hi = std::min(box.hi, cap);
        ach.kinematic_progress = most;
      }
    }
  }
  profiles_.resize(fluents().size() * goals);
  is_mode_.assign(task.atom_names.size(), 0);
  if (modes_)
    for (core::AtomId m : *modes_) is_mode_[m.index()] = 1;
}

double ProgressBound::in_order(std::size_t ci, std::size_t g, std::size_t k, const Profile& prof,
                               const core::State& s, double progress, double theta) {
  Achiever& ach = achievers_[ci][g][k];
  auto& kin = ach.kinematic;
  const auto& lm = fluents()[ci].landmark[g][k];
  if (!kin || !lm || !std::isfinite(theta) || prof.slices.empty()) return 0.0;
  auto& schedule = ach.schedule;
  if (!schedule) {
    SliceRates rates;
    rates.width = prof.width > 0 ? prof.width : prof.slices.front().t1 - prof.slices.front().t0;
    const std::size_t mode = ach.dwell_mode;
    const double most = ach.kinematic_progress;
    const int pairs = static_cast<int>(std::ceil(most / lm->gain));
    const int pieces = accel_pieces(pairs);
    for (const Slice& sl : prof.slices) {
      rates.kappa.push_back(std::isfinite(sl.kappa) ? sl.kappa : 0.0);
      rates.dwell.push_back(std::isfinite(sl.mode_rate[mode]) ? sl.mode_rate[mode] : 0.0);
      for (std::size_t j = 0; j < kLines; ++j) {
        rates.alpha[j].push_back(sl.alpha[j]);
        rates.gamma[j].push_back(sl.gamma[j]);
      }
      rates.hulls.push_back(sl.hull);
      // Per acceleration of the command lattice: the rate is known more
      // closely where the acceleration is known exactly.
      std::vector<RateHull> per_accel;
      for (double a : kin->lattice_accels())
        per_accel.push_back(hull_with(fluents()[ci], g, sl, kin->chain().accel, a, pieces));
      rates.accel_hulls.push_back(std::move(per_accel));
    }
    schedule.emplace(std::move(rates), *kin, lm->gain, lm->per_reset(), most, pairs,
                     read_braking_entry(task_, kin->chain(), *lm));
  }
  const int resets = static_cast<int>(lm->resets_needed(s, fluents()[ci].x, theta));
  const bool in_dwell = s.atoms[lm->dwell_mode.index()];
  const double left = in_dwell ? lm->dwell_left(s) : 0.0;
  const double cap = constraint_box_[lm->companion.index()].hi - s.values[lm->companion.index()];
  return schedule->estimate(s, s.time, progress, resets, cap, in_dwell, left);
}

// The box of slice [t0, t1]: the constraint box with every clock-like
// fluent at its values in the slice, capped by the goal atom's achievers.
void ProgressBound::slice_box(std::size_t goal, double t0, double t1) {
  box_ = constraint_box_;
  for (std::size_t y = 0; y < box_.size(); ++y) {
    double r = clock_rate_[y];
    if (std::isnan(r)) continue;
    double a = clock_origin_[y] + r * t0, b = clock_origin_[y] + r * t1;
    box_[y] = {std::min(a, b), std::max(a, b)};
    if (r > 0) box_[y].hi = std::min(box_[y].hi, progress_.clock_bound[goal][y]);
  }
}

Interval ProgressBound::rate_of(const core::Process& p, core::NumVarId var, const IntervalContext& ctx) {
  Interval sum = Interval::point(0.0);
  for (const auto& r : p.rates) {
    if (r.var != var) continue;
    Interval v = evaluate_interval(r.rate, ctx, scratch_);
    sum = {sum.lo + v.lo, sum.hi + v.hi};
  }
  return sum;
}

bool ProgressBound::member(core::AtomId a) const { return is_mode_[a.index()] != 0; }

// Could a precondition hold on the current piece while mode m is the member
// of the group that holds? Members other than m are false; other atoms may
// be anything.
bool ProgressBound::could_hold(const Condition& cond, core::AtomId m, const IntervalContext& ctx) {
  switch (cond.kind) {
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return !member(cond.atom) || cond.atom == m;
    case Condition::Kind::NOT_ATOM: return !member(cond.atom) || cond.atom != m;
    case Condition::Kind::COMPARE:
      return possibly(evaluate_interval(cond.comparison.lhs, ctx, scratch_), cond.comparison.op,
                      evaluate_interval(cond.comparison.rhs, ctx, scratch_));
    case Condition::Kind::AND:
      return std::all_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return could_hold(k, m, ctx); });
    case Condition::Kind::OR:
      return std::any_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return could_hold(k, m, ctx); });
    default: return true;
  }
}

// Must it hold there? A comparison surely holds when its negation cannot
// hold anywhere on the piece.
bool ProgressBound::must_hold(const Condition& cond, core::AtomId m, const IntervalContext& ctx) {
  switch (cond.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::ATOM: return member(cond.atom) && cond.atom == m;
    case Condition::Kind::NOT_ATOM: return member(cond.atom) && cond.atom != m;
    case Condition::Kind::COMPARE: {
      const Interval l = evaluate_interval(cond.comparison.lhs, ctx, scratch_);
      const Interval r = evaluate_interval(cond.comparison.rhs, ctx, scratch_);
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
      return std::all_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return must_hold(k, m, ctx); });
    case Condition::Kind::OR:
      return std::any_of(cond.kids.begin(), cond.kids.end(), [&](const Condition& k) { return must_hold(k, m, ctx); });
    default: return false;
  }
}

// Per piece of the first bounded fluent rho reads and per mode: the least
// metric rate R and the largest progress rate rho, into kappa, rho,
// mode_rate and the (least R, largest rho) points of pieces_.
void ProgressBound::piece_rates(const ProgressFluent& c, const IntervalContext& ctx,
                                const std::vector<core::AtomId>& members, Slice& out, int split_pieces) {
  std::int32_t split = -1;
  for (std::int32_t v : c.split_vars) {
    const Interval& b = box_[static_cast<std::size_t>(v)];
    if (std::isfinite(b.lo) && std::isfinite(b.hi)) {
      split = v;
      break;
    }
  }
  const Interval whole = split >= 0 ? box_[static_cast<std::size_t>(split)] : Interval{};
  const int pieces = split >= 0 ? split_pieces : 1;
  for (int k = 0; k < pieces; ++k) {
    if (split >= 0) {
      double w = (whole.hi - whole.lo) / pieces;
      box_[static_cast<std::size_t>(split)] = {whole.lo + k * w, k + 1 == pieces ? whole.hi : whole.lo + (k + 1) * w};
    }
    for (std::size_t mi = 0; mi < members.size(); ++mi) {
      const core::AtomId m = members[mi];
      double r_lo = 0.0, rho_hi = 0.0;
      for (const core::Process& p : task_.processes) {
        bool sure = must_hold(p.precondition, m, ctx);
        bool may = sure || could_hold(p.precondition, m, ctx);
        if (!may) continue;
        Interval r = rate_of(p, accumulator_, ctx);
        r_lo += sure ? r.lo : std::min(0.0, r.lo);
        rho_hi += std::max(0.0, rate_of(p, c.x, ctx).hi);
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
      out.progresses[mi] = 1;
      pieces_.emplace_back(std::max(0.0, r_lo), rho_hi);
      out.rho = std::max(out.rho, rho_hi);
      double ratio = r_lo > 0.0 ? r_lo / rho_hi : 0.0;
      if (std::isnan(ratio)) ratio = 0.0;
      out.kappa = std::min(out.kappa, ratio);
    }
  }
}

// Lines under the rate: the lower convex hull of (0, least rate of any
// mode) and (rho_hi, least R) of every progressing piece lies under R
// wherever rho can be (a line of slope >= 0 only needs each piece's
// fastest end); take its edges at a few speeds.
void ProgressBound::rate_lines(Slice& out) {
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
  out.hull.clear();
  for (const auto& [r, rho] : hull_) out.hull.emplace_back(rho, r);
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
}

// The rates of box_ per piece and member (kappa, rho, mode_rate, pieces_).
ProgressBound::Slice ProgressBound::box_rates(const ProgressFluent& c, const std::vector<core::AtomId>& members,
                                              int pieces) {
  IntervalContext ctx{box_, Interval::everything(), Interval::everything(), &task_.externals};
  Slice out;
  out.kappa = kInf;
  out.mode_rate.assign(members.size(), kInf);
  out.progresses.assign(members.size(), 0);
  pieces_.clear();
  piece_rates(c, ctx, members, out, pieces);
  return out;
}

ProgressBound::Slice ProgressBound::slice(const ProgressFluent& c, std::size_t goal, double t0, double t1) {
  slice_box(goal, t0, t1);
  std::vector<core::AtomId> members;
  if (modes_) members = *modes_;
  else members.push_back(core::AtomId());  // one pseudo-mode: nothing known
  Slice out = box_rates(c, members, kPieces);
  out.t0 = t0;
  out.t1 = t1;
  rate_lines(out);
  return out;
}

RateHull ProgressBound::hull_with(const ProgressFluent& c, std::size_t goal, const Slice& sl, core::NumVarId fixed,
                                  double value, int pieces) {
  slice_box(goal, sl.t0, sl.t1);
  box_[fixed.index()] = Interval::point(value);
  std::vector<core::AtomId> members;
  if (modes_) {
    for (std::size_t mi = 0; mi < modes_->size(); ++mi)
      if (sl.progresses[mi]) members.push_back((*modes_)[mi]);
  } else {
    members.push_back(core::AtomId());
  }
  Slice out = box_rates(c, members, pieces);
  // The floor: the least rate of any mode, at any value of the fluent.
  out.mode_rate.assign(1, *std::min_element(sl.mode_rate.begin(), sl.mode_rate.end()));
  rate_lines(out);
  return out.hull;
}

// Slices of absolute time from 0 to the achievers' deadline (or the
// horizon), each with its bounds, then made non-decreasing by suffix minima.
const ProgressBound::Profile& ProgressBound::profile(std::size_t ci, std::size_t goal) {
  const ProgressFluent& c = fluents()[ci];
  std::optional<Profile>& cached = profiles_[ci * progress_.goal_atoms.size() + goal];
  if (cached) return *cached;
  double deadline = horizon_;
  for (std::size_t y = 0; y < clock_rate_.size(); ++y) {
    double r = clock_rate_[y];
    const double bound = progress_.clock_bound[goal][y];
    if (std::isnan(r) || r <= 0 || !std::isfinite(bound)) continue;
    deadline = std::min(deadline, (bound - clock_origin_[y]) / r);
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

// The cheapest achiever of goal atom g for progress fluent ci: the progress
// it still needs (the largest gap over its needs) and the dwell its landmark
// demands, costed by the LP and the ordered bound.
double ProgressBound::goal_atom_bound(std::size_t ci, std::size_t g, const core::State& s) {
  const ProgressFluent& c = fluents()[ci];
  const double x = s.values[c.x.index()];
  const std::size_t count = progress_.achievers[g].size();
  gap_.assign(count, 0.0);
  theta_.assign(count, -kInf);
  for (const ProgressFluent::Need& need : c.needs) {
    if (need.goal_atom != g) continue;
    const std::size_t k = need.achiever;
    gap_[k] = std::max(gap_[k], need.from_below ? need.threshold - x : x - need.threshold);
    if (need.from_below) theta_[k] = std::max(theta_[k], need.threshold);
  }
  const Profile& prof = profile(ci, g);
  double least = kInf;
  for (std::size_t k = 0; k < count; ++k) {
    double dwell = 0.0;
    if (const auto& lm = c.landmark[g][k]; lm && std::isfinite(theta_[k])) dwell = lm->dwell_needed(s, c.x, theta_[k]);
    const double progress = std::max(0.0, gap_[k]);
    if (progress <= 0.0 && dwell <= 0.0) return 0.0;
    double here = cheapest(prof, s.time, progress, dwell, achievers_[ci][g][k].dwell_mode);
    if (std::isfinite(here)) here = std::max(here, in_order(ci, g, k, prof, s, progress, theta_[k]));
    least = std::min(least, here);
  }
  return least;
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
  for (std::size_t ci = 0; ci < fluents().size(); ++ci) {
    for (std::size_t g = 0; g < progress_.goal_atoms.size(); ++g) {
      if (s.atoms[progress_.goal_atoms[g].index()]) continue;
      const double least = goal_atom_bound(ci, g, s);
      if (least == kInf) return kInf;
      bound = std::max(bound, least);
    }
  }
  return bound;
}

}  // namespace pddl::planner
