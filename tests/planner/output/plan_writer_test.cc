// How the planner writes plans for VAL: same-instant steps spread by
// epsilon, after the events that time passing triggered.
#include <gtest/gtest.h>

#include <sstream>

#include "core/load/load.h"
#include "planner/output/plan_writer.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/timed_tasks.h"

namespace pddl::planner {
namespace {

core::Task load_rover() {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  auto task = core::load_task(PDDL_SOURCE_DIR "/domains/rover-domain.pddl",
                              PDDL_SOURCE_DIR "/problems/rover-problem.pddl", lo, sink);
  std::ostringstream msgs;
  sink.print(msgs);
  if (!task) throw std::runtime_error("rover did not load:\n" + msgs.str());
  return std::move(*task);
}

// The plan scheduled for VAL at epsilon 1 ms is written as `text` and holds
// in VAL's reading as written (no fitting).
void expect_written_and_valid(const core::Task& task, const std::vector<PlanStep>& plan, const std::string& text) {
  std::vector<WrittenStep> steps = schedule_for_val(task, plan, 0.001);
  std::ostringstream out;
  write_plan(out, steps, time_decimals(0.001));
  EXPECT_EQ(out.str(), text);
  core::SimOptions so;
  so.ordering = core::Ordering::VAL;
  EXPECT_TRUE(fit_to_val(task, steps, so, 0.001, 0).valid());
}

TEST(PlanWriter, SameInstantStepsAreSpreadAndFollowTriggeredEvents) {
  core::Task task = load_rover();
  auto action = [&](const std::string& name) {
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
      if (task.actions[a].name == name) return core::Snap::action(core::ActionId(static_cast<int>(a)));
    }
    throw std::runtime_error("no action " + name);
  };
  std::vector<PlanStep> plan = {
      {0.0, action("start-engine"), false},
      {0.0, action("accelerate"), false},
      {1.0, action("accelerate"), true},  // after the control tick at 1
      {3.0, action("decelerate"), true},
  };
  std::vector<WrittenStep> steps = schedule_for_val(task, plan, 0.001);
  std::ostringstream out;
  write_plan(out, steps, time_decimals(0.001));
  EXPECT_EQ(out.str(),
            "0.000: (start-engine)\n"
            "0.001: (accelerate)\n"
            "1.001: (accelerate)\n"
            "3.001: (decelerate)\n");
  EXPECT_EQ(time_decimals(0.0001), 4);
}

TEST(PlanWriter, TheOptimalRoverPlanIsFittedToTheValReading) {
  // The cheapest plan at dt = 1 s (found by A*, cost 1345.68): in the VAL
  // reading the decelerations land an epsilon after their ticks, so the halt
  // that arrive waits for fires at 35.001 and arrive must follow it.
  core::Task task = load_rover();
  auto action = [&](const std::string& name) {
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
      if (task.actions[a].name == name) return core::Snap::action(core::ActionId(static_cast<int>(a)));
    }
    throw std::runtime_error("no action " + name);
  };
  std::vector<PlanStep> plan = {{0, action("start-engine"), false}, {0, action("accelerate"), false}};
  for (double t : {1.0, 26.0, 27.0}) plan.push_back({t, action("accelerate"), true});
  for (double t : {3.0, 4.0, 28.0, 31.0, 32.0, 33.0, 34.0}) plan.push_back({t, action("decelerate"), true});
  plan.push_back({35.0, action("arrive"), true});
  std::stable_sort(plan.begin(), plan.end(), [](const PlanStep& a, const PlanStep& b) { return a.time < b.time; });

  std::vector<WrittenStep> steps = schedule_for_val(task, plan, 0.001);
  core::SimOptions vo;
  vo.ordering = core::Ordering::VAL;
  vo.scan_step = 0.01;
  core::ReplayResult naive = core::replay(task, to_resolved(steps), vo, 0.001);
  EXPECT_FALSE(naive.valid()) << "arrive at 35.001 meets a = -4.5: the halt has not fired yet";

  core::ReplayResult fitted = fit_to_val(task, steps, vo, 0.001, 30);
  ASSERT_TRUE(fitted.valid()) << core::describe(task, fitted.outcome);
  EXPECT_DOUBLE_EQ(steps.back().time, 35.002);
  EXPECT_NEAR(fitted.metric, 1345.7, 0.5);
}

// Pumps in a chain: each runs 1 s and readies the next. The search starts
// each at the tick its predecessor ends; VAL reads an end and a start at one
// time as one happening, so each start is written an epsilon after the
// written end, and the lag adds up along the chain.
const char* kChainDomain = R"(
(define (domain chain)
  (:requirements :typing :fluents :durative-actions)
  (:types pump)
  (:predicates (ready ?p - pump) (next ?p ?q - pump))
  (:functions (level))
  (:durative-action run :parameters (?p ?q - pump) :duration (= ?duration 1)
    :condition (and (at start (ready ?p)) (at start (next ?p ?q)))
    :effect (and (at start (not (ready ?p))) (at end (ready ?q)) (increase (level) (* #t 3)))))
)";
const char* kChainProblem = R"(
(define (problem fill) (:domain chain)
  (:objects p1 p2 p3 p4 - pump)
  (:init (= (level) 0) (ready p1) (next p1 p2) (next p2 p3) (next p3 p4))
  (:goal (>= (level) 9)))
)";

TEST(PlanWriter, StepsAfterADurativeEndFollowItsWrittenEnd) {
  core::Task task = testing::ground_or_fail(kChainDomain, kChainProblem);
  auto run = [&](const std::string& name) {
    for (std::size_t d = 0; d < task.durative_actions.size(); ++d) {
      core::Snap s = core::Snap::start(core::DurativeId(static_cast<int>(d)), 1.0);
      if (core::snap_name(task, s) == name) return s;
    }
    throw std::runtime_error("no durative action " + name);
  };
  std::vector<PlanStep> plan = {
      {0.0, run("run p1 p2"), false}, {1.0, run("run p2 p3"), false}, {2.0, run("run p3 p4"), false}};
  expect_written_and_valid(task, plan,
                           "0.000: (run p1 p2) [1.000]\n"
                           "1.001: (run p2 p3) [1.000]\n"
                           "2.002: (run p3 p4) [1.000]\n");
}

// [OpenEndKeepsDuration] The heater heated twice for 2 s (a plan as cheap as
// one heating for 4 s, found first by HDA* on some runs): the second start
// is written an epsilon after the first end, and its end keeps the 2 s the
// search gave it. Written end at 4.000 instead, the second heating lasted
// 1.999 s, under its least duration, and the check rejected the plan.
TEST(PlanWriter, AnOpenStartWrittenLateEndsLateKeepingItsDuration) {
  core::Task task = testing::ground_or_fail(testing::kHeaterDomain, testing::kHeaterProblem);
  ASSERT_EQ(task.durative_actions.size(), 1U);
  ASSERT_EQ(task.actions.size(), 1U);
  const core::Snap heat = core::Snap::start_open(core::DurativeId(0));
  const core::Snap cool = core::Snap::end(core::DurativeId(0));
  const core::Snap seal = core::Snap::action(core::ActionId(0));
  std::vector<PlanStep> plan = {{0.0, heat, false}, {2.0, cool, false}, {2.0, heat, false},
                                {4.0, cool, false}, {4.0, seal, false}};
  expect_written_and_valid(task, plan,
                           "0.000: (heat) [2.000]\n"
                           "2.001: (heat) [2.000]\n"
                           "4.002: (seal)\n");
}

}  // namespace
}  // namespace pddl::planner
