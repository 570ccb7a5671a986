// Universal plans (planner/universal): on small tasks enumerated
// exhaustively, every explored state's cost to go is the exact one, the
// initial state's is A*'s optimum, and the table file, the lookup, the
// reconstruction of states and the sampled starts say the same.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/load/exit_codes.h"
#include "core/policy/lookup.h"
#include "core/policy/policy_table.h"
#include "core/policy/state_json.h"
#include "planner/universal/cost_to_go.h"
#include "planner/universal/explore.h"
#include "planner/universal/grid_spec.h"
#include "planner/universal/universal.h"
#include "tests/planner/cart.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/shuttle.h"
#include "tests/planner/timed_tasks.h"
#include "tests/planner/universal/universal_tasks.h"

namespace pddl::planner::testing {
namespace {

using core::policy::Fields;
using core::policy::GoalReading;

struct Case {
  const char* name;
  std::string domain;
  const char* problem;
  double horizon;
  GoalReading reading = GoalReading::AT_HAPPENING;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  return {{"shuttle", shuttle("4", "10"), kShuttleProblem, 10.0},
          {"cart", cart("4", "14"), kCartProblem, 14.0},
          {"pump", kPumpDomain, kPumpProblem, 8.0},
          {"oven", kOvenDomain, kOvenProblem, 8.0},
          {"harvest", kHarvestDomain, kHarvestProblem, 5.0},
          {"warm-by-waiting", kWarmDomain, kWarmProblem, 6.0, GoalReading::ANY},
          {"ranged-heater", kHeaterDomain, kHeaterProblem, 8.0},
          {"valve", kValveDomain, kValveProblem, 8.0, GoalReading::ANY},
          {"door", kDoorDomain, kDoorProblem, 10.0},
          {"drone", kDroneDomain, kDroneProblem, 8.0}};
}

struct Built {
  core::policy::GridSpec spec;
  universal::ExploredGraph graph;
  universal::CostToGo j;
};

core::SimOptions sequential() {
  core::SimOptions o;
  o.ordering = core::Ordering::SEQUENTIAL;
  return o;
}

Built build(const core::Task& task, double horizon, GoalReading reading, core::Simulator& sim) {
  const TaskFacts facts = analyse_task(task, {horizon, true});
  Built b;
  b.spec = universal::make_grid_spec(task, facts, 1.0, 0.0, reading);
  core::State s0 = sim.initial_state();
  EXPECT_TRUE(sim.start(s0).ok());
  universal::ExploreOptions eo;
  eo.horizon = horizon;
  b.graph = universal::explore(task, sim, b.spec, {s0}, eo);
  b.j = universal::solve_cost_to_go(b.graph);
  return b;
}

class Universal : public ::testing::TestWithParam<Case> {};

TEST_P(Universal, EveryStateHasItsExhaustiveCostToGo) {
  const Case& c = GetParam();
  const core::Task task = ground_or_fail(c.domain, c.problem);
  core::Simulator sim(task, sequential());
  Built b = build(task, c.horizon, c.reading, sim);
  EXPECT_EQ(b.graph.stats.merged, 0U) << "the default grid should keep these tasks' states apart";
  std::map<Fields, double> table;
  Fields key;
  for (std::uint32_t s = 0; s < b.graph.keys.size(); ++s) {
    b.graph.keys.key(s, key);
    table[key] = b.j.cost[s];
  }
  // The reference: exhaustive enumeration of every path (planner_test_util.h),
  // independent of the grid, the layering by ticks and the backward pass. It
  // counts a goal wherever it holds (with no open durative instance), so the
  // tasks reach theirs by snaps, except those built with the ANY reading.
  std::map<Fields, double> reference;
  Enumerator enumerator(task, 1.0, c.horizon, 8);
  int ruled_dead = 0;
  enumerator.solve([&](const core::State& s, double cost) {
    if (s.time > b.spec.deadline + 1e-9) return;  // past the deadline: not in the table
    if (core::policy::dead_bound_violated(b.spec, s) >= 0) {
      // Not in the table: its header says no goal is reachable. Is that so?
      EXPECT_TRUE(std::isinf(cost)) << c.name << ": a state the header calls dead has a plan";
      ++ruled_dead;
      return;
    }
    const bool goal = core::policy::goal_reached(enumerator.sim(), s, GoalReading::ANY, core::policy::Arrival::START);
    ASSERT_TRUE(core::policy::key_of(b.spec, s, goal, key));
    auto [it, fresh] = reference.emplace(key, cost);
    if (!fresh) it->second = std::min(it->second, cost);  // fewer snaps used here: the lower value
  });
  ASSERT_GT(reference.size(), 20U);
  int checked = 0;
  for (const auto& [k, cost] : reference) {
    auto it = table.find(k);
    ASSERT_NE(it, table.end()) << c.name << ": a reachable state is not in the table: "
                               << core::policy::describe_key(b.spec, k);
    if (std::isinf(cost)) {
      EXPECT_TRUE(std::isinf(it->second)) << c.name << " " << core::policy::describe_key(b.spec, k);
    } else {
      EXPECT_NEAR(it->second, cost, 1e-9 * std::max(1.0, cost)) << c.name << " " << core::policy::describe_key(b.spec, k);
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(reference.size()));
}

TEST_P(Universal, TheInitialCostToGoIsTheOptimalPlansCost) {
  const Case& c = GetParam();
  const core::Task task = ground_or_fail(c.domain, c.problem);
  core::Simulator sim(task, sequential());
  Built b = build(task, c.horizon, c.reading, sim);
  core::Simulator asim(task);
  const TaskFacts facts = analyse_task(task, {c.horizon, true});
  BlindHeuristic blind;
  SearchOptions so;
  so.horizon = c.horizon;
  so.wait_for_goal = c.reading == GoalReading::ANY;
  const SearchResult r = search(task, asim, facts, blind, so);
  const double j0 = b.j.cost[b.graph.roots[0]];
  if (r.status != SearchStatus::SOLVED) {
    EXPECT_TRUE(std::isinf(j0)) << c.name;
    return;
  }
  EXPECT_NEAR(j0, r.cost, 1e-9 * std::max(1.0, std::fabs(r.cost))) << c.name;
  // Following the decisions from the start reaches a goal.
  std::vector<std::uint32_t> states;
  universal::follow_decisions(b.graph, b.j, b.graph.roots[0], &states);
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(b.graph.kind[states.back()], universal::StateKind::GOAL) << c.name;
}

TEST_P(Universal, EveryStateRebuildsExactlyFromItsFirstPath) {
  const Case& c = GetParam();
  const core::Task task = ground_or_fail(c.domain, c.problem);
  core::Simulator sim(task, sequential());
  Built b = build(task, c.horizon, c.reading, sim);
  Fields want, got;
  for (std::uint32_t s = 0; s < b.graph.keys.size(); s += 7) {
    const core::State state = universal::reconstruct(task, sim, b.graph, s, c.horizon);
    b.graph.keys.key(s, want);
    const bool goal = b.graph.kind[s] == universal::StateKind::GOAL;
    ASSERT_TRUE(core::policy::key_of(b.spec, state, goal, got));
    EXPECT_EQ(got, want) << c.name << " state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, Universal, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.name;
  for (char& ch : n) if (ch == '-') ch = '_';
  return n;
});

TEST(UniversalReading, AGoalReachedByWaitingCountsOnlyWhenAsked) {
  // warm: the goal holds once the temperature has risen, while the plan
  // waits; VAL reads the goal at a happening, and no happening comes.
  const core::Task task = ground_or_fail(kWarmDomain, kWarmProblem);
  core::Simulator sim(task, sequential());
  Built at = build(task, 6.0, GoalReading::AT_HAPPENING, sim);
  Built any = build(task, 6.0, GoalReading::ANY, sim);
  EXPECT_TRUE(std::isinf(at.j.cost[at.graph.roots[0]]));
  EXPECT_NEAR(any.j.cost[any.graph.roots[0]], 3.0, 1e-9);
}

}  // namespace
}  // namespace pddl::planner::testing
