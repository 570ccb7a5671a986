// The MODEL.md test vector on the real rover files: domains/rover-domain.pddl
// and problems/rover-problem.pddl, parsed, grounded (with the engine-power
// library) and simulated at a decision step of 1 s, in both readings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "core/load/load.h"
#include "core/sim/simulator.h"
#include "parser/diagnostics.h"

namespace pddl::core {
namespace {

template <class V>
std::int32_t find(const V& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<std::int32_t>(i);
  }
  return -1;
}

std::int32_t find_name(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<std::int32_t>(i);
  }
  return -1;
}

struct EventLog : TraceSink {
  std::vector<std::pair<std::int32_t, double>> fired;
  std::vector<State> states;
  void on_happening(Subject s, std::int32_t i, double t, const State& st) override {
    if (s != Subject::EVENT) return;
    fired.push_back({i, t});
    states.push_back(st);
  }
};

std::optional<Task> load_rover() {
  LoadOptions options;
  options.external_path.push_back(PDDL_DOMAINS_BUILD_DIR);
  DiagnosticSink sink;
  std::optional<Task> task = load_task(std::string(PDDL_SOURCE_DIR) + "/domains/rover-domain.pddl",
                                       std::string(PDDL_SOURCE_DIR) + "/problems/rover-problem.pddl",
                                       options, sink);
  if (!task) sink.print(std::cerr);
  return task;
}

struct Expected {
  double max_distance, arrest, restart, d, charge, cost;
};

void run(const Task& task, Ordering ordering,
         const std::vector<std::pair<double, std::string>>& plan, const Expected& want) {
  SimOptions opt;
  opt.ordering = ordering;
  Simulator sim(task, opt);
  EventLog log;
  sim.set_trace(&log);
  State s = sim.initial_state();
  Outcome o = sim.start(s);
  ASSERT_TRUE(o.ok()) << describe(task, o);
  std::size_t next = 0;
  for (int tick = 0; tick <= 27; ++tick) {  // decision step 1 s, ticks never accumulated
    const double t = tick * 1.0;
    while (next < plan.size() && plan[next].first <= t) {
      const double when = plan[next].first;
      o = sim.advance(s, when);
      ASSERT_TRUE(o.ok()) << describe(task, o);
      std::vector<Snap> snaps;
      while (next < plan.size() && plan[next].first == when) {
        const std::int32_t a = find(task.actions, plan[next++].second);
        ASSERT_GE(a, 0);
        snaps.push_back(Snap::action(ActionId(a)));
      }
      o = sim.apply_happening(s, snaps);
      ASSERT_TRUE(o.ok()) << describe(task, o);
    }
    o = sim.advance(s, t);
    ASSERT_TRUE(o.ok()) << describe(task, o);
  }
  auto first = [&](const char* name) -> std::size_t {
    const std::int32_t e = find(task.events, name);
    for (std::size_t i = 0; i < log.fired.size(); ++i) {
      if (log.fired[i].first == e) return i;
    }
    return log.fired.size();
  };
  const std::size_t md = first("max-distance"), ar = first("arrest"), rs = first("restart");
  ASSERT_LT(md, log.fired.size());
  ASSERT_LT(ar, log.fired.size());
  ASSERT_LT(rs, log.fired.size());
  const State& at_restart = log.states[rs];
  const std::int32_t d = find_name(task.numvar_names, "d");
  const std::int32_t charge = find_name(task.numvar_names, "charge");
  const std::int32_t cost = find_name(task.numvar_names, "cost");
  ASSERT_TRUE(d >= 0 && charge >= 0 && cost >= 0);
  std::printf("[rover pddl %s] max-distance %.7f arrest %.7f restart %.7f d %.7f charge %.7f "
              "cost %.7f\n", ordering == Ordering::VAL ? "val" : "sequential", log.fired[md].second,
              log.fired[ar].second, log.fired[rs].second, at_restart.values[d],
              at_restart.values[charge], at_restart.values[cost]);
  EXPECT_NEAR(log.fired[md].second, want.max_distance, 1e-4);
  EXPECT_NEAR(log.fired[ar].second, want.arrest, 1e-4);
  EXPECT_NEAR(log.fired[rs].second, want.restart, 1e-4);
  EXPECT_NEAR(at_restart.values[d], want.d, 1e-3);
  EXPECT_NEAR(at_restart.values[charge], want.charge, 1e-3);
  EXPECT_NEAR(at_restart.values[cost], want.cost, 1e-3);
}

TEST(RoverPddl, ValReadingReproducesModelVector) {
  std::optional<Task> task = load_rover();
  ASSERT_TRUE(task);
  run(*task, Ordering::VAL,
      {{0.0, "start-engine"}, {0.001, "accelerate"}, {1.001, "accelerate"},
       {3.001, "decelerate"}, {4.001, "decelerate"}},
      {16.445444, 19.909546, 25.909546, 150.784610, 17962.980753, 908.212957});
}

TEST(RoverPddl, SequentialReadingReproducesModelVector) {
  std::optional<Task> task = load_rover();
  ASSERT_TRUE(task);
  run(*task, Ordering::SEQUENTIAL,
      {{0.0, "start-engine"}, {0.0, "accelerate"}, {1.0, "accelerate"},
       {3.0, "decelerate"}, {4.0, "decelerate"}},
      {16.444444, 19.908546, 25.908546, 150.784610, 17962.981646, 908.182590});
}

}  // namespace
}  // namespace pddl::core
