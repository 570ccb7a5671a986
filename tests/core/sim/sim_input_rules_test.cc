// The simulator's rules for what plans and problems leave open (issues #12
// and #15, docs/semantics.md): [DurationNonNegative], [UnassignedFluent],
// [EventAtStep], [ConditionAtStep]. One test per rule or case, on small Tasks built in C++.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/sim/simulator.h"
#include "tests/core/sim/sim_builders.h"

namespace pddl::core {
namespace {

using namespace testing;  // the builders

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

SimOptions val_order(double near_tie = tol::kNearTie) {
  SimOptions o;
  o.ordering = Ordering::VAL;
  o.near_tie = near_tie;
  return o;
}

// A pump that runs for ?duration <= 5.
DurativeAction pump(AtomId done) {
  DurativeAction d;
  d.name = "pump t1";
  d.duration = {DurationConstraint{CmpOp::LE, num(5.0)}};
  d.end_effects = {effects({done}, {})};
  return d;
}

TEST(DurativeRules, DurationNonNegative) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  DurativeId p = b.durative(pump(done));
  Simulator sim(b.task, val_order());
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  // -2 meets (<= ?duration 5) but is no duration; neither is NaN.
  EXPECT_FALSE(sim.applicable(s, Snap::start(p, -2.0)));
  EXPECT_FALSE(sim.applicable(s, Snap::start(p, kUndefined)));
  EXPECT_TRUE(sim.applicable(s, Snap::start(p, 0.0)));
  const Snap snaps[] = {Snap::start(p, -2.0)};
  State t = s;
  Outcome o = sim.apply_happening(t, snaps);
  EXPECT_EQ(o.violation, Violation::DURATION);
  EXPECT_EQ(o.lhs, -2.0);
  EXPECT_EQ(o.op, CmpOp::GE);
  EXPECT_EQ(o.rhs, 0.0);
  EXPECT_EQ(describe(b.task, o),
            "duration constraint violated: start of 'pump t1' at t=0: ?duration >= 0 is -2 >= 0 (off by 2)");
}

// cost has no value; fill adds 3 to it, drain takes 2; check reads it.
struct Unassigned {
  TaskBuilder b;
  NumVarId cost = b.fluent("cost", kUndefined);
  NumVarId level = b.fluent("level", kUndefined);
  AtomId on = b.atom("on");
  ActionId fill = b.action("fill", truth(), {effects({}, {}, {increase(cost, num(3.0))})});
  ActionId drain = b.action("drain", truth(), {effects({}, {}, {decrease(level, num(2.0))})});
  ActionId at_least = b.action("at-least", cmp(var(cost), CmpOp::GE, num(0.0)), {effects({}, {})});
  ActionId below = b.action("below", cmp(var(cost), CmpOp::LT, num(0.0)), {effects({}, {})});
  ActionId start = b.action("start", truth(), {effects({on}, {})});
  Unassigned() { b.process("grow", atom(on), {rate(cost, num(1.0))}); }
};

TEST(UnassignedFluent, IncreaseAndDecreaseStartFromZero) {
  Unassigned u;
  Simulator sim(u.b.task, val_order());
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::action(u.fill), Snap::action(u.drain)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  EXPECT_EQ(s.values[u.cost.index()], 3.0);
  EXPECT_EQ(s.values[u.level.index()], -2.0);
}

TEST(UnassignedFluent, AComparisonThatReadsItIsFalse) {
  Unassigned u;
  Simulator sim(u.b.task, val_order());
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  // Neither (>= cost 0) nor its negation (< cost 0) holds.
  EXPECT_FALSE(sim.applicable(s, Snap::action(u.at_least)));
  EXPECT_FALSE(sim.applicable(s, Snap::action(u.below)));
  const Snap snaps[] = {Snap::action(u.at_least)};
  const Outcome o = sim.apply_happening(s, snaps);
  EXPECT_EQ(describe(u.b.task, o), "precondition violated: action 'at-least' at t=0: cost >= 0 is undefined: "
                                   "it reads a fluent that has no value");
}

TEST(UnassignedFluent, ContinuousChangeOfItIsAnIntegrationFailure) {
  // VAL aborts here ("Attempt to access undefined expression"); so do we,
  // as soon as the process runs, with the integrator's NON_FINITE.
  Unassigned u;
  Simulator sim(u.b.task, val_order());
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());  // nothing flows yet: fine
  const Snap snaps[] = {Snap::action(u.start)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  const Outcome o = sim.advance(s, 2.0);
  EXPECT_EQ(o.violation, Violation::INTEGRATION);
  EXPECT_EQ(o.integration, IntegrationStatus::NON_FINITE);
  EXPECT_EQ(o.time, 1.0);
}

// The vending machine's coin: dropped at 2.001, it falls (d'' = 1) and
// reaches d = 2 at 2.001 + 2 = 4.001 exactly in decimal arithmetic, where
// `land` opens the slot that `take` needs. In doubles the crossing is
// located a few 1e-16 s after the double nearest 4.001.
struct Coin {
  TaskBuilder b;
  NumVarId d = b.fluent("d", 0.0);
  NumVarId v = b.fluent("v", 0.0);
  AtomId falling = b.atom("falling");
  AtomId open = b.atom("open");
  ActionId drop = b.action("drop", truth(), {effects({falling}, {})});
  ActionId take = b.action("take", atom(open), {effects({}, {open})});
  Coin() {
    b.process("fall", atom(falling), {rate(d, var(v)), rate(v, num(1.0))});
    b.event("land", all({atom(falling), cmp(var(d), CmpOp::GE, num(2.0))}),
            {effects({open}, {falling}, {assign(d, num(0.0)), assign(v, num(0.0))})});
  }
  // Drop at 2.001, take at `at`: the outcome of the take.
  Outcome run(double at, const SimOptions& o) {
    Simulator sim(b.task, o);
    State s = sim.initial_state();
    EXPECT_TRUE(sim.start(s).ok());
    EXPECT_TRUE(sim.advance(s, 2.001).ok());
    const Snap first[] = {Snap::action(drop)};
    EXPECT_TRUE(sim.apply_happening(s, first).ok());
    if (Outcome a = sim.advance(s, at); !a.ok()) return a;
    const Snap second[] = {Snap::action(take)};
    return sim.apply_happening(s, second);
  }
};

TEST(EventAtStep, CrossingLocatedJustAfterTheStepFiresBeforeIt) {
  Coin c;
  EXPECT_TRUE(c.run(4.001, val_order()).ok());
  // Without the rule the step comes first and finds the slot closed: the
  // case this rule is for.
  EXPECT_EQ(c.run(4.001, val_order(0.0)).violation, Violation::PRECONDITION);
}

TEST(EventAtStep, StepAMicrosecondEarlyStillComesFirst) {
  Coin c;
  const Outcome o = c.run(4.000999, val_order());
  EXPECT_EQ(o.violation, Violation::PRECONDITION);
  EXPECT_EQ(o.atom, c.open);
}

TEST(EventAtStep, ExactTieKeepsTheStepsFirst) {
  // A clock reaches its threshold exactly at the step's time (both sides
  // equal): an event of that instant, after its steps [OrderingVal].
  TaskBuilder b;
  NumVarId clock = b.fluent("clock", 0.0);
  AtomId ready = b.atom("ready");
  b.process("time", truth(), {rate(clock, num(1.0))});
  b.event("tick", all({not_atom(ready), cmp(var(clock), CmpOp::GE, num(1.0))}), {effects({ready}, {})});
  ActionId act = b.action("act", atom(ready), {effects({}, {})});
  Simulator sim(b.task, val_order());
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  const Snap snaps[] = {Snap::action(act)};
  EXPECT_EQ(sim.apply_happening(s, snaps).violation, Violation::PRECONDITION);
}

// car--nyx's plan shifted by 0.001 s: v falls from 5 at 6.001 at rate 1 and
// `stop` at 11.001 needs (= (v) 0); v there is computed 8.9e-16 off.
struct Brake {
  TaskBuilder b;
  NumVarId v = b.fluent("v", 5.0);
  NumVarId a = b.fluent("a", 0.0);
  AtomId stopped = b.atom("stopped");
  ActionId brake = b.action("brake", truth(), {effects({}, {}, {assign(a, num(-1.0))})});
  ActionId stop = b.action("stop", cmp(var(v), CmpOp::EQ, num(0.0)),
                           {effects({stopped}, {}, {assign(a, num(0.0))})});
  Brake() { b.process("move", not_atom(stopped), {rate(v, var(a))}); }
  Outcome run(double at, const SimOptions& o) {
    Simulator sim(b.task, o);
    State s = sim.initial_state();
    EXPECT_TRUE(sim.start(s).ok());
    EXPECT_TRUE(sim.advance(s, 6.001).ok());
    const Snap first[] = {Snap::action(brake)};
    EXPECT_TRUE(sim.apply_happening(s, first).ok());
    EXPECT_TRUE(sim.advance(s, at).ok());
    const Snap second[] = {Snap::action(stop)};
    return sim.apply_happening(s, second);
  }
};

TEST(ConditionAtStep, EqualityOnAMovingFluentHoldsWhereItsSidesMeet) {
  Brake c;
  EXPECT_TRUE(c.run(11.001, val_order()).ok());
  const Outcome exact = c.run(11.001, val_order(0.0));
  ASSERT_EQ(exact.violation, Violation::PRECONDITION);  // what the rule is for
  EXPECT_NE(exact.lhs, 0.0);
  EXPECT_LT(std::fabs(exact.lhs), 1e-14);
  // A step 1e-6 s late misses the instant: v = -1e-6.
  EXPECT_EQ(c.run(11.001001, val_order()).violation, Violation::PRECONDITION);
}

}  // namespace
}  // namespace pddl::core
