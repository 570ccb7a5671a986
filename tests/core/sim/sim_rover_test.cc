// The test vector of ../shared/rover/MODEL.md, on the rover task written
// directly in C++ (the grounder's version of it is checked by an
// integration test once the grounder exists). The numbers here are the ones
// MODEL.md states, not computed by this code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/sim/simulator.h"
#include "tests/core/sim/sim_builders.h"

namespace pddl::core {
namespace {

using namespace testing;  // the builders

// Equation 1 of MODEL.md: args v [cm/s], a [cm/s^2], rho, cd, area, m, g, crr.
double engine_power(const double* x, int) {
  const double speed = x[0] / 100.0, accel = x[1] / 100.0;
  return (0.5 * x[2] * speed * speed * x[3] * x[4] + x[5] * (x[6] * x[7] + accel)) * speed;
}

struct Rover {
  TaskBuilder b;
  AtomId stopped, running, braking, cooling, ready, arrived;
  NumVarId d, s, v, a, charge, tc, clock, cost, next_tick;
  ActionId start_engine, accelerate, decelerate, arrive;
  EventId max_distance, arrest, restart, halt, control_tick;

  Rover() {
    stopped = b.atom("stopped", true);
    running = b.atom("running");
    braking = b.atom("braking");
    cooling = b.atom("cooling");
    ready = b.atom("ready", true);
    arrived = b.atom("arrived");
    d = b.fluent("d", 0);
    s = b.fluent("s", 0);
    v = b.fluent("v", 0);
    a = b.fluent("a", 0);
    charge = b.fluent("charge", 18000);
    tc = b.fluent("tc", 0);
    clock = b.fluent("clock", 0);
    cost = b.fluent("cost", 0);
    next_tick = b.fluent("next-tick", 1);
    // Constants folded the way the grounder folds static fluents.
    const double volt = 28, v_max = 10, c_min = 17000, a_max = 4.5, a_step = 1.5, jerk = 1.5;
    const double gs = 25, gc = 10, t_cool = 6, d_max = 130, d_final = 200, tolerance = 1, t_max = 60;
    ExternalId ep = b.external("engine-power", 8, engine_power);
    auto power = [&] {
      return add(num(gs), external(ep, {var(v), var(a), num(0.1), num(1.0), num(1.0), num(71.73),
                                        num(3.8), num(0.8)}));
    };
    auto cost_rate = [&](NumExpr p) {
      NumExpr p2 = p;
      return div(mul(std::move(p), std::move(p2)), sub(num(t_max), var(clock)));
    };
    b.constraint(cmp(var(v), CmpOp::LE, num(v_max)));
    b.constraint(cmp(var(charge), CmpOp::GE, num(c_min)));

    start_engine = b.action("start-engine", all({atom(stopped), not_atom(arrived)}),
                            {effects({running}, {stopped})});
    accelerate = b.action("accelerate",
                          all({atom(running), atom(ready),
                               cmp(add(var(a), num(a_step)), CmpOp::LE, num(a_max))}),
                          {effects({}, {ready}, {increase(a, num(a_step))})});
    decelerate = b.action("decelerate",
                          all({atom(running), atom(ready),
                               cmp(sub(var(a), num(a_step)), CmpOp::GE, num(-a_max))}),
                          {effects({}, {ready}, {decrease(a, num(a_step))})});
    arrive = b.action("arrive",
                      all({atom(running), cmp(var(v), CmpOp::EQ, num(0)),
                           cmp(var(a), CmpOp::EQ, num(0)),
                           cmp(sub(var(d), num(d_final)), CmpOp::LE, num(tolerance)),
                           cmp(sub(var(d), num(d_final)), CmpOp::GE, num(-tolerance)),
                           cmp(var(clock), CmpOp::LE, num(t_max))}),
                      {effects({arrived, stopped}, {running})});

    b.process("time-passing", truth(), {rate(clock, num(1))});
    b.process("idle", atom(stopped),
              {rate(charge, neg(num(gs / volt))), rate(cost, cost_rate(num(gs)))});
    b.process("drive", any({atom(running), atom(braking)}),
              {rate(d, var(v)), rate(s, var(v)), rate(v, var(a)),
               rate(charge, neg(div(power(), num(volt)))), rate(cost, cost_rate(power()))});
    b.process("automatic-braking", atom(braking), {rate(a, num(-jerk))});
    b.process("cool-down", atom(cooling),
              {rate(tc, num(1)), rate(charge, neg(num((gs + gc) / volt))),
               rate(cost, cost_rate(num(gs + gc)))});

    max_distance = b.event("max-distance", all({atom(running), cmp(var(s), CmpOp::GE, num(d_max))}),
                           {effects({braking}, {running}, {assign(a, num(0))})});
    arrest = b.event("arrest", all({atom(braking), cmp(var(v), CmpOp::LE, num(0))}),
                     {effects({cooling}, {braking},
                              {assign(v, num(0)), assign(a, num(0)), assign(tc, num(0))})});
    restart = b.event("restart", all({atom(cooling), cmp(var(tc), CmpOp::GE, num(t_cool))}),
                      {effects({running}, {cooling}, {assign(s, num(0))})});
    halt = b.event("halt", all({atom(running), cmp(var(a), CmpOp::LE, num(-0.75)),
                                cmp(var(v), CmpOp::LE, num(0))}),
                   {effects({}, {}, {assign(v, num(0)), assign(a, num(0))})});
    control_tick = b.event("control-tick", cmp(var(clock), CmpOp::GE, var(next_tick)),
                           {effects({ready}, {}, {increase(next_tick, num(1))})});
  }
};

struct EventLog : TraceSink {
  struct Entry {
    std::int32_t event;
    double time;
    State state;
  };
  std::vector<Entry> events;
  void on_happening(Subject s, std::int32_t i, double t, const State& st) override {
    if (s == Subject::EVENT) events.push_back({i, t, st});
  }
  const Entry* first(EventId e) const {
    for (const Entry& x : events) {
      if (x.event == e.value()) return &x;
    }
    return nullptr;
  }
};

struct Expected {
  double max_distance, arrest, restart, d, charge, cost;
};

// Runs the commands (time, action) and then lets time pass to 27 s in steps
// of `step` (ticks: k * step, never accumulated).
void check(Ordering ordering, const std::vector<std::pair<double, ActionId>>& plan,
           const Rover& r, const Expected& want, double step, IntegratorKind kind) {
  SimOptions opt;
  opt.ordering = ordering;
  opt.integrator = kind;
  Simulator sim(r.b.task, opt);
  EventLog log;
  sim.set_trace(&log);
  State st = sim.initial_state();
  ASSERT_TRUE(sim.start(st).ok());
  std::size_t next = 0;
  for (int tick = 0; tick * step <= 27.0 + 1e-9; ++tick) {
    const double t = tick * step;
    while (next < plan.size() && plan[next].first < t + 1e-12) {
      Outcome o = sim.advance(st, plan[next].first);
      ASSERT_TRUE(o.ok()) << describe(r.b.task, o);
      // Same-time commands form one happening (the sequential reading).
      std::vector<Snap> snaps;
      const double when = plan[next].first;
      while (next < plan.size() && plan[next].first == when) snaps.push_back(Snap::action(plan[next++].second));
      o = sim.apply_happening(st, snaps);
      ASSERT_TRUE(o.ok()) << describe(r.b.task, o);
    }
    Outcome o = sim.advance(st, t);
    ASSERT_TRUE(o.ok()) << describe(r.b.task, o);
  }
  const EventLog::Entry* md = log.first(r.max_distance);
  const EventLog::Entry* ar = log.first(r.arrest);
  const EventLog::Entry* rs = log.first(r.restart);
  ASSERT_TRUE(md && ar && rs);
  std::printf("[rover %s step %g %s] max-distance %.7f (%+.1e) arrest %.7f (%+.1e) "
              "restart %.7f (%+.1e) d %.7f (%+.1e) charge %.7f (%+.1e) cost %.7f (%+.1e)\n",
              ordering == Ordering::VAL ? "val" : "sequential", step, to_string(kind),
              md->time, md->time - want.max_distance, ar->time, ar->time - want.arrest,
              rs->time, rs->time - want.restart, rs->state.values[r.d.index()],
              rs->state.values[r.d.index()] - want.d, rs->state.values[r.charge.index()],
              rs->state.values[r.charge.index()] - want.charge, rs->state.values[r.cost.index()],
              rs->state.values[r.cost.index()] - want.cost);
  EXPECT_NEAR(md->time, want.max_distance, 1e-4);
  EXPECT_NEAR(ar->time, want.arrest, 1e-4);
  EXPECT_NEAR(rs->time, want.restart, 1e-4);
  EXPECT_NEAR(rs->state.values[r.d.index()], want.d, 1e-3);
  EXPECT_NEAR(rs->state.values[r.charge.index()], want.charge, 1e-3);
  EXPECT_NEAR(rs->state.values[r.cost.index()], want.cost, 1e-3);
}

TEST(RoverVector, ValReadingInContinuousTime) {
  Rover r;
  const std::vector<std::pair<double, ActionId>> plan = {
      {0.0, r.start_engine}, {0.001, r.accelerate}, {1.001, r.accelerate},
      {3.001, r.decelerate}, {4.001, r.decelerate}};
  const Expected want{16.445444, 19.909546, 25.909546, 150.784610, 17962.980753, 908.212957};
  for (double step : {1.0, 0.1}) check(Ordering::VAL, plan, r, want, step, IntegratorKind::AUTO);
}

TEST(RoverVector, SequentialReadingOnWholeSeconds) {
  Rover r;
  const std::vector<std::pair<double, ActionId>> plan = {
      {0.0, r.start_engine}, {0.0, r.accelerate}, {1.0, r.accelerate},
      {3.0, r.decelerate}, {4.0, r.decelerate}};
  const Expected want{16.444444, 19.908546, 25.908546, 150.784610, 17962.981646, 908.182590};
  for (double step : {1.0, 0.1}) {
    check(Ordering::SEQUENTIAL, plan, r, want, step, IntegratorKind::AUTO);
  }
}

TEST(RoverVector, ValReadingWithNumericalIntegrators) {
  // Dormand-Prince / RK4 on every fluent (clock included) also reproduce the
  // VAL reading. (The whole-second sequential reading needs the clock exact:
  // a numerical clock reaches 1 a rounding error late, after the decision
  // instant, and the tick misses it; AUTO integrates polynomial fluents exactly.)
  Rover r;
  const std::vector<std::pair<double, ActionId>> plan = {
      {0.0, r.start_engine}, {0.001, r.accelerate}, {1.001, r.accelerate},
      {3.001, r.decelerate}, {4.001, r.decelerate}};
  const Expected want{16.445444, 19.909546, 25.909546, 150.784610, 17962.980753, 908.212957};
  check(Ordering::VAL, plan, r, want, 1.0, IntegratorKind::DORMAND_PRINCE);
  check(Ordering::VAL, plan, r, want, 1.0, IntegratorKind::RK4);
}

TEST(RoverVector, SequentialPlanFailsUnderValReading) {
  // The whole-second plan relies on the control tick before the command at
  // t = 1; VAL applies the command first (MODEL.md, notes).
  Rover r;
  SimOptions opt;
  opt.ordering = Ordering::VAL;
  opt.check_mutex = false;
  Simulator sim(r.b.task, opt);
  State st = sim.initial_state();
  ASSERT_TRUE(sim.start(st).ok());
  const Snap first[] = {Snap::action(r.start_engine)};
  ASSERT_TRUE(sim.apply_happening(st, first).ok());
  ASSERT_TRUE(sim.advance(st, 0.5).ok());
  const Snap acc[] = {Snap::action(r.accelerate)};
  ASSERT_TRUE(sim.apply_happening(st, acc).ok());
  ASSERT_TRUE(sim.advance(st, 1.0).ok());
  Outcome o = sim.apply_happening(st, acc);
  EXPECT_EQ(o.violation, Violation::PRECONDITION);
  EXPECT_EQ(o.atom, r.ready);
}

}  // namespace
}  // namespace pddl::core
