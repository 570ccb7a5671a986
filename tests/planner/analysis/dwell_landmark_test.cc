// The dwell landmarks and safe levels read off a task's structure: found
// where the pattern holds (the rover's cooling and charge, a small shuttle),
// not found where one step of it breaks, and the numbers they give.
#include <gtest/gtest.h>

#include <sstream>

#include "core/load/load.h"
#include "core/sim/simulator.h"
#include "planner/analysis/dwell_landmark.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/safe_levels.h"
#include "planner/analysis/task_bounds.h"
#include "planner/analysis/time_shift.h"
#include "planner/analysis/variable_roles.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/shuttle.h"
#include "tests/planner/task_lookup.h"

namespace pddl::planner::testing {
namespace {

std::optional<DwellLandmark> landmark(const core::Task& task, const std::string& achiever,
                                      const std::string& mode_atom) {
  auto groups = find_exactly_one_groups(task);
  return find_dwell_landmark(task, var(task, "x"), action_index(task, achiever),
                             group_with(groups, task, mode_atom), constraint_box(task));
}

TEST(DwellLandmark, FoundOnTheShuttle) {
  core::Task task = ground_or_fail(shuttle("5"), kShuttleProblem);
  auto lm = landmark(task, "finish", "moving");
  ASSERT_TRUE(lm.has_value());
  EXPECT_EQ(task.numvar_names[lm->companion.index()], "s");
  EXPECT_EQ(task.numvar_names[lm->timer.index()], "tc");
  EXPECT_EQ(task.atom_names[lm->dwell_mode.index()], "cooling");
  EXPECT_DOUBLE_EQ(lm->cap, 3.0);
  EXPECT_DOUBLE_EQ(lm->gain, 4.0);  // s <= 4, reset to 0
  EXPECT_DOUBLE_EQ(lm->threshold, 2.0);
  EXPECT_DOUBLE_EQ(lm->entry, 0.0);
  EXPECT_TRUE(lm->one_dwell_per_reset);

  // x - s must grow from 0 to more than 5 - 3: one reset, 2 s of cooling.
  core::State s = initial(task);
  const core::NumVarId x = var(task, "x");
  EXPECT_DOUBLE_EQ(lm->dwell_needed(s, x, 5.0), 2.0);
  // Cooling for 1.5 s already: 0.5 s left.
  s.atoms[atom(task, "moving").index()] = false;
  s.atoms[atom(task, "cooling").index()] = true;
  s.values[var(task, "x").index()] = 3.0;
  s.values[var(task, "s").index()] = 3.0;
  s.values[var(task, "tc").index()] = 1.5;
  EXPECT_DOUBLE_EQ(lm->dwell_needed(s, x, 5.0), 0.5);
  // After the reset x - s = 3 > 5 - 3: no more cooling needed.
  s.atoms[atom(task, "cooling").index()] = false;
  s.atoms[atom(task, "moving").index()] = true;
  s.values[var(task, "s").index()] = 0.0;
  EXPECT_DOUBLE_EQ(lm->dwell_needed(s, x, 5.0), 0.0);
}

TEST(DwellLandmark, CountsEveryResetALongJourneyNeeds) {
  // 12 m: x - s must exceed 9, each reset adds at most 4: three coolings.
  core::Task task = ground_or_fail(shuttle("12"), kShuttleProblem);
  auto lm = landmark(task, "finish", "moving");
  ASSERT_TRUE(lm.has_value());
  EXPECT_DOUBLE_EQ(lm->dwell_needed(initial(task), var(task, "x"), 12.0), 6.0);
}

TEST(DwellLandmark, NotFoundWhenAResetIsNotAConstantAssignment) {
  for (const char* cooled : {"(decrease (s) 3)", "(assign (s) (- (s) 3))"}) {
    core::Task task = ground_or_fail(shuttle("5", "14", cooled), kShuttleProblem);
    EXPECT_FALSE(landmark(task, "finish", "moving").has_value()) << cooled;
  }
}

TEST(DwellLandmark, NotFoundWhenTheTimerIsNotResetOnEntry) {
  std::string d = shuttle("5");
  d.replace(d.find("(assign (tc) 0)"), 15, "");
  core::Task task = ground_or_fail(d, kShuttleProblem);
  EXPECT_FALSE(landmark(task, "finish", "moving").has_value());
}

TEST(DwellLandmark, TheRoverMustCoolOnceFor2mAndThriceFor5m) {
  for (auto [problem, theta, coolings] :
       {std::tuple{"rover-problem.pddl", 199.0, 1}, std::tuple{"rover-5m.pddl", 499.0, 3}}) {
    core::Task task = load_rover(problem);
    auto groups = find_exactly_one_groups(task);
    auto lm = find_dwell_landmark(task, var(task, "d"), action_index(task, "arrive"),
                                  group_with(groups, task, "running"), constraint_box(task));
    ASSERT_TRUE(lm.has_value()) << problem;
    EXPECT_EQ(task.numvar_names[lm->companion.index()], "s");
    EXPECT_EQ(task.atom_names[lm->dwell_mode.index()], "cooling");
    EXPECT_DOUBLE_EQ(lm->cap, 130.0);
    EXPECT_NEAR(lm->gain, 130.0 + 24.35, 0.05);  // d-max plus the braking distance from v-max
    EXPECT_DOUBLE_EQ(lm->dwell_needed(initial(task), var(task, "d"), theta), 6.0 * coolings) << problem;
  }
}

TEST(SafeLevels, TheShuttleBatteryMattersOnlyEarly) {
  core::Task task = ground_or_fail(shuttle("5"), kShuttleProblem);
  VariableRoles roles = analyse_variables(task, true);
  const std::size_t battery = var(task, "battery").index();
  ASSERT_EQ(roles.role[battery], VarRole::HIGHER_BETTER);
  SafeLevels safe(task, roles, find_task_bounds(task, 100.0));
  EXPECT_DOUBLE_EQ(safe.deadline(), 14.0);  // finish needs clock <= 14
  // It falls at most 2 per second: 20 could run out before t = 14 from t = 0,
  // not from t = 5.
  EXPECT_FALSE(safe.safe(battery, 20.0, 0.0));
  EXPECT_TRUE(safe.safe(battery, 20.0, 5.0));
  EXPECT_FALSE(safe.safe(battery, 17.0, 5.0));
}

TEST(SafeLevels, TheRoverChargeIsSafeUnlessTheBatteryIsSmall) {
  for (auto [problem, expected] : {std::pair{"rover-problem.pddl", true}, std::pair{"rover-small-battery.pddl", false}}) {
    core::Task task = load_rover(problem);
    VariableRoles roles = analyse_variables(task, true);
    const std::size_t charge = var(task, "charge").index();
    ASSERT_EQ(roles.role[charge], VarRole::HIGHER_BETTER);
    SafeLevels safe(task, roles, find_task_bounds(task, 3600.0));
    EXPECT_DOUBLE_EQ(safe.deadline(), 60.0);
    core::State s0 = initial(task);
    EXPECT_EQ(safe.safe(charge, s0.values[charge], 0.0), expected) << problem;
  }
}

TEST(TimeShift, OnForTheRoverWithClockAndNextTick) {
  core::Task task = load_rover("rover-problem.pddl");
  TimeShift shift = find_time_shift(task, analyse_variables(task, true), find_task_bounds(task, 3600.0));
  ASSERT_TRUE(shift.enabled) << shift.why_not;
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x) {
    const std::string& name = task.numvar_names[x];
    EXPECT_EQ(shift.rate[x], name == "clock" || name == "next-tick" ? 1.0 : 0.0) << name;
  }
}

TEST(TimeShift, OnForTheShuttle) {
  core::Task task = ground_or_fail(shuttle("5"), kShuttleProblem);
  TimeShift shift = find_time_shift(task, analyse_variables(task, true), find_task_bounds(task, 100.0));
  EXPECT_TRUE(shift.enabled) << shift.why_not;
}

TEST(TimeShift, OffWhenWhenMatters) {
  struct Change {
    const char* what;
    const char* from;
    const char* to;
  };
  // Each edit makes the time at which something happens matter beyond
  // "later is dearer": the shift must be off.
  for (const Change& c : {
           Change{"an event on the clock alone", "(>= (s) 3))", "(>= (clock) 3))"},
           Change{"a precondition easier later", "(<= (clock) 14)", "(>= (clock) 1)"},
           Change{"a rate falling with the clock", "(/ 3 (- 20 (clock)))", "(/ 3 (+ 20 (clock)))"},
           Change{"an effect reading the clock", "(assign (tc) 0)", "(assign (tc) (clock))"},
       }) {
    std::string d = shuttle("5");
    ASSERT_NE(d.find(c.from), std::string::npos) << c.what;
    d.replace(d.find(c.from), std::string(c.from).size(), c.to);
    core::Task task = ground_or_fail(d, kShuttleProblem);
    TimeShift shift = find_time_shift(task, analyse_variables(task, true), find_task_bounds(task, 100.0));
    EXPECT_FALSE(shift.enabled) << c.what;
    EXPECT_FALSE(shift.why_not.empty()) << c.what;
  }
}

TEST(MetricIncrements, ProvenNonNegativeForTheRoverAndTheShuttle) {
  const core::Task rover = load_rover("rover-problem.pddl");
  EXPECT_TRUE(metric_increments_nonnegative(rover, find_task_bounds(rover, 3600.0)));
  const core::Task shuttle_task = ground_or_fail(shuttle("5"), kShuttleProblem);
  EXPECT_TRUE(metric_increments_nonnegative(shuttle_task, find_task_bounds(shuttle_task, 100.0)));
}

TEST(MetricIncrements, NotProvenWhenAnEffectOrARateCanLowerTheMetric) {
  for (auto [from, to] : {std::pair{"(assign (tc) 0)", "(assign (tc) 0) (decrease (energy) 1)"},
                          std::pair{"(/ 3 (- 20 (clock)))", "(- 3 (clock))"}}) {
    std::string d = shuttle("5");
    d.replace(d.find(from), std::string(from).size(), to);
    const core::Task task = ground_or_fail(d, kShuttleProblem);
    EXPECT_FALSE(metric_increments_nonnegative(task, find_task_bounds(task, 100.0))) << to;
  }
}

}  // namespace
}  // namespace pddl::planner::testing
