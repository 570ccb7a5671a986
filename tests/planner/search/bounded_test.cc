// Bounded-suboptimal search (--bound W, best_first.h) on the small tasks,
// against the optimum found by exhaustive enumeration: the plan costs at
// most (1 + W) times the optimum, the proven lower bound is at most the
// optimum, and the reported gap is within W; the anytime reading goes on
// to the optimum and says so.
#include <gtest/gtest.h>

#include "tests/planner/planner_test_util.h"
#include "tests/planner/small_tasks.h"

namespace pddl::planner::testing {
namespace {

// threads 2: the plan finder and the prover (bounded_pair.h). quiet_pops:
// how soon weighted A* counts as quiet (weight_schedule.h).
SearchResult bounded(const core::Task& task, const std::string& heuristic, double horizon, double w,
                     SearchMode mode, double greedy_after = 1.0, int threads = 1,
                     std::uint64_t quiet_pops = SearchOptions{}.quiet_pops) {
  core::Simulator sim(task);
  const TaskFacts facts = analyse_task(task, {horizon, true});
  const HeuristicOptions ho{1.0, horizon, true};
  auto h = make_heuristic(heuristic, task, facts, ho);
  SearchOptions so;
  so.horizon = horizon;
  so.bound = w;
  so.mode = mode;
  so.greedy_after = greedy_after;
  so.threads = threads;
  so.quiet_pops = quiet_pops;
  so.make_heuristic = [&] { return make_heuristic(heuristic, task, facts, ho); };
  return search(task, sim, facts, *h, so);
}

class Bounded : public ::testing::TestWithParam<Case> {};

TEST_P(Bounded, CostIsWithinTheBoundAndTheLowerBoundBelowTheOptimum) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  ASSERT_TRUE(std::isfinite(optimum));
  for (const char* h : {"blind", "trr", "progress"}) {
    for (double w : {0.0, 0.1, 0.5, 3.0}) {
      SearchResult r = bounded(task, h, c.horizon, w, SearchMode::OPTIMAL);
      const std::string what = std::string(c.name) + " with " + h + ", w " + std::to_string(w);
      ASSERT_EQ(r.status, SearchStatus::SOLVED) << what;
      EXPECT_GE(r.cost, optimum - 1e-6) << what;
      EXPECT_LE(r.cost, (1 + w) * optimum + 1e-6) << what;
      ASSERT_TRUE(std::isfinite(r.lower_bound)) << what;
      EXPECT_LE(r.lower_bound, optimum + 1e-6) << what;
      // The proven gap: the search stopped only once it held.
      EXPECT_LE(r.cost, (1 + w) * r.lower_bound + 1e-6) << what;
      EXPECT_EQ(r.optimal, r.cost <= r.lower_bound + 1e-9) << what;
      if (w == 0.0) {
        EXPECT_TRUE(r.optimal) << what;
        EXPECT_NEAR(r.cost, optimum, 1e-6) << what;
      }
    }
  }
}

TEST_P(Bounded, AnytimeGoesOnToTheProvenOptimum) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (double w : {0.5, 3.0}) {
    SearchResult r = bounded(task, "progress", c.horizon, w, SearchMode::ANYTIME);
    ASSERT_EQ(r.status, SearchStatus::SOLVED) << c.name;
    EXPECT_TRUE(r.optimal) << c.name;
    EXPECT_NEAR(r.cost, optimum, 1e-6) << c.name;
    EXPECT_NEAR(r.lower_bound, optimum, 1e-6) << c.name;
    EXPECT_GE(r.stats.plans_found, 1) << c.name;
    EXPECT_GE(r.stats.first_plan_cost, r.cost - 1e-9) << c.name;
  }
}

TEST_P(Bounded, AGreedyFirstPlanKeepsTheBound) {
  // greedy_after 0: greedy best-first search gives the first plan at once
  // (anytime.h), and the bounded search must still prove its gap or beat it.
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (double w : {0.0, 0.2}) {
    SearchResult r = bounded(task, "progress", c.horizon, w, SearchMode::OPTIMAL, 0.0);
    ASSERT_EQ(r.status, SearchStatus::SOLVED) << c.name;
    EXPECT_GE(r.stats.plans_found, 1) << c.name;
    EXPECT_LE(r.cost, (1 + w) * optimum + 1e-6) << c.name;
    ASSERT_TRUE(std::isfinite(r.lower_bound)) << c.name;
    EXPECT_LE(r.lower_bound, optimum + 1e-6) << c.name;
    EXPECT_LE(r.cost, (1 + w) * r.lower_bound + 1e-6) << c.name;
    if (w == 0.0) {
      EXPECT_NEAR(r.cost, optimum, 1e-6) << c.name;
    }
  }
}

TEST_P(Bounded, AQuietWeightedSearchStillEndsAtTheProvenOptimum) {
  // quiet_pops 1: weighted A* goes quiet, its weight falls and the proof's
  // share grows as early as the schedule allows; the answer must not change.
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (const char* h : {"blind", "progress"}) {
    SearchResult r = bounded(task, h, c.horizon, 0.5, SearchMode::ANYTIME, 0.0, 1, 1);
    ASSERT_EQ(r.status, SearchStatus::SOLVED) << c.name << " with " << h;
    EXPECT_TRUE(r.optimal) << c.name << " with " << h;
    EXPECT_NEAR(r.cost, optimum, 1e-6) << c.name << " with " << h;
    SearchResult stop = bounded(task, h, c.horizon, 0.1, SearchMode::OPTIMAL, 0.0, 1, 1);
    ASSERT_EQ(stop.status, SearchStatus::SOLVED) << c.name << " with " << h;
    EXPECT_LE(stop.lower_bound, optimum + 1e-6) << c.name << " with " << h;
    EXPECT_LE(stop.cost, 1.1 * stop.lower_bound + 1e-6) << c.name << " with " << h;
  }
}

TEST_P(Bounded, TwoThreadsKeepTheBoundAndProveTheOptimum) {
  // The finder and the prover (bounded_pair.h): the prover's bound is at
  // most the optimum, the stop test holds for it, and the anytime reading
  // ends at the optimum, proven by one thread or the other.
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (const char* h : {"blind", "progress"}) {
    for (double w : {0.0, 0.1, 3.0}) {
      const std::string what = std::string(c.name) + " with " + h + ", w " + std::to_string(w);
      for (double greedy_after : {0.0, 1.0}) {
        SearchResult r = bounded(task, h, c.horizon, w, SearchMode::OPTIMAL, greedy_after, 2);
        ASSERT_EQ(r.status, SearchStatus::SOLVED) << what;
        EXPECT_EQ(r.stats.threads, 2) << what;
        EXPECT_LE(r.cost, (1 + w) * optimum + 1e-6) << what;
        ASSERT_TRUE(std::isfinite(r.lower_bound)) << what;
        EXPECT_LE(r.lower_bound, optimum + 1e-6) << what;
        EXPECT_LE(r.cost, (1 + w) * r.lower_bound + 1e-6) << what;
        EXPECT_EQ(r.optimal, r.cost <= r.lower_bound + 1e-9) << what;
      }
      SearchResult any = bounded(task, h, c.horizon, w, SearchMode::ANYTIME, 0.0, 2);
      ASSERT_EQ(any.status, SearchStatus::SOLVED) << what;
      EXPECT_TRUE(any.optimal) << what;
      EXPECT_NEAR(any.cost, optimum, 1e-6) << what;
      EXPECT_NEAR(any.lower_bound, optimum, 1e-6) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, Bounded, small_tasks(), case_name);

TEST(Bounded, AWeightFindsAWorsePlanFirstAndProvesItsGap) {
  // The delivery: flying (10) is found at once when h is inflated enough,
  // driving (2) is the optimum. Either way the bound must hold.
  core::Task task = ground_or_fail(kDeliverDomain, kDeliverProblem);
  SearchResult r = bounded(task, "blind", 10.0, 9.0, SearchMode::OPTIMAL);
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  EXPECT_LE(r.cost, 10 * 2.0 + 1e-9);
  EXPECT_LE(r.lower_bound, 2.0 + 1e-9);
}

TEST(Bounded, NoPlanWithinTheHorizonIsUnsolvable) {
  core::Task task = ground_or_fail(kTankDomain, kTankProblem);
  SearchResult r = bounded(task, "progress", 4.0, 0.5, SearchMode::OPTIMAL);
  EXPECT_EQ(r.status, SearchStatus::UNSOLVABLE);
  SearchResult two = bounded(task, "progress", 4.0, 0.5, SearchMode::OPTIMAL, 1.0, 2);
  EXPECT_EQ(two.status, SearchStatus::UNSOLVABLE);
}

}  // namespace
}  // namespace pddl::planner::testing
