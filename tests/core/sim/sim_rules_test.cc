// One test per named rule of docs/semantics.md, on small Tasks built in C++:
// events, ordering, durative actions, timed effects, constraints, slack.
// Time passing (processes, crossings, traces) is in sim_time_test.cc.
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

SimOptions with(Ordering o) {
  SimOptions opt;
  opt.ordering = o;
  return opt;
}

// ---------------------------------------------------------------- events

TEST(EventRules, EventCascadeFixpoint) {
  for (Ordering mode : {Ordering::VAL, Ordering::SEQUENTIAL}) {
    TaskBuilder b;
    AtomId p = b.atom("p"), q = b.atom("q"), r = b.atom("r");
    ActionId go = b.action("go", truth(), {effects({p}, {})});
    b.event("e1", atom(p), {effects({q}, {p})});
    b.event("e2", atom(q), {effects({r}, {q})});
    Simulator sim(b.task, with(mode));
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    const Snap snaps[] = {Snap::action(go)};
    Outcome o = sim.apply_happening(s, snaps);
    ASSERT_TRUE(o.ok()) << describe(b.task, o);
    EXPECT_TRUE(s.atoms[r.index()]);
    EXPECT_FALSE(s.atoms[p.index()] || s.atoms[q.index()]);
    EXPECT_EQ(sim.stats().events_fired, 2);
  }
}

TEST(EventRules, NoEventFiresTwiceAtOneInstant) {
  TaskBuilder b;
  AtomId p = b.atom("p"), q = b.atom("q");
  ActionId go = b.action("go", truth(), {effects({p}, {})});
  b.event("ping", atom(p), {effects({q}, {p})});
  b.event("pong", atom(q), {effects({p}, {q})});
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::action(go)};
  Outcome o = sim.apply_happening(s, snaps);
  EXPECT_EQ(o.violation, Violation::EVENT_TWICE);
  EXPECT_EQ(o.subject, Subject::EVENT);
  EXPECT_EQ(o.index, 0);
}

TEST(EventRules, NoEventFiresTwiceAfterTimeMoves) {
  // The same event may fire again at a later instant.
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0), k = b.fluent("k", 1.0), n = b.fluent("n", 0.0);
  b.process("grow", truth(), {rate(x, num(1.0))});
  b.event("tick", cmp(var(x), CmpOp::GE, var(k)),
          {effects({}, {}, {increase(k, num(1.0)), increase(n, num(1.0))})});
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  Outcome o = sim.advance(s, 3.5);
  ASSERT_TRUE(o.ok()) << describe(b.task, o);
  EXPECT_EQ(s.values[n.index()], 3.0);
}

TEST(EventRules, EventFalsifiesOwnPrecondition) {
  TaskBuilder b;
  AtomId p = b.atom("p");
  NumVarId x = b.fluent("x", 0.0);
  ActionId go = b.action("go", truth(), {effects({p}, {})});
  b.event("stuck", atom(p), {effects({}, {}, {increase(x, num(1.0))})});
  {
    Simulator sim(b.task);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    const Snap snaps[] = {Snap::action(go)};
    EXPECT_EQ(sim.apply_happening(s, snaps).violation, Violation::EVENT_NOT_FALSIFIED);
  }
  {  // relaxed: it fires once per instant and the cascade ends
    SimOptions opt;
    opt.check_event_falsifies = false;
    Simulator sim(b.task, opt);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    const Snap snaps[] = {Snap::action(go)};
    ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
    EXPECT_EQ(s.values[x.index()], 1.0);
  }
}

TEST(EventRules, NoEventEnabledInitially) {
  TaskBuilder b;
  AtomId p = b.atom("p", true), q = b.atom("q");
  b.event("early", atom(p), {effects({q}, {p})});
  {
    Simulator sim(b.task);
    State s = sim.initial_state();
    Outcome o = sim.start(s);
    EXPECT_EQ(o.violation, Violation::EVENT_IN_INITIAL);
    EXPECT_EQ(o.index, 0);
  }
  {
    SimOptions opt;
    opt.check_initial_events = false;
    Simulator sim(b.task, opt);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    EXPECT_TRUE(s.atoms[q.index()]);
  }
}

TEST(EventRules, EventFiresAtCrossingInsideStep) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0), y = b.fluent("y", 0.0);
  AtomId done = b.atom("done");
  b.process("grow", truth(), {rate(x, num(1.0))});
  EventId e = b.event("reach", all({not_atom(done), cmp(var(x), CmpOp::GE, num(2.5))}),
                      {effects({done}, {}, {assign(y, var(x))})});
  for (bool locate : {true, false}) {
    SimOptions opt;
    opt.scan_step = 1.0;
    opt.locate_crossings = locate;
    Simulator sim(b.task, opt);
    Recorder rec;
    sim.set_trace(&rec);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    ASSERT_TRUE(sim.advance(s, 4.0).ok());
    const double when = rec.first(Subject::EVENT, e.value());
    if (locate) {
      EXPECT_NEAR(when, 2.5, 2 * tol::kCrossingTime);
      EXPECT_NEAR(s.values[y.index()], 2.5, 2 * tol::kCrossingTime);
    } else {  // the DiNo/ENHSP reading: at the end of the scan step
      EXPECT_EQ(when, 3.0);
    }
  }
}

// -------------------------------------------------------------- ordering

// clock' = 1, tick: clock >= 1 -> ready; act needs ready.
struct TickTask {
  TaskBuilder b;
  AtomId ready;
  ActionId act;
  TickTask() {
    ready = b.atom("ready");
    NumVarId clock = b.fluent("clock", 0.0), next = b.fluent("next", 1.0);
    b.process("time", truth(), {rate(clock, num(1.0))});
    b.event("tick", cmp(var(clock), CmpOp::GE, var(next)),
            {effects({ready}, {}, {increase(next, num(1.0))})});
    act = b.action("act", atom(ready), {effects({}, {ready})});
  }
};

TEST(Ordering, OrderingValActionsBeforeTriggeredEvents) {
  TickTask t;
  Simulator sim(t.b.task, with(Ordering::VAL));
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  EXPECT_FALSE(s.atoms[t.ready.index()]);  // the tick is pending
  const Snap snaps[] = {Snap::action(t.act)};
  State late = s;
  Outcome o = sim.apply_happening(s, snaps);
  EXPECT_EQ(o.violation, Violation::PRECONDITION);
  EXPECT_EQ(o.atom, t.ready);
  // An epsilon later (as VAL plans are written) it works.
  ASSERT_TRUE(sim.advance(late, 1.001).ok());
  EXPECT_TRUE(sim.apply_happening(late, snaps).ok());
}

TEST(Ordering, OrderingSequentialTriggeredEventsFirst) {
  TickTask t;
  Simulator sim(t.b.task, with(Ordering::SEQUENTIAL));
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  EXPECT_TRUE(s.atoms[t.ready.index()]);
  const Snap snaps[] = {Snap::action(t.act)};
  EXPECT_TRUE(sim.apply_happening(s, snaps).ok());
}

TEST(Ordering, OrderingSequentialAppliesSnapsInOrder) {
  TaskBuilder b;
  AtomId p = b.atom("p"), q = b.atom("q");
  ActionId first = b.action("first", truth(), {effects({p}, {})});
  ActionId second = b.action("second", atom(p), {effects({q}, {})});
  const Snap snaps[] = {Snap::action(first), Snap::action(second)};
  {
    Simulator sim(b.task, with(Ordering::SEQUENTIAL));
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
    EXPECT_TRUE(s.atoms[q.index()]);
  }
  {  // VAL: both preconditions on the state the happening meets
    SimOptions opt = with(Ordering::VAL);
    opt.check_mutex = false;
    Simulator sim(b.task, opt);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    Outcome o = sim.apply_happening(s, snaps);
    EXPECT_EQ(o.violation, Violation::PRECONDITION);
    EXPECT_EQ(o.index, second.value());
  }
}

TEST(Ordering, MutexSnaps) {
  TaskBuilder b;
  AtomId p = b.atom("p");
  NumVarId x = b.fluent("x", 1.0), y = b.fluent("y", 0.0);
  ActionId add_p = b.action("add-p", truth(), {effects({p}, {})});
  ActionId del_p = b.action("del-p", truth(), {effects({}, {p})});
  ActionId inc1 = b.action("inc1", truth(), {effects({}, {}, {increase(x, num(1.0))})});
  ActionId inc2 = b.action("inc2", truth(), {effects({}, {}, {increase(x, num(2.0))})});
  ActionId set = b.action("set", truth(), {effects({}, {}, {assign(x, num(5.0))})});
  ActionId read = b.action("read", cmp(var(x), CmpOp::GE, num(0.0)),
                           {effects({}, {}, {assign(y, num(1.0))})});
  auto run = [&](std::vector<Snap> snaps, Ordering mode = Ordering::VAL) {
    Simulator sim(b.task, with(mode));
    State s = sim.initial_state();
    EXPECT_TRUE(sim.start(s).ok());
    Outcome o = sim.apply_happening(s, snaps);
    return std::make_pair(o, s);
  };
  EXPECT_EQ(run({Snap::action(add_p), Snap::action(del_p)}).first.violation, Violation::MUTEX);
  EXPECT_EQ(run({Snap::action(set), Snap::action(inc1)}).first.violation, Violation::MUTEX);
  EXPECT_EQ(run({Snap::action(read), Snap::action(inc1)}).first.violation, Violation::MUTEX);
  // Increases commute: not mutex, and they add up.
  auto [o, s] = run({Snap::action(inc1), Snap::action(inc2)});
  ASSERT_TRUE(o.ok()) << describe(b.task, o);
  EXPECT_EQ(s.values[x.index()], 4.0);
  // The sequential reading has no mutex: the later snap sees the earlier.
  auto [o2, s2] = run({Snap::action(set), Snap::action(inc1)}, Ordering::SEQUENTIAL);
  ASSERT_TRUE(o2.ok());
  EXPECT_EQ(s2.values[x.index()], 6.0);
}

TEST(Ordering, HappeningSimultaneous) {
  // Effects read the state before the happening: a swap works in VAL mode.
  TaskBuilder b;
  NumVarId x = b.fluent("x", 1.0), y = b.fluent("y", 2.0);
  ActionId swap = b.action("swap", truth(), {effects({}, {}, {assign(x, var(y)), assign(y, var(x))})});
  Simulator sim(b.task, with(Ordering::VAL));
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::action(swap)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  EXPECT_EQ(s.values[x.index()], 2.0);
  EXPECT_EQ(s.values[y.index()], 1.0);
}

// ------------------------------------------------------------- durative

DurativeAction heater(AtomId done, NumVarId temp, double limit) {
  DurativeAction d;
  d.name = "heat";
  d.duration.push_back({CmpOp::LE, num(5.0)});
  d.duration.push_back({CmpOp::GE, num(1.0)});
  d.over_all = cmp(var(temp), CmpOp::LE, num(limit));
  d.end_effects.push_back(effects({done}, {}));
  // d temp / dt = 2 / ?duration: rises by 2 over any duration.
  d.continuous.push_back(rate(temp, div(num(2.0), duration())));
  return d;
}

TEST(Durative, DurativeEndScheduled) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeId heat = b.durative(heater(done, temp, 100.0));
  Simulator sim(b.task);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 0.5).ok());
  const Snap snaps[] = {Snap::start(heat, 4.0)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  ASSERT_TRUE(sim.advance(s, 4.4).ok());
  EXPECT_FALSE(s.atoms[done.index()]);
  ASSERT_EQ(s.running.size(), 1u);
  ASSERT_TRUE(sim.advance(s, 6.0).ok());
  EXPECT_TRUE(s.atoms[done.index()]);
  EXPECT_TRUE(s.running.empty());
  EXPECT_DOUBLE_EQ(rec.first(Subject::DURATIVE_END, heat.value()), 4.5);
  // DurativeContinuous: rate 2/?duration for 4 s.
  EXPECT_NEAR(s.values[temp.index()], 2.0, 1e-12);
}

TEST(Durative, DurationConstraints) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeId heat = b.durative(heater(done, temp, 100.0));
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  EXPECT_FALSE(sim.applicable(s, Snap::start(heat, 6.0)));
  EXPECT_TRUE(sim.applicable(s, Snap::start(heat, 5.0)));
  const Snap snaps[] = {Snap::start(heat, 6.0)};
  Outcome o = sim.apply_happening(s, snaps);
  EXPECT_EQ(o.violation, Violation::DURATION);
  EXPECT_EQ(o.lhs, 6.0);
  EXPECT_EQ(o.rhs, 5.0);
}

TEST(Durative, DurationNonNegative) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeAction d = heater(done, temp, 100.0);
  d.duration = {{CmpOp::EQ, num(-2.0)}};
  DurativeId heat = b.durative(d);
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::start(heat, -2.0)};
  Outcome o = sim.apply_happening(s, snaps);
  EXPECT_EQ(o.violation, Violation::DURATION);
  EXPECT_EQ(o.lhs, -2.0);
}

// A range whose duration the planner decides at the end: 1 <= ?d <= 5, no
// ?duration read before the end.
DurativeAction open_heater(AtomId done, NumVarId temp) {
  DurativeAction d;
  d.name = "heat";
  d.duration.push_back({CmpOp::LE, num(5.0)});
  d.duration.push_back({CmpOp::GE, num(1.0)});
  d.end_effects.push_back(effects({done}, {}));
  d.continuous.push_back(rate(temp, num(2.0)));
  return d;
}

TEST(Durative, DurativeOpenEnd) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeId heat = b.durative(open_heater(done, temp));
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap start[] = {Snap::start_open(heat)};
  ASSERT_TRUE(sim.apply_happening(s, start).ok());
  ASSERT_EQ(s.running.size(), 1u);
  EXPECT_TRUE(s.running[0].open);
  EXPECT_EQ(s.running[0].duration, 5.0);      // the longest: where it ends by itself
  EXPECT_EQ(s.running[0].min_duration, 1.0);  // the least: before it no END
  const Snap end[] = {Snap::end(heat)};
  ASSERT_TRUE(sim.advance(s, 0.5).ok());
  State early = s;
  EXPECT_EQ(sim.apply_happening(early, end).violation, Violation::DURATION);
  ASSERT_TRUE(sim.advance(s, 3.0).ok());
  ASSERT_TRUE(sim.apply_happening(s, end).ok());
  EXPECT_TRUE(s.running.empty());
  EXPECT_TRUE(s.atoms[done.index()]);
  EXPECT_DOUBLE_EQ(s.values[temp.index()], 6.0);
  // Not ended: it ends at its longest duration.
  State t = sim.initial_state();
  ASSERT_TRUE(sim.start(t).ok());
  ASSERT_TRUE(sim.apply_happening(t, start).ok());
  ASSERT_TRUE(sim.advance(t, 9.0).ok());
  EXPECT_TRUE(t.running.empty());
  EXPECT_DOUBLE_EQ(t.values[temp.index()], 10.0);
}

TEST(Ordering, ValHappenings) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 1.0), y = b.fluent("y", 0.0);
  ActionId inc1 = b.action("inc1", truth(), {effects({}, {}, {increase(x, num(1.0))})});
  ActionId inc2 = b.action("inc2", truth(), {effects({}, {}, {increase(x, num(2.0))})});
  ActionId read = b.action("read", cmp(var(x), CmpOp::GE, num(0.0)), {effects({}, {}, {assign(y, num(1.0))})});
  SimOptions o = with(Ordering::SEQUENTIAL);
  o.val_happenings = true;
  Simulator sim(b.task, o);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  // One by one, as the planner applies them: commuting increases may share
  // an instant; a snap reading what an earlier one wrote may not.
  ASSERT_TRUE(sim.apply_happening(s, std::vector<Snap>{Snap::action(inc1)}).ok());
  ASSERT_TRUE(sim.apply_happening(s, std::vector<Snap>{Snap::action(inc2)}).ok());
  State t = s;
  EXPECT_EQ(sim.apply_happening(t, std::vector<Snap>{Snap::action(read)}).violation, Violation::MUTEX);
  // Once time has moved on, it is a new happening.
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  EXPECT_TRUE(sim.apply_happening(s, std::vector<Snap>{Snap::action(read)}).ok());
}

// temp reaches 2 exactly as the heater ends (5 s): `over all (< temp 2)`
// holds on PDDL's open interval; the invariant is not monitored in the
// last microsecond [OverAllEndGrace], so the plain simulator accepts it;
// the planner's search also wants it at the end, by a margin on strict
// comparisons only [OverAllAtEnd], so it refuses the strict one and accepts
// `(<= temp 2)` met exactly.
Outcome heat_to_the_bound(CmpOp op, bool at_end) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeAction d = heater(done, temp, 2.0);
  d.over_all = cmp(var(temp), op, num(2.0));
  DurativeId heat = b.durative(d);
  SimOptions o;
  o.over_all_at_end = at_end;
  Simulator sim(b.task, o);
  State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::start(heat, 5.0)};
  EXPECT_TRUE(sim.apply_happening(s, snaps).ok());
  return sim.advance(s, 10.0);
}

TEST(Durative, OverAllEndGrace) {
  EXPECT_TRUE(heat_to_the_bound(CmpOp::LT, false).ok());
  EXPECT_TRUE(heat_to_the_bound(CmpOp::LE, false).ok());
}

TEST(Durative, OverAllAtEnd) {
  const Outcome strict = heat_to_the_bound(CmpOp::LT, true);
  EXPECT_EQ(strict.violation, Violation::INVARIANT);
  EXPECT_EQ(strict.subject, Subject::DURATIVE_OVER_ALL);
  EXPECT_TRUE(heat_to_the_bound(CmpOp::LE, true).ok());
}

TEST(Durative, OverAllMonitored) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeId heat = b.durative(heater(done, temp, 1.5));  // 2/5 per s: 1.5 at t = 3.75
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::start(heat, 5.0)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  Outcome o = sim.advance(s, 10.0);
  EXPECT_EQ(o.violation, Violation::INVARIANT);
  EXPECT_EQ(o.subject, Subject::DURATIVE_OVER_ALL);
  EXPECT_NEAR(o.time, 3.75, 2 * tol::kCrossingTime);
  ASSERT_TRUE(o.has_comparison);
  EXPECT_GT(o.lhs, 1.5);
  EXPECT_NEAR(o.lhs - o.rhs, 0.0, 1e-8);
}

TEST(Durative, OverAllIsAnOpenInterval) {
  // The invariant may fail exactly at the end: only (start, end) is checked.
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeAction d = heater(done, temp, 2.0);
  d.over_all = cmp(var(temp), CmpOp::LT, num(2.0));
  d.at_end = cmp(var(temp), CmpOp::GE, num(2.0));
  DurativeId heat = b.durative(d);
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::start(heat, 2.0)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  Outcome o = sim.advance(s, 3.0);
  ASSERT_TRUE(o.ok()) << describe(b.task, o);
  EXPECT_TRUE(s.atoms[done.index()]);
}

TEST(Durative, OverAllOpenAtTheStart) {
  // over all (> temp 0): temp = 0 at the start is fine if it rises at once,
  // a violation from the start if it does not.
  for (double rise : {2.0, 0.0}) {
    TaskBuilder b;
    AtomId done = b.atom("done");
    NumVarId temp = b.fluent("temp", 0.0);
    DurativeAction d = heater(done, temp, 100.0);
    d.over_all = cmp(var(temp), CmpOp::GT, num(0.0));
    d.continuous = {rate(temp, num(rise))};
    DurativeId heat = b.durative(d);
    Simulator sim(b.task);
    State s = sim.initial_state();
    ASSERT_TRUE(sim.start(s).ok());
    ASSERT_TRUE(sim.advance(s, 1.0).ok());
    const Snap snaps[] = {Snap::start(heat, 2.0)};
    ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
    Outcome o = sim.advance(s, 4.0);
    if (rise > 0) {
      EXPECT_TRUE(o.ok()) << describe(b.task, o);
      EXPECT_TRUE(s.atoms[done.index()]);
    } else {
      EXPECT_EQ(o.violation, Violation::INVARIANT);
      EXPECT_EQ(o.time, 1.0);
    }
  }
}

TEST(Durative, AtEndChecked) {
  TaskBuilder b;
  AtomId done = b.atom("done");
  NumVarId temp = b.fluent("temp", 0.0);
  DurativeAction d = heater(done, temp, 100.0);
  d.at_end = cmp(var(temp), CmpOp::GE, num(3.0));
  DurativeId heat = b.durative(d);
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const Snap snaps[] = {Snap::start(heat, 2.0)};
  ASSERT_TRUE(sim.apply_happening(s, snaps).ok());
  Outcome o = sim.advance(s, 3.0);
  EXPECT_EQ(o.violation, Violation::PRECONDITION);
  EXPECT_EQ(o.subject, Subject::DURATIVE_END);
  EXPECT_DOUBLE_EQ(o.time, 2.0);
  EXPECT_NEAR(o.lhs, 2.0, 1e-12);
}

// ------------------------------------------------- timed effects, constraints

TEST(TimedEffects, TimedEffectsAtTheirTime) {
  TaskBuilder b;
  AtomId p = b.atom("p"), q = b.atom("q");
  NumVarId x = b.fluent("x", 0.0);
  b.timed(1.5, effects({p}, {}, {assign(x, num(7.0))}));
  EventId e = b.event("see", all({atom(p), not_atom(q)}), {effects({q}, {})});
  Simulator sim(b.task);
  Recorder rec;
  sim.set_trace(&rec);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  EXPECT_FALSE(s.atoms[p.index()]);
  ASSERT_TRUE(sim.advance(s, 3.0).ok());
  EXPECT_TRUE(s.atoms[q.index()]);
  EXPECT_EQ(s.values[x.index()], 7.0);
  EXPECT_EQ(rec.first(Subject::TIMED_EFFECT, 0), 1.5);
  EXPECT_EQ(rec.first(Subject::EVENT, e.value()), 1.5);
  EXPECT_EQ(s.next_timed_effect, 1u);
}

TEST(GlobalConstraints, GlobalConstraintsDead) {
  TaskBuilder b;
  NumVarId x = b.fluent("x", 0.0);
  b.process("grow", truth(), {rate(x, num(2.0))});
  b.constraint(cmp(var(x), CmpOp::LE, num(5.0)));
  Simulator sim(b.task);
  State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  Outcome o = sim.advance(s, 10.0);
  EXPECT_EQ(o.violation, Violation::GLOBAL_CONSTRAINT);
  EXPECT_NEAR(o.time, 2.5, 2 * tol::kCrossingTime);
  EXPECT_NE(describe(b.task, o).find("x <= 5"), std::string::npos) << describe(b.task, o);
}

TEST(Comparisons, ComparisonSlack) {
  TaskBuilder b;
  b.fluent("x", 0.0);
  ActionId neg = b.action("neg", cmp(var(NumVarId(0)), CmpOp::LT, num(0.0)), {effects({}, {})});
  ActionId eq = b.action("eq", cmp(var(NumVarId(0)), CmpOp::EQ, num(5e-5)), {effects({}, {})});
  Simulator exact(b.task);
  SimOptions val;
  val.slack = tol::kValSlack;
  Simulator loose(b.task, val);
  State s = exact.initial_state();
  EXPECT_FALSE(exact.applicable(s, Snap::action(neg)));
  EXPECT_TRUE(loose.applicable(s, Snap::action(neg)));   // VAL: (< x 0) holds at x = 0
  EXPECT_FALSE(exact.applicable(s, Snap::action(eq)));
  EXPECT_TRUE(loose.applicable(s, Snap::action(eq)));
}

}  // namespace
}  // namespace pddl::core
