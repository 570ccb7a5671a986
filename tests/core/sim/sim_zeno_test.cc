// Chattering a few nanoseconds apart ends with ZENO instead of a hang
// (utc--patty in the sequential reading did this before tol::kZenoStretch).
#include <gtest/gtest.h>

#include <chrono>

#include "core/sim/simulator.h"
#include "tests/core/sim/sim_builders.h"

namespace pddl::core::testing {
namespace {

TEST(Processes, ChatteringNanosecondsApartIsZeno) {
  // x climbs to 1; the event knocks it back by 1e-8, so it reaches 1 again
  // 1e-8 s later: crossings wider than the crossing tolerance, forever.
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("climb", cmp(var(x), CmpOp::LT, num(1.0)), {rate(x, num(1.0))});
  b.event("knock", cmp(var(x), CmpOp::GE, num(1.0)), {effects({}, {}, {assign(x, num(1.0 - 1e-8))})});
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  auto t0 = std::chrono::steady_clock::now();
  Outcome o = sim.advance(s, 5.0);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(o.violation, Violation::ZENO);
  EXPECT_NEAR(o.time, 1.0, 1e-4);
  // Not a performance check: a hang would take hours; anything sane is fine.
  EXPECT_LT(seconds, 30.0);
}

}  // namespace
}  // namespace pddl::core::testing
