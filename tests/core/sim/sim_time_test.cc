// Time passing: processes, zero-crossing location and its accuracy,
// derived atoms along trajectories, traces, ticks (docs/semantics.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/sim/simulator.h"
#include "tests/core/sim/sim_builders.h"
#include "tests/core/sim/sim_recorder.h"

namespace pddl::core {
namespace {

using namespace testing;  // the builders

// ------------------------------------------------ processes, crossings

TEST(Processes, ProcessesContributeAndSwitchAtCrossing) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("fill", cmp(var(x), CmpOp::LT, num(5.0)), {rate(x, num(1.0))});
  b.process("fill-more", cmp(var(x), CmpOp::LT, num(5.0)), {rate(x, num(0.5))});
  Simulator sim(b.task);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 10.0).ok());
  EXPECT_NEAR(s.values[x.index()], 5.0, 1.5 * 2 * tol::kCrossingTime);
  EXPECT_NEAR(rec.first(Subject::PROCESS, 0), 5.0 / 1.5, 2 * tol::kCrossingTime);
}

TEST(Crossings, CrossingLocated) {
  // Braking from 9 cm/s with deceleration building at jerk 1.5: v = 9 - 0.75 t^2,
  // zero at sqrt(12); d(t) = 9t - 0.25 t^3. Event at v <= 0, and at d >= D.
  for (IntegratorKind kind : {IntegratorKind::AUTO, IntegratorKind::DORMAND_PRINCE, IntegratorKind::RK4}) {
    TaskBuilder b;
    NumVarId d = b.fluent("d", 0.0), v = b.fluent("v", 9.0), a = b.fluent("a", 0.0);
    AtomId moving = b.atom("moving", true), far = b.atom("far");
    b.process("brake", atom(moving), {rate(a, num(-1.5)), rate(v, var(a)), rate(d, var(v))});
    EventId stop = b.event("stop", all({atom(moving), cmp(var(v), CmpOp::LE, num(0.0))}),
                           {effects({}, {moving})});
    EventId mark = b.event("mark", all({not_atom(far), cmp(var(d), CmpOp::GE, num(10.0))}),
                           {effects({far}, {})});
    SimOptions opt;
    opt.integrator = kind;
    opt.integration.fixed_step = 1e-3;
    Simulator sim(b.task, opt);
    Recorder rec;
    sim.set_trace(&rec);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    ASSERT_TRUE(sim.advance(s, 5.0).ok());
    // 9t - 0.25 t^3 = 10: Newton from 1.2.
    double t = 1.2;
    for (int i = 0; i < 50; ++i) t -= (9 * t - 0.25 * t * t * t - 10) / (9 - 0.75 * t * t);
    const double numeric_slack = kind == IntegratorKind::AUTO ? 0.0 : 1e-9;
    EXPECT_NEAR(rec.first(Subject::EVENT, mark.value()), t, 2 * tol::kCrossingTime + numeric_slack)
        << to_string(kind);
    EXPECT_NEAR(rec.first(Subject::EVENT, stop.value()), std::sqrt(12.0),
                2 * tol::kCrossingTime + numeric_slack) << to_string(kind);
    EXPECT_NEAR(s.values[d.index()], 9 * std::sqrt(12.0) - 0.25 * std::pow(12.0, 1.5), 1e-7);
  }
}

TEST(Crossings, CrossingLocatedOnExponential) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 1.0);
  AtomId hit = b.atom("hit");
  b.process("grow", truth(), {rate(x, var(x))});
  EventId e = b.event("five", all({not_atom(hit), cmp(var(x), CmpOp::GE, num(5.0))}),
                      {effects({hit}, {})});
  Simulator sim(b.task);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 2.0).ok());
  EXPECT_NEAR(rec.first(Subject::EVENT, e.value()), std::log(5.0), 1e-8);
  EXPECT_GT(sim.stats().numeric_fallbacks, 0);  // x' = x is not polynomial
  EXPECT_NEAR(s.values[x.index()], std::exp(2.0), 1e-7);
}

TEST(Crossings, CrossingAccuracyOverManyThresholds) {
  // x' = v, v' = a, a' = -0.6 from (0, 4, 1): x(t) = 4t + t^2/2 - 0.1 t^3, rising on [0, 5].
  // One event per threshold; each located time is compared with Newton's root.
  double worst = 0.0;
  int count = 0;
  for (double threshold = 0.37; threshold < 19.9; threshold += 0.83) {
    TaskBuilder b;
    NumVarId x = b.fluent("x", 0.0), v = b.fluent("v", 4.0), a = b.fluent("a", 1.0);
    AtomId hit = b.atom("hit");
    b.process("move", truth(), {rate(x, var(v)), rate(v, var(a)), rate(a, num(-0.6))});
    EventId e = b.event("hit", all({not_atom(hit), cmp(var(x), CmpOp::GE, num(threshold))}),
                        {effects({hit}, {})});
    SimOptions opt;
    opt.scan_step = 1.0;
    Simulator sim(b.task, opt);
    Recorder rec;
    sim.set_trace(&rec);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    ASSERT_TRUE(sim.advance(s, 5.0).ok());
    double t = 1.0;
    for (int i = 0; i < 60; ++i) {
      t -= (4 * t + t * t / 2 - 0.1 * t * t * t - threshold) / (4 + t - 0.3 * t * t);
    }
    const double got = rec.first(Subject::EVENT, e.value());
    ASSERT_FALSE(std::isnan(got)) << threshold;
    EXPECT_GE(got, t - 1e-12) << "located before the crossing, threshold " << threshold;
    EXPECT_LE(got - t, tol::kCrossingTime + 1e-12) << threshold;
    worst = std::max(worst, std::fabs(got - t));
    ++count;
  }
  std::printf("[crossing] %d thresholds, worst location error %.2e s (tolerance %.0e)\n", count,
              worst, tol::kCrossingTime);
}

TEST(Processes, ChatteringIsZeno) {
  // x' = 1 below 1, x' = -1 from 1 on: the switching instants pile up at x = 1.
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("up", cmp(var(x), CmpOp::LT, num(1.0)), {rate(x, num(1.0))});
  b.process("down", cmp(var(x), CmpOp::GE, num(1.0)), {rate(x, num(-1.0))});
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  Outcome o = sim.advance(s, 3.0);
  EXPECT_EQ(o.violation, Violation::ZENO);
  EXPECT_NEAR(o.time, 1.0, 1e-6);
}

TEST(Derived, DerivedAtomsFollowFluents) {
  TaskBuilder b;
  NumVarId temp = b.fluent("temp", 0.0);
  AtomId hot = b.atom("hot"), seen = b.atom("seen");
  b.task.atom_is_derived[hot.index()] = true;
  b.task.axioms.push_back(Axiom{hot, cmp(var(temp), CmpOp::GE, num(3.0))});
  b.process("heat", truth(), {rate(temp, num(1.5))});
  EventId e = b.event("notice", all({atom(hot), not_atom(seen)}), {effects({seen}, {})});
  Simulator sim(b.task);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  EXPECT_FALSE(s.atoms[hot.index()]);
  ASSERT_TRUE(sim.advance(s, 4.0).ok());
  EXPECT_TRUE(s.atoms[hot.index()]);
  EXPECT_NEAR(rec.first(Subject::EVENT, e.value()), 2.0, 2 * tol::kCrossingTime);
}

TEST(Trace, TraceSamplesAtResolution) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("grow", truth(), {rate(x, num(1.0))});
  SimOptions opt;
  opt.trace_step = 0.25;
  Simulator sim(b.task, opt);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  // 0 (start), 0.25, 0.5, 0.75, 1.0 (end of advance)
  ASSERT_EQ(rec.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(rec.samples[2], 0.5);
}

TEST(Time, AdvanceLandsExactlyOnTicks) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("grow", truth(), {rate(x, num(0.1))});
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const double dt = 0.1;
  for (int tick = 1; tick <= 1000; ++tick) ASSERT_TRUE(sim.advance(s, tick * dt).ok());
  EXPECT_EQ(s.time, 1000 * dt);
  EXPECT_EQ(sim.advance(s, 5.0).violation, Violation::BAD_REQUEST);
}

}  // namespace
}  // namespace pddl::core
