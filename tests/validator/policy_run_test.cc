// A universal plan run as a controller in the validator's continuous-time
// simulation (validator/policy_run.h), on the cart of tests/planner/cart.h:
// its speed commands need a token that a clock event gives at each whole
// second, so the controller must act just after the events of its instant.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/policy/lookup.h"
#include "core/policy/policy_table.h"
#include "core/policy/state_json.h"
#include "planner/universal/cost_to_go.h"
#include "planner/universal/explore.h"
#include "planner/universal/grid_spec.h"
#include "planner/universal/samples.h"
#include "planner/universal/table_build.h"
#include "tests/planner/cart.h"
#include "tests/planner/planner_test_util.h"
#include "validator/policy_run.h"

namespace pddl::validator {
namespace {

struct CartTable {
  core::Task task;
  core::policy::PolicyTable table;
  std::string samples_path;
};

// The cart's table, and 60 starts drawn from its own states.
CartTable build_cart() {
  CartTable c{planner::testing::ground_or_fail(planner::testing::cart("4", "14"), planner::testing::kCartProblem), {}, ""};
  core::SimOptions so;
  so.ordering = core::Ordering::SEQUENTIAL;
  core::Simulator sim(c.task, so);
  const planner::TaskFacts facts = planner::analyse_task(c.task, {14.0, true});
  const core::policy::GridSpec spec =
      planner::universal::make_grid_spec(c.task, facts, 1.0, 0.0, core::policy::GoalReading::AT_HAPPENING);
  core::State s0 = sim.initial_state();
  EXPECT_TRUE(sim.start(s0).ok());
  planner::universal::ExploreOptions eo;
  eo.horizon = 14.0;
  planner::universal::ExploredGraph g = planner::universal::explore(c.task, sim, spec, {s0}, eo);
  const planner::universal::CostToGo j = planner::universal::solve_cost_to_go(g);
  planner::universal::SampleOptions samples;
  c.samples_path = (std::filesystem::temp_directory_path() / ("pddl_cart_samples_" + std::to_string(::getpid()))).string();
  samples.out = c.samples_path;
  samples.count = 60;
  samples.ranges = "x+s=-1:1,v=-1:1";
  std::ostringstream err;
  EXPECT_GT(planner::universal::write_samples(c.task, sim, g, j, samples, 14.0, err), 30U) << err.str();
  c.table = planner::universal::make_table(c.task, g, j, "{}");
  return c;
}

const CartTable& cart_table() {
  static const CartTable c = build_cart();
  return c;
}

ClosedLoopOptions options() {
  ClosedLoopOptions o;
  o.sim.ordering = core::Ordering::VAL;
  o.sim.scan_step = 0.01;  // the validator's default
  return o;
}

TEST(ClosedLoop, FromTheInitialStateReachesTheGoalAtTheTablesCost) {
  const CartTable& c = cart_table();
  const core::policy::PolicyLookup lookup(c.table, c.task);
  ClosedLoop loop(c.task, lookup, options());
  const ClosedLoopRun r = loop.run({}, 0.0);
  ASSERT_TRUE(r.start_in_table);
  EXPECT_EQ(r.outcome, RunOutcome::GOAL) << r.message;
  EXPECT_NEAR(r.cost, r.table_cost, 1e-9 * r.table_cost);
  EXPECT_TRUE(r.agrees(1e-9));
  EXPECT_GT(r.decisions, 8U);
}

TEST(ClosedLoop, ActsJustAfterTheEventsOfItsInstant) {
  // In VAL's reading a plan step at t = 1 comes before the clock event at
  // t = 1, so `faster` would find no token there; the controller lets the
  // event happen first (settle), as the planner's model did.
  const CartTable& c = cart_table();
  core::SimOptions so = options().sim;
  core::Simulator sim(c.task, so);
  core::State s = sim.initial_state();
  ASSERT_TRUE(sim.start(s).ok());
  const core::policy::PolicyLookup lookup(c.table, c.task);
  for (const char* name : {"go", "faster"}) {
    std::int32_t a = 0;
    while (c.task.actions[static_cast<std::size_t>(a)].name != name) ++a;
    const core::Snap snap = core::Snap::action(core::ActionId(a));
    ASSERT_TRUE(sim.apply_happening(s, std::span<const core::Snap>(&snap, 1)).ok()) << name;
  }
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  std::int32_t slower = 0;
  while (c.task.actions[static_cast<std::size_t>(slower)].name != "slower") ++slower;
  EXPECT_FALSE(sim.applicable(s, core::Snap::action(core::ActionId(slower)))) << "the token is still pending";
  ASSERT_TRUE(sim.settle(s).ok());
  EXPECT_TRUE(sim.applicable(s, core::Snap::action(core::ActionId(slower))));
  // ... and the table, which knows the event fired, holds this state.
  EXPECT_TRUE(lookup.look_up(s, false).found());
}

TEST(ClosedLoop, StartsDrawnFromTheTableReachTheGoalAtTheirCostToGo) {
  const CartTable& c = cart_table();
  const core::policy::PolicyLookup lookup(c.table, c.task);
  ClosedLoopOptions o = options();
  std::ifstream in(c.samples_path);
  core::Simulator sim(c.task);
  for (std::string line; std::getline(in, line);) {
    o.starts.push_back(core::policy::state_from_json(c.task, nlohmann::json::parse(line).at("state"), sim.initial_state()));
  }
  ClosedLoop loop(c.task, lookup, o);
  const std::vector<ClosedLoopRun> runs = loop.run_all();
  int live = 0, dead = 0;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const ClosedLoopRun& r = runs[i];
    ASSERT_TRUE(r.start_in_table) << r.start;
    EXPECT_TRUE(r.agrees(1e-9)) << r.start << ": " << to_string(r.outcome) << " " << r.message << " paid " << r.cost
                                << ", table " << r.table_cost;
    (std::isfinite(r.table_cost) ? live : dead) += 1;
  }
  EXPECT_GT(live, 10);
}

TEST(ClosedLoop, AStartOffTheGridIsOutsideTheTableNotGuessed) {
  const CartTable& c = cart_table();
  const core::policy::PolicyLookup lookup(c.table, c.task);
  ClosedLoopOptions o = options();
  o.perturb = core::policy::parse_perturbation(c.task, "x+s=+0.123");
  o.perturb_at = 3.0;
  ClosedLoop loop(c.task, lookup, o);
  const std::vector<ClosedLoopRun> runs = loop.run_all();
  ASSERT_EQ(runs.size(), 2U);
  EXPECT_FALSE(runs[1].start_in_table);
  EXPECT_EQ(runs[1].outcome, RunOutcome::OUTSIDE);
  EXPECT_NE(runs[1].message.find("outside the table"), std::string::npos);
  EXPECT_TRUE(runs[1].agrees(1e-9)) << "no claim, so nothing to disagree with";
}

TEST(ClosedLoop, ADeadStartEndsAtOnceWithTheTablesVerdict) {
  // 25 m back at t = 4 the cart cannot reach x >= 4 by t = 14 at 2 m/s: the
  // table's header says no goal is reachable, and the run stops there.
  const CartTable& c = cart_table();
  const core::policy::PolicyLookup lookup(c.table, c.task);
  ClosedLoopOptions o = options();
  o.perturb = core::policy::parse_perturbation(c.task, "x=-25");
  o.perturb_at = 4.0;
  ClosedLoop loop(c.task, lookup, o);
  const std::vector<ClosedLoopRun> runs = loop.run_all();
  ASSERT_EQ(runs.size(), 2U);
  ASSERT_TRUE(runs[1].start_in_table) << runs[1].message;
  EXPECT_TRUE(std::isinf(runs[1].table_cost));
  EXPECT_EQ(runs[1].outcome, RunOutcome::NO_PLAN);
  EXPECT_TRUE(runs[1].agrees(1e-9));
}

}  // namespace
}  // namespace pddl::validator
