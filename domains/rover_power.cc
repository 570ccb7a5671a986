// Equation 1 of Della Penna et al. (2010): the power the rover's engine draws,
// loaded by core/ as the domain's external numeric function `engine-power`.
//
//   engine-power(v, a) = (1/2 rho V^2 cd area + m (g crr + A)) V      [W]
//   with V = v / 100 (m/s) and A = a / 100 (m/s^2)
//
// The physical constants are arguments rather than compiled-in numbers, so a
// problem that changes the vehicle (its mass, say) changes the power too.
// The interval extension lets the planner's heuristic bound the power over
// ranges of speed and acceleration (core/ground/external_abi.h).
#include <algorithm>
#include <cmath>

#include "core/ground/external_abi.h"

PDDL_EXT_ABI_VERSION_FUNCTION

namespace {

constexpr int kArity = 8;  // v [cm/s], a [cm/s^2], rho, cd, area, m, g, crr

struct Range {
  double lo, hi;
};

// 0 * inf is 0 for bounds.
double times(double a, double b) { return a == 0.0 || b == 0.0 ? 0.0 : a * b; }

Range mul(Range a, Range b) {
  const double c[4] = {times(a.lo, b.lo), times(a.lo, b.hi), times(a.hi, b.lo), times(a.hi, b.hi)};
  return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
}

Range add(Range a, Range b) { return {a.lo + b.lo, a.hi + b.hi}; }

Range square(Range a) {
  const double l = times(a.lo, a.lo), h = times(a.hi, a.hi);
  if (a.lo <= 0.0 && a.hi >= 0.0) return {0.0, std::max(l, h)};
  return {std::min(l, h), std::max(l, h)};
}

}  // namespace

PDDL_EXT_EXPORT double pddl_ext_engine_power(const double* args, int n) {
  if (n != kArity) return std::nan("");
  const double speed = args[0] / 100.0;
  const double accel = args[1] / 100.0;
  const double rho = args[2], cd = args[3], area = args[4];
  const double mass = args[5], gravity = args[6], crr = args[7];
  const double drag = 0.5 * rho * speed * speed * cd * area;
  return (drag + mass * (gravity * crr + accel)) * speed;
}

// The same formula in interval arithmetic: every value of the function over
// the argument box lies in [out_lo, out_hi].
PDDL_EXT_EXPORT int pddl_ext_engine_power_bounds(const double* lo, const double* hi, int n,
                                                 double* out_lo, double* out_hi) {
  if (n != kArity) return 1;
  for (int i = 0; i < n; ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i]) || lo[i] > hi[i]) return 1;
  }
  auto arg = [&](int i) { return Range{lo[i], hi[i]}; };
  const Range speed = {lo[0] / 100.0, hi[0] / 100.0};
  const Range accel = {lo[1] / 100.0, hi[1] / 100.0};
  const Range drag = mul(mul(mul(Range{0.5, 0.5}, arg(2)), square(speed)), mul(arg(3), arg(4)));
  const Range rolling = mul(arg(5), add(mul(arg(6), arg(7)), accel));
  const Range power = mul(add(drag, rolling), speed);
  if (std::isnan(power.lo) || std::isnan(power.hi)) return 1;
  *out_lo = power.lo;
  *out_hi = power.hi;
  return 0;
}
