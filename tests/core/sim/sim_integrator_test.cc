// The integrators of core/sim/integrator.h against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sim/integrator.h"
#include "tests/core/sim/sim_builders.h"

namespace pddl::core {
namespace {

using namespace testing;  // the builders

struct System {
  std::vector<ContinuousEffect> effects;  // owned here; the Flow points into it
  Flow flow;
  void finish(std::size_t n) {
    flow.num_vars = n;
    for (const ContinuousEffect& e : effects) flow.terms.push_back({e.var, &e.rate, 0.0});
  }
};

constexpr NumVarId X(0), V(1), A(2);

// dx/dt = 3: x = 1 + 3t.
System linear() {
  System s;
  s.effects.push_back(rate(X, num(3.0)));
  s.finish(1);
  return s;
}

// da/dt = -1.5 (jerk), dv/dt = a, dx/dt = v: a cubic in x.
System cubic() {
  System s;
  s.effects.push_back(rate(A, num(-1.5)));
  s.effects.push_back(rate(V, var(A)));
  s.effects.push_back(rate(X, var(V)));
  s.finish(3);
  return s;
}
double cubic_x(double t, double x0, double v0, double a0) {
  return x0 + v0 * t + a0 * t * t / 2 - 1.5 * t * t * t / 6;
}

// dx/dt = 0.7 x: exponential, not a polynomial.
System exponential() {
  System s;
  s.effects.push_back(rate(X, mul(num(0.7), var(X))));
  s.finish(1);
  return s;
}

double run(IntegratorKind kind, System& s, std::vector<double> x0, double t0, double t,
           std::size_t which, IntegratorOptions options = {}) {
  auto integ = make_integrator(kind, options);
  EXPECT_EQ(integ->begin(s.flow, x0, t0), IntegrationStatus::OK);
  std::vector<double> x(x0.size());
  EXPECT_EQ(integ->state_at(t, x), IntegrationStatus::OK);
  return x[which];
}

TEST(Integrators, ExactIsExactOnLinearFlow) {
  System s = linear();
  EXPECT_DOUBLE_EQ(run(IntegratorKind::EXACT, s, {1.0}, 2.0, 7.5, 0), 1.0 + 3.0 * 5.5);
}

TEST(Integrators, ExactIsExactOnCubicFromJerk) {
  System s = cubic();
  for (double t : {0.1, 1.0, 3.4641016, 10.0}) {
    const double got = run(IntegratorKind::EXACT, s, {5.0, 9.0, 0.0}, 0.0, t, 0);
    EXPECT_NEAR(got, cubic_x(t, 5.0, 9.0, 0.0), 1e-12 * std::max(1.0, std::fabs(got)));
  }
  auto integ = make_integrator(IntegratorKind::EXACT);
  std::vector<double> x0{5.0, 9.0, 0.0};
  ASSERT_EQ(integ->begin(s.flow, x0, 0.0), IntegrationStatus::OK);
  EXPECT_EQ(integ->exact_vars(), 3u);
  EXPECT_EQ(integ->numeric_vars(), 0u);
}

TEST(Integrators, ExactHandlesTimeDependentRate) {
  System s;
  s.effects.push_back(rate(X, mul(num(2.0), total_time())));  // dx/dt = 2t: x = t^2
  s.finish(1);
  EXPECT_NEAR(run(IntegratorKind::EXACT, s, {1.0}, 1.0, 3.0, 0), 9.0, 1e-12);
}

TEST(Integrators, ExactFallsBackOnExponential) {
  System s = exponential();
  auto integ = make_integrator(IntegratorKind::EXACT);
  std::vector<double> x0{2.0};
  ASSERT_EQ(integ->begin(s.flow, x0, 0.0), IntegrationStatus::OK);
  EXPECT_EQ(integ->exact_vars(), 0u);   // not applicable ...
  EXPECT_EQ(integ->numeric_vars(), 1u);  // ... so Dormand-Prince takes it
  std::vector<double> x(1);
  ASSERT_EQ(integ->state_at(3.0, x), IntegrationStatus::OK);
  EXPECT_NEAR(x[0], 2.0 * std::exp(2.1), 1e-8 * x[0]);
}

TEST(Integrators, MixedFlowKeepsPolynomialPartExact) {
  // clock' = 1 (exact), cost' = 1 / (10 - clock) (not polynomial):
  // cost(t) = ln(10 / (10 - t)) from clock = cost = 0.
  System s;
  s.effects.push_back(rate(X, num(1.0)));
  s.effects.push_back(rate(V, div(num(1.0), sub(num(10.0), var(X)))));
  s.finish(2);
  auto integ = make_integrator(IntegratorKind::AUTO);
  std::vector<double> x0{0.0, 0.0};
  ASSERT_EQ(integ->begin(s.flow, x0, 0.0), IntegrationStatus::OK);
  EXPECT_EQ(integ->exact_vars(), 1u);
  EXPECT_EQ(integ->numeric_vars(), 1u);
  std::vector<double> x(2);
  ASSERT_EQ(integ->state_at(9.0, x), IntegrationStatus::OK);
  EXPECT_EQ(x[0], 9.0);  // exactly, no rounding drift
  EXPECT_NEAR(x[1], std::log(10.0), 1e-9);
}

TEST(Integrators, DormandPrinceMeetsItsToleranceOnExponential) {
  System s = exponential();
  for (double rtol : {1e-6, 1e-10}) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = rtol;
    const double got = run(IntegratorKind::DORMAND_PRINCE, s, {1.0}, 0.0, 5.0, 0, o);
    const double want = std::exp(3.5);
    EXPECT_NEAR(got, want, 100 * rtol * want) << "rtol " << rtol;
  }
}

TEST(Integrators, Rk4IsFourthOrder) {
  System s = exponential();
  auto error = [&](double h) {
    IntegratorOptions o;
    o.fixed_step = h;
    return std::fabs(run(IntegratorKind::RK4, s, {1.0}, 0.0, 2.0, 0, o) - std::exp(1.4));
  };
  const double ratio = error(0.1) / error(0.05);
  EXPECT_GT(ratio, 14.0);  // 2^4 = 16
  EXPECT_LT(ratio, 18.0);
  EXPECT_LT(error(1e-3), 1e-12 * 10);
}

TEST(Integrators, EulerIsFirstOrder) {
  System s = exponential();
  auto error = [&](double h) {
    IntegratorOptions o;
    o.fixed_step = h;
    return std::fabs(run(IntegratorKind::EULER, s, {1.0}, 0.0, 2.0, 0, o) - std::exp(1.4));
  };
  const double ratio = error(0.01) / error(0.005);
  EXPECT_GT(ratio, 1.9);
  EXPECT_LT(ratio, 2.1);
}

TEST(Integrators, NumericMethodsAgreeWithClosedFormOnCubic) {
  System s = cubic();
  const double want = cubic_x(3.0, 0.0, 9.0, 0.0);
  EXPECT_NEAR(run(IntegratorKind::DORMAND_PRINCE, s, {0.0, 9.0, 0.0}, 0.0, 3.0, 0), want, 1e-9);
  // RK4 is exact on a cubic (its local error is fifth order).
  EXPECT_NEAR(run(IntegratorKind::RK4, s, {0.0, 9.0, 0.0}, 0.0, 3.0, 0), want, 1e-9);
}

TEST(Integrators, StateAtAnswersAnyTimeInAnyOrder) {
  System s = exponential();
  auto integ = make_integrator(IntegratorKind::DORMAND_PRINCE);
  std::vector<double> x0{1.0};
  ASSERT_EQ(integ->begin(s.flow, x0, 0.0), IntegrationStatus::OK);
  std::vector<double> x(1);
  for (double t : {2.0, 0.5, 1.5, 1.0, 1.999, 0.25}) {
    ASSERT_EQ(integ->state_at(t, x), IntegrationStatus::OK);
    EXPECT_NEAR(x[0], std::exp(0.7 * t), 1e-8) << t;
  }
}

TEST(Integrators, NonFiniteIsReported) {
  System s;
  s.effects.push_back(rate(X, div(num(1.0), var(V))));  // 1/0
  s.finish(2);
  auto integ = make_integrator(IntegratorKind::RK4);
  std::vector<double> x0{0.0, 0.0};
  ASSERT_EQ(integ->begin(s.flow, x0, 0.0), IntegrationStatus::OK);
  std::vector<double> x(2);
  EXPECT_EQ(integ->state_at(1.0, x), IntegrationStatus::NON_FINITE);
}

}  // namespace
}  // namespace pddl::core
