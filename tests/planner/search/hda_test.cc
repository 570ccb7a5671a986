// Hash-distributed A* (--threads, hda.h) against serial A* and exhaustive
// enumeration on the small tasks: the same optimal cost on 2 and 3
// threads, the work really spread over the threads, and a plan read back
// across them that replays to that cost.
#include <gtest/gtest.h>

#include <atomic>

#include "tests/planner/planner_test_util.h"
#include "tests/planner/small_tasks.h"

namespace pddl::planner::testing {
namespace {

SearchResult hda(const core::Task& task, const std::string& heuristic, double horizon, int threads,
               bool compact = false, std::function<std::optional<SearchStatus>()> stop = nullptr,
               SearchMode mode = SearchMode::OPTIMAL) {
  core::Simulator sim(task);
  const TaskFacts facts = analyse_task(task, {horizon, true});
  const HeuristicOptions ho{1.0, horizon, true};
  auto h = make_heuristic(heuristic, task, facts, ho);
  SearchOptions so;
  so.horizon = horizon;
  so.threads = threads;
  so.mode = mode;
  so.greedy_after = 0.0;  // ANYTIME: the greedy first plan at once
  so.hash_compaction = compact;
  so.stop = std::move(stop);
  so.make_heuristic = [&] { return make_heuristic(heuristic, task, facts, ho); };
  return search(task, sim, facts, *h, so);
}

class Hda : public ::testing::TestWithParam<Case> {};

TEST_P(Hda, FindsTheSerialOptimumOnSeveralThreads) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  const bool nonnegative = analyse_task(task, {c.horizon, true}).metric_nonnegative;
  for (const char* h : {"blind", "progress"}) {
    const SearchResult serial = astar(task, h, 1.0, c.horizon);
    ASSERT_EQ(serial.status, SearchStatus::SOLVED);
    for (int threads : {2, 3}) {
      const SearchResult r = hda(task, h, c.horizon, threads);
      const std::string what = std::string(c.name) + " with " + h + " on " + std::to_string(threads);
      ASSERT_EQ(r.status, SearchStatus::SOLVED) << what;
      EXPECT_TRUE(r.optimal) << what;
      EXPECT_NEAR(r.cost, optimum, 1e-6) << what;
      EXPECT_NEAR(r.cost, serial.cost, 1e-6) << what;
      // Serial only where the metric is not proven non-decreasing.
      EXPECT_EQ(r.stats.threads, nonnegative ? threads : 1) << what;
      EXPECT_GT(r.stats.expanded, 0) << what;
      EXPECT_GE(r.stats.generated, r.stats.expanded) << what;
    }
  }
}

// [HdaFirstPlan] The default mode: the greedy first plan at once, beside
// the workers, never below the optimum, and the optimum at the end (the
// tasks whose increments may be negative run the serial anytime search).
TEST_P(Hda, TheDefaultModeFindsTheOptimumWithAFirstPlanBeside) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (int run = 0; run < 5; ++run) {  // which of the two is first varies
    const SearchResult r = hda(task, "progress", c.horizon, 2, false, nullptr, SearchMode::ANYTIME);
    ASSERT_EQ(r.status, SearchStatus::SOLVED) << c.name;
    EXPECT_TRUE(r.optimal) << c.name;
    EXPECT_NEAR(r.cost, optimum, 1e-6) << c.name;
    EXPECT_NEAR(replayed_cost(task, r), r.cost, 1e-6) << c.name;
    EXPECT_GE(r.stats.first_plan_cost, optimum - 1e-6) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, Hda, small_tasks(), case_name);

TEST(Hda, ThePlanReadAcrossThreadsReplaysToItsCost) {
  core::Task task = ground_or_fail(kGearsDomain, kGearsProblem);
  const SearchResult r = hda(task, "blind", 12.0, 2);
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  ASSERT_EQ(r.stats.threads, 2);
  EXPECT_FALSE(r.plan.empty());
  EXPECT_NEAR(replayed_cost(task, r), r.cost, 1e-6);
}

TEST_P(Hda, HashCompactionFindsTheSameOptimum) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const SearchResult serial = astar(task, "progress", 1.0, c.horizon);
  const SearchResult r = hda(task, "progress", c.horizon, 2, true);
  ASSERT_EQ(r.status, SearchStatus::SOLVED) << c.name;
  EXPECT_NEAR(r.cost, serial.cost, 1e-6) << c.name;
}

TEST(Hda, AStopOnOneThreadEndsThemAll) {
  // The run's limits (SearchOptions::stop) are read by every thread; the
  // first to see one stops the others, and no plan is claimed.
  core::Task task = ground_or_fail(kGearsDomain, kGearsProblem);
  std::atomic<int> calls{0};
  const SearchResult r = hda(task, "blind", 12.0, 2, false, [&]() -> std::optional<SearchStatus> {
    if (++calls > 20) return SearchStatus::TIME_LIMIT;
    return std::nullopt;
  });
  EXPECT_EQ(r.status, SearchStatus::TIME_LIMIT);
  EXPECT_TRUE(r.plan.empty());
}

TEST(Hda, NoPlanWithinTheHorizonIsUnsolvable) {
  core::Task task = ground_or_fail(kTankDomain, kTankProblem);
  EXPECT_EQ(hda(task, "blind", 4.0, 2).status, SearchStatus::UNSOLVABLE);
}

TEST(Hda, IsRepeatableInCost) {
  // Thread timing changes which states are expanded, never the cost.
  core::Task task = ground_or_fail(kDriveDomain, kDriveProblem);
  const double first = hda(task, "blind", 12.0, 2).cost;
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(hda(task, "blind", 12.0, 2).cost, first, 1e-9);
}

}  // namespace
}  // namespace pddl::planner::testing
