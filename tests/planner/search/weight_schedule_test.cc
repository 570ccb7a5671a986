// [WeightSchedule] (weight_schedule.h): the weight bounded search starts
// with, when weighted A* counts as quiet, and what changes then.
#include "planner/search/bounded/weight_schedule.h"

#include <gtest/gtest.h>

namespace pddl::planner {
namespace {

void pop(WeightSchedule& s, int n) {
  for (int i = 0; i < n; ++i) s.popped();
}

// Not quiet after n - 1 more pops; quiet, for a spell of n, after n.
void expect_quiet_after(WeightSchedule& s, int n) {
  pop(s, n - 1);
  EXPECT_EQ(s.quiet(), 0u) << "after " << n - 1 << " pops";
  s.popped();
  EXPECT_EQ(s.quiet(), static_cast<std::uint64_t>(n));
}

TEST(WeightSchedule, RunsTwoWeightsGreedierThanTheBoundAsks) {
  const WeightSchedule small(0.05, 1, 16);
  ASSERT_EQ(small.heaps(), 2u);
  EXPECT_DOUBLE_EQ(small.weight(0), 1.1);
  EXPECT_DOUBLE_EQ(small.weight(1), 1.3);
  EXPECT_EQ(small.f_share(), 1u);
  EXPECT_DOUBLE_EQ(WeightSchedule(0.0, 1, 16).weight(0), 1.1);
  // A bound of 0.15 or more: the two agree, and one heap is enough.
  const WeightSchedule large(0.5, 1, 16);
  ASSERT_EQ(large.heaps(), 1u);
  EXPECT_DOUBLE_EQ(large.weight(0), 2.0);
}

TEST(WeightSchedule, IsQuietAfterAsManyPopsAsBeforeItsLastPlan) {
  WeightSchedule s(0.05, 1, 16);
  pop(s, 100);
  s.found_plan(0);
  pop(s, 99);
  EXPECT_EQ(s.quiet(), 0u);
  EXPECT_DOUBLE_EQ(s.weight(1), 1.3);
  s.popped();
  EXPECT_EQ(s.quiet(), 100u);  // the spell it went without a cheaper plan
  EXPECT_DOUBLE_EQ(s.weight(0), 1.05);
  EXPECT_DOUBLE_EQ(s.weight(1), 1.15);
  EXPECT_EQ(s.f_share(), 2u);
  // The next spell is measured from here, and is as long as all before it.
  pop(s, 199);
  EXPECT_EQ(s.quiet(), 0u);
  s.popped();
  EXPECT_EQ(s.quiet(), 200u);
  EXPECT_DOUBLE_EQ(s.weight(1), 1.075);
  EXPECT_EQ(s.f_share(), 4u);
}

TEST(WeightSchedule, APlanEndsTheQuietSpell) {
  WeightSchedule s(0.05, 1, 16);
  pop(s, 40);
  s.found_plan(0);
  pop(s, 39);
  s.found_plan(0);  // at 79: the spell starts again, and must now last 79
  expect_quiet_after(s, 79);
}

TEST(WeightSchedule, TheShortestSpellIsQuietPops) {
  WeightSchedule s(0.05, 1, 16);
  s.found_plan(0);  // at 0 pops
  expect_quiet_after(s, 16);
}

TEST(WeightSchedule, ALongerPlanGivesALongerSpell) {
  // 10 ticks: at least 10 * kPopsPerTick pops without a cheaper plan.
  WeightSchedule s(0.05, 1, 16);
  s.found_plan(10);
  expect_quiet_after(s, static_cast<int>(10 * WeightSchedule::kPopsPerTick));
}

TEST(WeightSchedule, RetiresEachWeightBelowTheLeastWeight) {
  WeightSchedule s(0.05, 1, 1);
  int falls = 0;
  int falls_of_the_first = -1;
  while (!s.stopped() && falls < 100) {
    pop(s, 1 << 20);
    if (s.quiet() > 0) ++falls;
    if (falls_of_the_first < 0 && !s.live(0)) falls_of_the_first = falls;
  }
  // 1.1: 0.1, 0.05, 0.025, 0.0125 above 1, then below 0.01 (four falls);
  // 1.3: 0.3, 0.15, 0.075, 0.0375, 0.01875, then below (five).
  EXPECT_EQ(falls_of_the_first, 4);
  EXPECT_EQ(falls, 5);
  EXPECT_DOUBLE_EQ(s.weight(0), 1.0);
  EXPECT_DOUBLE_EQ(s.weight(1), 1.0);
  pop(s, 1 << 22);
  EXPECT_EQ(s.quiet(), 0u);  // stopped for good
}

TEST(WeightSchedule, WithASecondThreadWeightedAStarTakesEveryPop) {
  WeightSchedule s(0.05, 0, 16);
  pop(s, 16);
  EXPECT_GT(s.quiet(), 0u);
  EXPECT_EQ(s.f_share(), 0u);  // the weights still fall, the share stays 0
  EXPECT_DOUBLE_EQ(s.weight(1), 1.15);
}

}  // namespace
}  // namespace pddl::planner
