// Property: the meaning of a task does not depend on how finely time is cut.
// Random small PDDL+ tasks (a few fluents, mode-gated processes with
// constant or linear rates, threshold events that switch modes and reset
// fluents) are simulated with decision step dt and dt/10, with the exact
// (Taylor) integrator and with Dormand-Prince and RK4; every run must fire
// the same events in the same order at the same times and end with the same
// fluent values, within the tolerances of core/task/tolerance.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/sim/simulator.h"
#include "tests/core/sim/sim_builders.h"

namespace pddl::core {
namespace {

using namespace testing;  // the builders

constexpr int kTasks = 300;
constexpr double kHorizon = 12.0;

struct Generated {
  TaskBuilder b;
  bool polynomial = true;  // every rate keeps trajectories polynomial
};

Generated generate(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  Generated g;
  const int n_fluents = 2 + pick(3);
  const int n_modes = 2 + pick(2);
  std::vector<NumVarId> x;
  for (int i = 0; i < n_fluents; ++i) x.push_back(g.b.fluent("x" + std::to_string(i), uniform(-1, 1)));
  std::vector<AtomId> mode;
  for (int m = 0; m < n_modes; ++m) mode.push_back(g.b.atom("mode" + std::to_string(m), m == 0));
  // Processes: one per mode plus one always on. A rate is a constant, or
  // linear in a lower-numbered fluent (a nilpotent system: polynomial), or
  // rarely linear in the fluent itself (exponential: the fallback path).
  for (int m = -1; m < n_modes; ++m) {
    std::vector<ContinuousEffect> rates;
    for (int i = 0; i < n_fluents; ++i) {
      const int kind = pick(6);
      if (kind <= 1) continue;
      if (kind <= 3 || i == 0) {
        rates.push_back(rate(x[i], num(uniform(-2, 2))));
      } else if (kind == 4) {
        rates.push_back(rate(x[i], add(mul(num(uniform(-1, 1)), var(x[pick(i)])), num(uniform(-1, 1)))));
      } else {
        rates.push_back(rate(x[i], mul(num(uniform(-0.3, 0.3)), var(x[i]))));
        g.polynomial = false;
      }
    }
    g.b.process("p" + std::to_string(m + 1), m < 0 ? truth() : atom(mode[m]), std::move(rates));
  }
  // Events: in mode a, when x_j crosses a threshold, go to mode b != a and
  // maybe reset a fluent.
  const int n_events = 2 + pick(3);
  for (int e = 0; e < n_events; ++e) {
    const int a = pick(n_modes);
    const int b_mode = (a + 1 + pick(n_modes - 1)) % n_modes;
    const int j = pick(n_fluents);
    const CmpOp op = pick(2) ? CmpOp::GE : CmpOp::LE;
    // Initially on the false side, so that most firings happen while time passes.
    const double start = g.b.task.initial_values[x[j].index()];
    const double threshold = op == CmpOp::GE ? start + uniform(0.1, 2.5) : start - uniform(0.1, 2.5);
    std::vector<NumericEffect> numeric;
    if (pick(2)) numeric.push_back(assign(x[pick(n_fluents)], num(uniform(-1, 1))));
    g.b.event("e" + std::to_string(e), all({atom(mode[a]), cmp(var(x[j]), op, num(threshold))}),
              {effects({mode[b_mode]}, {mode[a]}, std::move(numeric))});
  }
  return g;
}

struct Log : TraceSink {
  std::vector<std::pair<std::int32_t, double>> events;
  void on_happening(Subject s, std::int32_t i, double t, const State&) override {
    if (s == Subject::EVENT) events.push_back({i, t});
  }
};

struct Trajectory {
  Outcome outcome;
  std::vector<std::pair<std::int32_t, double>> events;
  std::vector<double> values;
};

Trajectory simulate(const Task& task, double dt, IntegratorKind kind,
                    double scan_step = tol::kScanStep, bool locate = true) {
  SimOptions opt;
  opt.integrator = kind;
  opt.scan_step = scan_step;
  opt.locate_crossings = locate;
  opt.integration.fixed_step = 1e-3;
  opt.check_initial_events = false;  // a random task may start on a threshold's far side
  Simulator sim(task, opt);
  Log log;
  sim.set_trace(&log);
  State s = sim.initial_state();
  Trajectory r;
  r.outcome = sim.start(s);
  const int ticks = static_cast<int>(std::lround(kHorizon / dt));
  for (int k = 1; k <= ticks && r.outcome.ok(); ++k) r.outcome = sim.advance(s, k * dt);
  r.events = log.events;
  r.values = s.values;
  return r;
}

// Agreement of two runs; returns a description of the first difference.
std::string compare(const Trajectory& a, const Trajectory& b, double time_tol, double value_tol) {
  if (a.outcome.violation != b.outcome.violation) {
    return std::string("outcome ") + to_string(a.outcome.violation) + " vs " +
           to_string(b.outcome.violation);
  }
  if (a.events.size() != b.events.size()) {
    return "event count " + std::to_string(a.events.size()) + " vs " + std::to_string(b.events.size());
  }
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    if (a.events[i].first != b.events[i].first) return "event order differs at #" + std::to_string(i);
    if (std::fabs(a.events[i].second - b.events[i].second) > time_tol) {
      return "event #" + std::to_string(i) + " time " + std::to_string(a.events[i].second) +
             " vs " + std::to_string(b.events[i].second);
    }
  }
  if (!a.outcome.ok()) return "";  // stopped at a violation: the values are not comparable
  for (std::size_t v = 0; v < a.values.size(); ++v) {
    const double scale = std::max(1.0, std::fabs(a.values[v]));
    if (std::fabs(a.values[v] - b.values[v]) > value_tol * scale) {
      return "x" + std::to_string(v) + " " + std::to_string(a.values[v]) + " vs " +
             std::to_string(b.values[v]);
    }
  }
  return "";
}

TEST(Property, StepSizeAndIntegratorDoNotChangeTheTrajectory) {
  const double dt = 1.0;
  int with_events = 0, polynomial = 0, violations = 0;
  std::size_t total_events = 0;
  double worst_time = 0.0;
  std::map<int, int> violation_kinds;
  for (std::uint32_t seed = 1; seed <= kTasks; ++seed) {
    Generated g = generate(seed);
    const Trajectory coarse = simulate(g.b.task, dt, IntegratorKind::AUTO);
    // A different scan grid too, so that the crossings are bracketed differently.
    const Trajectory fine = simulate(g.b.task, dt / 10, IntegratorKind::AUTO, 0.03);
    const Trajectory dp = simulate(g.b.task, dt / 10, IntegratorKind::DORMAND_PRINCE);
    const Trajectory rk4 = simulate(g.b.task, dt, IntegratorKind::RK4);
    // Exact runs differ only by crossing location; numerical ones also by
    // their integration error (rtol 1e-10, RK4 at 1e-3 s).
    // A crossing is located within kCrossingTime; a chain of events inherits
    // the shifts of the earlier ones, hence 10x.
    const double crossing = 10 * tol::kCrossingTime;
    EXPECT_EQ(compare(coarse, fine, crossing, 1e-8), "") << "seed " << seed << ", dt vs dt/10";
    EXPECT_EQ(compare(coarse, dp, 1e-7, tol::kPropertyValue), "") << "seed " << seed << ", exact vs DP";
    EXPECT_EQ(compare(coarse, rk4, 1e-7, tol::kPropertyValue), "") << "seed " << seed << ", exact vs RK4";
    with_events += coarse.events.empty() ? 0 : 1;
    total_events += coarse.events.size();
    polynomial += g.polynomial ? 1 : 0;
    violations += coarse.outcome.ok() ? 0 : 1;
    if (!coarse.outcome.ok()) ++violation_kinds[static_cast<int>(coarse.outcome.violation)];
    for (std::size_t i = 0; i < coarse.events.size() && i < fine.events.size(); ++i) {
      worst_time = std::max(worst_time, std::fabs(coarse.events[i].second - fine.events[i].second));
    }
  }
  std::printf("[property] %d tasks, %d polynomial, %d with events (%zu firings), %d stopped at a "
              "violation; worst event-time gap dt vs dt/10: %.2e s\n",
              kTasks, polynomial, with_events, total_events, violations, worst_time);
  for (auto [kind, count] : violation_kinds) {
    std::printf("[property]   %d x %s\n", count, to_string(static_cast<Violation>(kind)));
  }
  // The generator must actually exercise events, or the test proves nothing.
  EXPECT_GT(with_events, kTasks / 3);
}

}  // namespace
}  // namespace pddl::core

namespace pddl::core {
namespace {

// The property above can fail: firing events only at the ends of steps (the
// DiNo/ENHSP reading, locate_crossings = false) changes trajectories.
TEST(Property, EndOfStepEventsChangeTheTrajectory) {
  int differ = 0, with_events = 0;
  for (std::uint32_t seed = 1; seed <= kTasks; ++seed) {
    Generated g = generate(seed);
    const Trajectory located = simulate(g.b.task, 1.0, IntegratorKind::AUTO);
    // Only events located while time passes can move (cascades at t = 0 cannot).
    bool inside = false;
    for (const auto& e : located.events) inside |= e.second > 0.0 && std::fmod(e.second, 1.0) != 0.0;
    if (!inside) continue;
    ++with_events;
    const Trajectory late = simulate(g.b.task, 1.0, IntegratorKind::AUTO, 1.0, false);
    if (!compare(located, late, 4 * tol::kCrossingTime, tol::kPropertyValue).empty()) ++differ;
  }
  std::printf("[property] end-of-step events change %d of %d tasks with events inside steps\n",
              differ, with_events);
  EXPECT_GT(with_events, 10);
  EXPECT_EQ(differ, with_events);
}

}  // namespace
}  // namespace pddl::core
