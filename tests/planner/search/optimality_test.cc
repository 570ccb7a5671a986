// A* finds the cheapest plan of the discretised model, for each kind of
// metric: total-time, total-cost and a process-accumulated fluent. The
// reference optimum is computed in the test by exhaustive enumeration.
#include <gtest/gtest.h>

#include "tests/planner/planner_test_util.h"
#include "tests/planner/small_tasks.h"

namespace pddl::planner::testing {
namespace {

std::string describe_state(const core::Task& task, const core::State& s) {
  std::string out;
  for (std::size_t a = 0; a < s.atoms.size(); ++a)
    if (s.atoms[a]) out += task.atom_names[a] + " ";
  for (std::size_t x = 0; x < s.values.size(); ++x)
    out += task.numvar_names[x] + "=" + std::to_string(s.values[x]) + " ";
  return out;
}

class Optimality : public ::testing::TestWithParam<Case> {};

TEST_P(Optimality, AStarMatchesExhaustiveEnumeration) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  Enumerator reference(task, 1.0, c.horizon, 3);
  double optimum = reference.solve();
  ASSERT_TRUE(std::isfinite(optimum)) << "the test task should be solvable";
  for (const char* h : {"blind", "trr", "progress"}) {
    for (bool dominance : {true, false}) {
      SearchResult r = astar(task, h, 1.0, c.horizon, dominance);
      ASSERT_EQ(r.status, SearchStatus::SOLVED) << h;
      EXPECT_TRUE(r.optimal);
      EXPECT_NEAR(r.cost, optimum, 1e-6) << c.name << " with " << h
                                         << (dominance ? "" : " without dominance");
    }
  }
}

TEST_P(Optimality, HashCompactionFindsTheSameOptimumAndReportsItsRisk) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (bool dominance : {true, false}) {
    SearchResult full = astar(task, "progress", 1.0, c.horizon, dominance, false);
    SearchResult compact = astar(task, "progress", 1.0, c.horizon, dominance, true);
    ASSERT_EQ(compact.status, SearchStatus::SOLVED);
    EXPECT_NEAR(compact.cost, optimum, 1e-6) << c.name;
    // Same search, state for state: only the storage differs.
    EXPECT_EQ(compact.stats.expanded, full.stats.expanded) << c.name;
    EXPECT_EQ(compact.plan.size(), full.plan.size()) << c.name;
    EXPECT_GT(compact.stats.omission_probability, 0.0);
    EXPECT_LT(compact.stats.omission_probability, 1e-12);
    EXPECT_EQ(full.stats.omission_probability, 0.0);
  }
}

TEST_P(Optimality, AdmissibleHeuristicsNeverOverestimate) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  HeuristicOptions ho{1.0, c.horizon, true};
  for (const char* name : {"trr", "progress"}) {
    const TaskFacts facts = analyse_task(task, {ho.horizon, true});
    auto h = make_heuristic(name, task, facts, ho);
    Enumerator reference(task, 1.0, c.horizon, 3);
    int checked = 0;
    reference.solve([&](const core::State& s, double cost_to_go) {
      if (!std::isfinite(cost_to_go)) return;
      ++checked;
      EXPECT_LE(h->estimate(s), cost_to_go + 1e-9) << name << " at t=" << s.time << " in " << describe_state(task, s);
    });
    EXPECT_GT(checked, 10);
  }
}

INSTANTIATE_TEST_SUITE_P(Metrics, Optimality, small_tasks(), case_name);

TEST(Optimality, KnownOptimaOfTheSmallTasks) {
  // Worked out by hand, so that the enumerator itself is checked too.
  EXPECT_NEAR(Enumerator(ground_or_fail(kTankDomain, kTankProblem), 1, 12, 3).solve(), 5.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kDeliverDomain, kDeliverProblem), 1, 10, 3).solve(), 2.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kDeliverDomain, kDeliverProblem), 1, 4, 3).solve(), 10.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kDriveDomain, kDriveProblem), 1, 12, 3).solve(), 12.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kGearsDomain, kGearsProblem), 1, 12, 3).solve(), 12.0, 1e-9);
  // Heat 4 s (temp 8), then seal; the goal by waiting: 5 s; the door: go at 7, cost 1.
  EXPECT_NEAR(Enumerator(ground_or_fail(kHeaterDomain, kHeaterProblem), 1, 12, 3).solve(), 4.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kValveDomain, kValveProblem), 1, 12, 3).solve(), 5.0, 1e-9);
  EXPECT_NEAR(Enumerator(ground_or_fail(kDoorDomain, kDoorProblem), 1, 12, 3).solve(), 1.0, 1e-9);
  // The car: 2 s at +1 and 2 s at -1 cover 4 m; it stops at 4 s.
  EXPECT_NEAR(Enumerator(ground_or_fail(kCarDomain, kCarProblem), 1, 10, 3).solve(), 4.0, 1e-9);
}

TEST(TimeRelaxation, IsInformativeOnTotalTime) {
  // The tank needs at least 5 s (level 9 at rate 2): the estimate sees time
  // that must pass, where blind search sees nothing.
  core::Task task = ground_or_fail(kTankDomain, kTankProblem);
  HeuristicOptions ho{1.0, 12.0, true};
  const TaskFacts facts = analyse_task(task, {ho.horizon, true});
  auto h = make_heuristic("trr", task, facts, ho);
  core::Simulator sim(task);
  core::State s0 = sim.initial_state();
  ASSERT_TRUE(sim.start(s0).ok());
  EXPECT_GE(h->estimate(s0), 4.0);
  EXPECT_LE(h->estimate(s0), 5.0);
}

TEST(ProgressBound, IsTightWhenCruisingIsOptimal) {
  // Energy per metre is 2 crawling and 10/3 racing: the 6 m still to go cost
  // at least 12, which is exactly the optimum (crawl all the way).
  core::Task task = ground_or_fail(kGearsDomain, kGearsProblem);
  HeuristicOptions ho{1.0, 12.0, true};
  const TaskFacts facts = analyse_task(task, {ho.horizon, true});
  auto h = make_heuristic("trr", task, facts, ho);
  core::Simulator sim(task);
  core::State s0 = sim.initial_state();
  ASSERT_TRUE(sim.start(s0).ok());
  EXPECT_NEAR(h->estimate(s0), 12.0, 0.5);
  EXPECT_LE(h->estimate(s0), 12.0 + 1e-9);
}

TEST(Search, IsDeterministic) {
  // The same inputs give the same plan and the same statistics.
  core::Task task = ground_or_fail(kDriveDomain, kDriveProblem);
  SearchResult a = astar(task, "trr", 1.0, 12.0);
  SearchResult b = astar(task, "trr", 1.0, 12.0);
  ASSERT_EQ(a.status, SearchStatus::SOLVED);
  EXPECT_EQ(a.stats.expanded, b.stats.expanded);
  EXPECT_EQ(a.stats.generated, b.stats.generated);
  EXPECT_EQ(a.stats.stored_states, b.stats.stored_states);
  ASSERT_EQ(a.plan.size(), b.plan.size());
  for (std::size_t i = 0; i < a.plan.size(); ++i) {
    EXPECT_EQ(a.plan[i].time, b.plan[i].time);
    EXPECT_EQ(a.plan[i].snap, b.plan[i].snap);
  }
}

TEST(Search, InformedHeuristicsExpandFewerStates) {
  core::Task task = ground_or_fail(kGearsDomain, kGearsProblem);
  SearchResult blind = astar(task, "blind", 1.0, 12.0);
  SearchResult informed = astar(task, "trr", 1.0, 12.0);
  EXPECT_NEAR(blind.cost, informed.cost, 1e-9);
  EXPECT_LT(informed.stats.expanded, blind.stats.expanded);
}

TEST(Optimality, NoPlanWithinTheHorizonIsUnsolvable) {
  core::Task task = ground_or_fail(kTankDomain, kTankProblem);
  SearchResult r = astar(task, "blind", 1.0, 4.0);  // level 8 at best by t = 4
  EXPECT_EQ(r.status, SearchStatus::UNSOLVABLE);
  r = astar(task, "trr", 1.0, 4.0);
  EXPECT_EQ(r.status, SearchStatus::UNSOLVABLE);
}

}  // namespace
}  // namespace pddl::planner::testing
