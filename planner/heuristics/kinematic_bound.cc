#include "planner/heuristics/kinematic_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pddl::planner {

namespace {

using core::AtomId;
using core::NumVarId;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
constexpr double kQuantum = 64.0;            // box-fallback keys: 1/64 of a unit of speed
constexpr std::size_t kCellsPerStretch = 1024; // distance cells of a stretch's table
constexpr std::size_t kMaxTables = 4096;       // current-stretch tables kept at once
constexpr int kMaxLattice = 512;               // lattice points per axis
constexpr int kSwitchSamples = 16;             // braking switch moments per interval

}  // namespace

KinematicBound::KinematicBound(const KinematicChain& chain, double dt, double longest)
    : chain_(chain), dt_(dt) {
  range_ = longest;
  grid_ = range_ / static_cast<double>(kCellsPerStretch);
  cells_ = kCellsPerStretch + 2;
  const double c = chain_.step_up;
  lattice_ = std::isfinite(c) && c > 0 && c == chain_.step_down && !chain_.instant_stop && chain_.lattice_safe &&
             (chain_.jerk_modes.empty() || chain_.jerk_exact) && chain_.v_max / (c * dt_) < kMaxLattice &&
             (chain_.a_hi - chain_.a_lo) / c < kMaxLattice;
  cap_ = chain_.v_max;
  rest_ = table(lattice_ ? lattice_endings(0, 0, true) : box_endings(0.0), cells_);
}

KinematicBound::Range KinematicBound::lattice_range() const {
  const double c = chain_.step_up, dv = c * dt_;
  return {static_cast<int>(std::floor(chain_.v_max / dv + kEps)), static_cast<int>(std::ceil(chain_.a_lo / c - kEps)),
          static_cast<int>(std::floor(chain_.a_hi / c + kEps))};
}

std::optional<std::pair<int, int>> KinematicBound::lattice_point(const core::State& s) const {
  const double v = s.values[chain_.speed.index()], a = s.values[chain_.accel.index()];
  const double c = chain_.step_up, dv = c * dt_;
  const double vi = std::round(v / dv), ai = std::round(a / c);
  const bool on = std::fabs(v - vi * dv) <= 1e-6 * (1.0 + std::fabs(v)) &&
                  std::fabs(a - ai * c) <= 1e-6 * (1.0 + std::fabs(a)) && vi >= 0 && vi < kMaxLattice &&
                  std::fabs(ai) < kMaxLattice;
  if (!lattice_ || !on) return std::nullopt;
  return std::make_pair(static_cast<int>(vi), static_cast<int>(ai));
}

bool KinematicBound::token_spent(const core::State& s) const {
  const double t = s.time / dt_;
  return chain_.has_token && !s.atoms[chain_.token.index()] && std::fabs(t - std::round(t)) <= 1e-6 * (1.0 + std::fabs(t));
}

KinematicBound::Endings KinematicBound::lattice_endings(int v_index, int a_index, bool command_now) const {
  const double c = chain_.step_up, dv = c * dt_;
  const auto [v_top, a_bottom, a_top] = lattice_range();
  const int a_count = a_top - a_bottom + 1;
  const bool braking = !chain_.jerk_modes.empty() && chain_.jerk > 0;
  auto slot = [&](int vi, int ai) { return static_cast<std::size_t>(vi * a_count + (ai - a_bottom)); };
  const std::size_t slots = static_cast<std::size_t>((v_top + 1) * a_count);
  std::vector<double> now(slots, -kInf), next(slots, -kInf), best(slots, -kInf);
  Endings out;
  if (v_index < 0 || v_index > v_top || a_index < a_bottom || a_index > a_top) return {{0.0, kInf}};
  now[slot(v_index, a_index)] = 0.0;
  // Without a command now, the start is no earlier copy of a later return to it.
  best[slot(v_index, a_index)] = command_now ? 0.0 : -kInf;
  if (v_index == 0) out.emplace_back(0.0, 0.0);
  for (int k = 0; k < 100000; ++k) {
    bool any = false;
    std::fill(next.begin(), next.end(), -kInf);
    const double t0 = k * dt_;
    for (int vi = 0; vi <= v_top; ++vi) {
      for (int ai = a_bottom; ai <= a_top; ++ai) {
        const double d = now[slot(vi, ai)];
        if (d == -kInf) continue;
        if (d >= range_) {  // every ending from here covers more than the tables hold
          out.emplace_back(t0, kInf);
          continue;
        }
        const double v = vi * dv;
        auto reach = [&](int nvi, int nai, double nd) {
          double& cell = next[slot(nvi, nai)];
          double& seen = best[slot(nvi, nai)];
          if (nd <= seen) return;  // the same point earlier, no less progress
          seen = std::max(seen, nd);
          cell = std::max(cell, nd);
          any = true;
        };
        const int lowest = k == 0 && !command_now ? 0 : -1, highest = k == 0 && !command_now ? 0 : 1;
        for (int step = lowest; step <= highest; ++step) {
          const int nai = ai + step;
          if (nai < a_bottom || nai > a_top) continue;
          const double na = nai * c;
          const int nvi = vi + nai;  // v after the interval, in steps of c dt
          if (nvi > v_top) continue;
          if (nvi < 0 || (nvi == 0 && nai <= 0 && vi > 0)) {
            // At rest within the interval (or at its end): a halt.
            const double stop = nai < 0 ? std::min(dt_, -v / na) : dt_;
            const double nd = d + v * stop + 0.5 * na * stop * stop;
            out.emplace_back(t0 + stop, nd);
            reach(0, std::max(std::min(0, a_top), a_bottom), nd);
            continue;
          }
          const double nd = d + v * dt_ + 0.5 * na * dt_ * dt_;
          if (nvi == 0) out.emplace_back(t0 + dt_, nd);
          reach(nvi, nai, nd);
        }
        // The switch into braking at any moment of this interval, with any
        // command applied now (the largest speed the interval allows).
        if (braking) {
          for (int step = lowest; step <= highest; ++step) {
            const int nai = ai + step;
            if (nai < a_bottom || nai > a_top) continue;
            const double na = nai * c;
            const double span = na < 0 ? std::min(dt_, -v / na) : dt_;
            for (int i = 0; i < kSwitchSamples; ++i) {
              const double ta = span * i / kSwitchSamples, tb = span * (i + 1) / kSwitchSamples;
              const double va = std::max(0.0, v + na * ta), vb = std::max(0.0, v + na * tb);
              const double lo = std::min(va, vb), hi = std::max(va, vb);
              const double far = d + v * tb + 0.5 * std::max(0.0, na) * tb * tb;
              out.emplace_back(t0 + ta + braking_time(lo, chain_.jerk), far + braking_distance(hi, chain_.jerk));
            }
          }
        }
      }
    }
    if (!any) break;
    std::swap(now, next);
  }
  return out;
}

std::vector<double> KinematicBound::lattice_accels() const {
  std::vector<double> out;
  if (!lattice_) return out;
  const Range r = lattice_range();
  for (int i = r.a_bottom; i <= r.a_top; ++i) out.push_back(i * chain_.step_up);
  return out;
}

KinematicBound::Endings KinematicBound::box_endings(double v0) const {
  const double up = std::max(0.0, chain_.a_hi), down = -chain_.a_lo;
  if (!(down > 0)) return {{0.0, kInf}};  // it can never slow down: nothing known
  // v(t) <= min(v0 + up t, v_max, down (T - t)), concave in t: the midpoint
  // rule over-estimates its integral.
  auto most = [&](double T) {
    const int parts = 64;
    double sum = 0.0;
    for (int i = 0; i < parts; ++i) {
      const double t = (i + 0.5) * T / parts;
      sum += std::min({v0 + up * t, chain_.v_max, down * (T - t)});
    }
    return sum * T / parts;
  };
  const double h = std::max(range_ / chain_.v_max, chain_.v_max / down) / 256.0;
  Endings out;
  for (int j = 1; j < 100000; ++j) {
    const double far = most(j * h);
    out.emplace_back((j - 1) * h, far);
    if (far >= range_) break;
  }
  return out;
}

KinematicBound::Endings KinematicBound::braking_endings(double v0, double a0) const {
  const double j = chain_.jerk;
  if (!(v0 > 0)) return {{0.0, 0.0}};
  const double t = (a0 + std::sqrt(a0 * a0 + 2.0 * j * v0)) / j;
  const double d = v0 * t + 0.5 * a0 * t * t - j * t * t * t / 6.0;
  // Rounding towards an earlier, longer stop.
  return {{t * (1.0 - 1e-9), d * (1.0 + 1e-9) + 1e-9}};
}

std::vector<double> KinematicBound::table(const Endings& endings, std::size_t cells) const {
  // Per cell, the earliest ending whose progress reaches into it (progress
  // beyond the table counts for the last cell); then the least from each
  // cell upwards: covering j cells, any ending that covers at least as much.
  std::vector<double> out(cells, kInf);
  for (const auto& [time, progress] : endings) {
    if (!(progress >= 0.0)) continue;  // covers nothing
    const double at = progress / grid_;
    const std::size_t j = at >= static_cast<double>(cells - 1) ? cells - 1 : static_cast<std::size_t>(std::floor(at));
    out[j] = std::min(out[j], time);
  }
  for (std::size_t j = cells - 1; j-- > 0;) out[j] = std::min(out[j], out[j + 1]);
  return out;
}

double KinematicBound::rest_time(double length) const {
  if (!(length > 0)) return 0.0;
  const std::size_t j = static_cast<std::size_t>(std::floor(length / grid_));
  return j < rest_.size() ? rest_[j] : rest_.back();
}

const std::vector<double>& KinematicBound::current_table(const core::State& s) {
  const double v = s.values[chain_.speed.index()], a = s.values[chain_.accel.index()];
  if (chain_.jerk_exact)
    for (AtomId m : chain_.jerk_modes)
      if (s.atoms[m.index()]) return scratch_ = table(braking_endings(v, a), cells_);
  std::uint64_t key;
  if (const auto point = lattice_point(s)) {
    const auto [vi, ai] = *point;
    // At an instant whose command token is spent, a stays until the next.
    const bool spent = token_spent(s);
    key = static_cast<std::uint64_t>(vi) << 20 | static_cast<std::uint64_t>(ai + kMaxLattice) |
          static_cast<std::uint64_t>(spent) << 40;
    auto it = current_.find(key);
    if (it == current_.end()) {
      if (current_.size() >= kMaxTables) current_.clear();
      it = current_.emplace(key, table(lattice_endings(vi, ai, !spent), cells_)).first;
    }
    return it->second;
  }
  // Off the lattice: the box bound from the speed, rounded up.
  const double q = std::ceil(std::clamp(v, 0.0, chain_.v_max) * kQuantum);
  key = (std::uint64_t{1} << 63) | static_cast<std::uint64_t>(q);
  auto it = current_.find(key);
  if (it == current_.end()) {
    if (current_.size() >= kMaxTables) current_.clear();
    it = current_.emplace(key, table(box_endings(q / kQuantum), cells_)).first;
  }
  return it->second;
}

double KinematicBound::speed_cap(double v0, double a0) const {
  if (!lattice_ || !chain_.stops_at_zero) return chain_.v_max;
  const double c = chain_.step_up, dv = c * dt_;
  const double vi = std::round(v0 / dv), ai = std::round(a0 / c);
  const bool on = std::fabs(v0 - vi * dv) <= 1e-9 * (1.0 + std::fabs(v0)) && std::fabs(a0 - ai * c) <= 1e-9 * (1.0 + std::fabs(a0));
  if (!on || v0 < 0) return chain_.v_max;
  return std::floor(chain_.v_max / dv + kEps) * dv;
}

double KinematicBound::least_stop(const core::State& s) const {
  const double v0 = s.values[chain_.speed.index()], a0 = s.values[chain_.accel.index()];
  if (!(v0 > 0) || chain_.instant_stop) return 0.0;
  if (chain_.jerk_exact)
    for (AtomId m : chain_.jerk_modes)
      if (s.atoms[m.index()]) {
        const double d = braking_endings(v0, a0).front().second;
        return std::max(0.0, (d - 2e-9) * (1.0 - 2e-9));  // the exact stop, rounded down
      }
  bool held = true;
  double phase = 0.0;
  if (chain_.has_token) {
    held = s.atoms[chain_.token.index()];
    phase = std::max(0.0, (s.values[chain_.tick.index()] - s.values[chain_.clock.index()]) / chain_.clock_rate);
  }
  // Integrated with the acceleration at each step's right end (it only
  // falls) and the distance at its lower speed, so the result is low.
  const double h = dt_ / 64.0, base = std::min(a0, 0.0);
  double vel = v0, x = 0.0, t = 0.0;
  for (int i = 0; i < 1 << 16; ++i) {
    t += h;
    double accel = chain_.a_lo;
    if (std::isfinite(chain_.step_down)) {
      accel = std::max(chain_.a_lo, base - chain_.step_down * commands_by(t, held, phase) - chain_.jerk * t);
    }
    vel += accel * h;
    if (vel <= 0.0) break;
    x += vel * h;
  }
  return x * (1.0 - 1e-9);
}

double KinematicBound::current_time(const core::State& s, double length) {
  if (!(length > 0)) return 0.0;
  const std::vector<double>& now = current_table(s);
  const std::size_t j = static_cast<std::size_t>(std::floor(length / grid_));
  return now[std::min(j, now.size() - 1)];
}

const std::vector<double>& KinematicBound::progress_envelope(const core::State& s, double step, std::size_t count) {
  const double v = std::clamp(s.values[chain_.speed.index()], 0.0, chain_.v_max);
  const double a = std::clamp(s.values[chain_.accel.index()], chain_.a_lo, chain_.a_hi);
  // In a braking mode the motion is known: a' = -jerk until rest.
  if (chain_.jerk_exact)
    for (AtomId m : chain_.jerk_modes)
      if (s.atoms[m.index()]) {
        envelope_scratch_.assign(count, 0.0);
        const double j = chain_.jerk;
        const double stop = v > 0 ? (a + std::sqrt(a * a + 2.0 * j * v)) / j : 0.0;
        auto x = [&](double t) {
          t = std::min(t, stop);
          return v * t + 0.5 * a * t * t - j * t * t * t / 6.0;
        };
        for (std::size_t m = 0; m < count; ++m) envelope_scratch_[m] = x((static_cast<double>(m) + 1.0) * step) * (1.0 + 1e-9) + 1e-9;
        return envelope_scratch_;
      }
  // Otherwise: a(t) <= min(a_hi, max(a0, 0) + step_up N(t)), N(t) the
  // commands possible by t (decision instants, tokens), integrated with
  // the speed capped at v_max; rounded up to 1/64 so that tables are shared.
  const double v0 = std::ceil(v * kQuantum) / kQuantum, a0 = std::ceil(a * kQuantum) / kQuantum;
  bool held = false;
  double phase = 0.0;
  if (chain_.has_token) {
    held = s.atoms[chain_.token.index()];
    phase = (s.values[chain_.tick.index()] - s.values[chain_.clock.index()]) / chain_.clock_rate;
    phase = std::floor(std::max(0.0, phase) * kQuantum) / kQuantum;
  }
  const double qv = v0 * kQuantum, qa = a0 * kQuantum + 32768.0, qp = phase * kQuantum;
  const bool keyed = qv < 65536.0 && qa >= 0.0 && qa < 65536.0 && qp < 32768.0;
  const std::uint64_t key = static_cast<std::uint64_t>(qv) | static_cast<std::uint64_t>(qa) << 16 |
                            static_cast<std::uint64_t>(qp) << 32 | static_cast<std::uint64_t>(held) << 48;
  if (keyed) {
    auto it = envelopes_.find(key);
    if (it != envelopes_.end() && it->second.size() >= count) return it->second;
  }
  std::vector<double> out = envelope(v0, a0, held, phase, step, count);
  if (!keyed) return envelope_scratch_ = std::move(out);
  if (envelopes_.size() >= kMaxTables) envelopes_.clear();
  return envelopes_[key] = std::move(out);
}

double KinematicBound::commands_by(double t, bool held, double phase) const {
  double n = std::floor(t / dt_ + kEps) + 1.0;  // one per decision instant from now
  if (chain_.has_token) {
    double tokens = held ? 1.0 : 0.0;
    if (t + kEps >= phase) tokens += std::floor((t - phase) * chain_.clock_rate / chain_.period + kEps) + 1.0;
    n = std::min(n, tokens);
  }
  return n;
}

std::vector<double> KinematicBound::rest_envelope(double step, std::size_t count) const {
  return envelope(0.0, 0.0, true, 0.0, step, count);
}

std::vector<double> KinematicBound::envelope(double v0, double a0, bool held, double phase, double step,
                                             std::size_t count) const {
  std::vector<double> out(count, 0.0);
  const double h = std::min(step, dt_) / 50.0;
  double vel = v0, x = 0.0, t = 0.0;
  const double base = std::max(a0, 0.0);
  for (std::size_t m = 0; m < count; ++m) {
    const double until = (static_cast<double>(m) + 1.0) * step;
    while (t < until - 1e-12) {
      const double dtc = std::min(h, until - t);
      const double w = t + dtc;  // the right end: acceleration only grows
      double accel = chain_.a_hi;
      if (std::isfinite(chain_.step_up)) {
        accel = std::min(chain_.a_hi, base + chain_.step_up * commands_by(w, held, phase));
      }
      vel = std::min(cap_, vel + std::max(0.0, accel) * dtc);
      x += vel * dtc;
      t = w;
    }
    out[m] = x;
  }
  return out;
}

}  // namespace pddl::planner
