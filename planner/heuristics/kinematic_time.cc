#include "planner/heuristics/kinematic_time.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pddl::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Position after tau from (x0, v0) using acceleration `first` for t1, then
// `second` for the rest (x' = k v).
double position(double k, double x0, double v0, double first, double t1, double second, double tau) {
  const double t2 = tau - t1;
  const double v1 = v0 + first * t1;
  return x0 + k * (v0 * t1 + 0.5 * first * t1 * t1 + v1 * t2 + 0.5 * second * t2 * t2);
}

}  // namespace

KinematicTime::KinematicTime(std::vector<Motion> motions, double dt, double horizon,
                             std::vector<core::AtomId> goal_atoms)
    : motions_(std::move(motions)), dt_(dt), horizon_(horizon), goal_atoms_(std::move(goal_atoms)) {
  // Jumps widen the speed bands they land in; a target whose band a jump
  // lands outside of gets no bound.
  for (Motion& m : motions_) {
    std::vector<MotionTarget> kept;
    for (MotionTarget t : m.targets) {
      bool sound = true;
      for (const Motion::Jump& j : m.jumps) {
        if (!t.v.contains(j.to)) {
          sound = false;
          break;
        }
        if (!std::isfinite(j.from.lo)) t.v.lo = -kInf;
        if (!std::isfinite(j.from.hi)) t.v.hi = kInf;
        const double w = std::max(j.to - j.from.lo, j.from.hi - j.to);
        if (std::isfinite(w)) t.v = {t.v.lo - w, t.v.hi + w};
      }
      if (sound) kept.push_back(t);
    }
    m.targets = std::move(kept);
  }
}

bool KinematicTime::reachable(const Motion& m, const MotionTarget& t, double x0, double v0, double tau) {
  const double lo = m.a_lo, hi = m.a_hi;
  const double v_lo = std::max(t.v.lo, v0 + lo * tau), v_hi = std::min(t.v.hi, v0 + hi * tau);
  if (v_lo > v_hi) return false;
  if (hi - lo < 1e-12) {  // one trajectory
    const double x = position(m.k, x0, v0, lo, tau, lo, tau);
    return x >= t.x.lo - 1e-9 && x <= t.x.hi + 1e-9;
  }
  // x_max(vf): accelerate first, brake last; concave in vf. x_min(vf): the
  // reverse, convex. Extremes at the ends of [v_lo, v_hi] or a stationary point.
  auto x_max = [&](double vf) {
    const double t1 = std::clamp((vf - v0 - lo * tau) / (hi - lo), 0.0, tau);
    return position(m.k, x0, v0, hi, t1, lo, tau);
  };
  auto x_min = [&](double vf) {
    const double t1 = std::clamp((v0 + hi * tau - vf) / (hi - lo), 0.0, tau);
    return position(m.k, x0, v0, lo, t1, hi, tau);
  };
  double most = std::max(x_max(v_lo), x_max(v_hi)), least = std::min(x_min(v_lo), x_min(v_hi));
  // Stationary points: d x_max / d vf = 0 where the speed at the switch is 0
  // (k > 0): vf = v0 + lo tau - (hi - lo) v0 / ... evaluated by sampling the
  // interval finely enough: both are quadratics in vf, so three points and
  // the vertex suffice.
  for (auto f : {+1, -1}) {
    // Vertex of the quadratic through three samples.
    const double a = v_lo, b = 0.5 * (v_lo + v_hi), c = v_hi;
    auto val = [&](double vf) { return f > 0 ? x_max(vf) : x_min(vf); };
    const double fa = val(a), fb = val(b), fc = val(c);
    const double den = (a - b) * (a - c) * (b - c);
    if (std::fabs(den) > 1e-18) {
      const double qa = (c * (fb - fa) + b * (fa - fc) + a * (fc - fb)) / den;
      const double qb = (c * c * (fa - fb) + b * b * (fc - fa) + a * a * (fb - fc)) / den;
      if (std::fabs(qa) > 1e-18) {
        const double vertex = std::clamp(-qb / (2 * qa), a, c);
        if (f > 0) most = std::max(most, val(vertex));
        else least = std::min(least, val(vertex));
      }
    }
    if (f > 0) most = std::max(most, fb);
    else least = std::min(least, fb);
  }
  return most >= t.x.lo - 1e-9 && least <= t.x.hi + 1e-9;
}

double KinematicTime::first_time(const Motion& m, const MotionTarget& t, const core::State& s) const {
  const double x0 = s.values[m.x.index()], v = s.values[m.v.index()];
  if (std::isnan(x0) || std::isnan(v)) return 0.0;
  std::vector<double>& starts = starts_;
  starts.assign(1, v);
  for (const Motion::Jump& j : m.jumps)
    if (j.from.contains(v)) starts.push_back(j.to);
  // The instants the target can be met at: ticks, and for a durative end
  // a tick plus its longest duration's fraction of a step.
  const double phase = std::fmod(t.phase, dt_);
  for (double tau = 0.0; s.time + tau <= horizon_ + 1e-9; tau += dt_) {
    for (double v0 : starts) {
      if (phase > 1e-12 && tau > 0 && reachable(m, t, x0, v0, tau - dt_ + phase)) return tau - dt_ + phase;
      if (reachable(m, t, x0, v0, tau)) return tau;
    }
  }
  return kInf;
}

double KinematicTime::estimate(const core::State& s) const {
  double bound = 0.0;
  const std::size_t self = goal_atoms_.size();  // the slot of the goal's own bands
  for (const Motion& m : motions_) {
    // A goal atom already true needs achieving again only when x must still
    // move and every achiever freezes x: then x leaving its band ends it.
    std::vector<char>& skip = skip_;
    skip.assign(self + 1, 0);
    for (const MotionTarget& t : m.targets) {
      if (t.goal_atom == SIZE_MAX || !s.atoms[goal_atoms_[t.goal_atom].index()]) continue;
      if (!t.frozen || t.x.contains(s.values[m.x.index()])) skip[t.goal_atom] = 1;
    }
    // Per goal atom (or the goal itself): the least over its achievers'
    // targets; the goal needs them all.
    std::vector<double>& least = least_;
    std::vector<char>& used = used_;
    least.assign(self + 1, kInf);
    used.assign(self + 1, 0);
    for (const MotionTarget& t : m.targets) {
      const std::size_t slot = t.goal_atom == SIZE_MAX ? self : t.goal_atom;
      if (skip[slot]) continue;
      used[slot] = 1;
      least[slot] = std::min(least[slot], first_time(m, t, s));
    }
    for (std::size_t i = 0; i <= self; ++i)
      if (used[i]) bound = std::max(bound, least[i]);
  }
  return bound;
}

}  // namespace pddl::planner
