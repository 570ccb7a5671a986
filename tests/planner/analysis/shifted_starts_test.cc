// [ShiftedStarts] (analysis/time_shift.h): time-shift dominance covers
// durative actions. A generator that must run 10 s on a tank it can refuel
// once, the shape of generator-events--smtplan: when it starts matters only
// through how long it has run, so states that differ by when it started are
// one up to the shift, and A* with the shift finds the enumerated optimum
// and proves "no plan" without walking every start time.
#include <gtest/gtest.h>

#include "planner/analysis/task_bounds.h"
#include "planner/analysis/time_shift.h"
#include "planner/analysis/variable_roles.h"
#include "tests/planner/planner_test_util.h"

namespace pddl::planner::testing {
namespace {

std::string generator(const std::string& duration, const std::string& end_condition) {
  return "(define (domain gen) (:requirements :fluents :durative-actions)\n"
         "(:predicates (ran) (refuelled))\n"
         "(:functions (fuel) (clock))\n"
         "(:process tick :parameters () :precondition () :effect (increase (clock) (* #t 1)))\n"
         "(:durative-action generate :parameters () :duration (= ?duration " + duration + ")\n"
         " :condition (and (over all (>= (fuel) 0)) (at end " + end_condition + "))\n"
         " :effect (and (decrease (fuel) (* #t 1)) (at end (ran))))\n"
         "(:durative-action refuel :parameters () :duration (= ?duration 2)\n"
         " :condition (at start (not (refuelled)))\n"
         " :effect (and (at start (refuelled)) (increase (fuel) (* #t 2)))))\n";
}

std::string problem(const std::string& fuel) {
  return "(define (problem p) (:domain gen) (:init (= (fuel) " + fuel + ") (= (clock) 0))\n"
         "(:goal (ran)))\n";
}

TimeShift shift_of(const core::Task& task) {
  return find_time_shift(task, analyse_variables(task, true), find_task_bounds(task, 40.0));
}

TEST(TimeShift, ShiftedStarts) {
  const core::Task task = ground_or_fail(generator("10", "(<= (clock) 30)"), problem("7"));
  const TimeShift shift = shift_of(task);
  ASSERT_TRUE(shift.enabled) << shift.why_not;
  Enumerator exact(task, 1.0, 40.0, 3);
  const double optimum = exact.solve();
  ASSERT_EQ(optimum, 10.0);
  const SearchResult with = astar(task, "trr", 1.0, 40.0, true);
  const SearchResult without = astar(task, "blind", 1.0, 40.0, false);
  ASSERT_EQ(with.status, SearchStatus::SOLVED);
  EXPECT_TRUE(with.stats.time_shift);
  EXPECT_DOUBLE_EQ(with.cost, optimum);
  EXPECT_DOUBLE_EQ(without.cost, optimum);
}

TEST(TimeShift, ShiftedStartsProveNoPlanWithoutEveryStartTime) {
  // 5 + 4 units of fuel for 10 s of running: no plan.
  const core::Task task = ground_or_fail(generator("10", "(<= (clock) 30)"), problem("5"));
  Enumerator exact(task, 1.0, 40.0, 3);
  ASSERT_TRUE(std::isinf(exact.solve()));
  const SearchResult with = astar(task, "blind", 1.0, 40.0, true);
  const SearchResult without = astar(task, "blind", 1.0, 40.0, false);
  EXPECT_EQ(with.status, SearchStatus::UNSOLVABLE);
  EXPECT_EQ(without.status, SearchStatus::UNSOLVABLE);
  EXPECT_TRUE(with.stats.time_shift);
  // Each start time of the generator is a run of its own without the shift.
  EXPECT_LT(with.stats.expanded * 3, without.stats.expanded);
}

TEST(TimeShift, ShiftedStartsOffWhenWhenMatters) {
  // A duration that reads the clock, and an at-end condition that is easier
  // later: when the generator starts matters.
  for (auto [duration, end] : {std::pair{"(+ 5 (clock))", "(<= (clock) 30)"},
                               std::pair{"10", "(>= (clock) 12)"}}) {
    const core::Task task = ground_or_fail(generator(duration, end), problem("7"));
    const TimeShift shift = shift_of(task);
    EXPECT_FALSE(shift.enabled) << duration << " " << end;
    EXPECT_FALSE(shift.why_not.empty());
  }
}

}  // namespace
}  // namespace pddl::planner::testing
