// The rules of the time-relaxed reachability heuristic (heuristics/
// time_relaxation.h) by name, each shown to matter on a task built for it;
// admissibility on the small exhaustive tasks is in search/optimality_test.
#include <gtest/gtest.h>

#include "planner/analysis/task_facts.h"
#include "planner/heuristics/heuristic.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/timed_tasks.h"

namespace pddl::planner::testing {
namespace {

double h0(const core::Task& task, double horizon, bool jumps = true) {
  const TaskFacts facts = analyse_task(task, {horizon, true});
  HeuristicOptions ho{1.0, horizon, true};
  ho.layer_jumps = jumps;
  auto h = make_heuristic("trr", task, facts, ho);
  core::Simulator sim(task);
  core::State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  return h->estimate(s);
}

// A generator that must run 20 s: nothing ends it sooner.
const char* kGeneratorDomain = R"(
(define (domain gen)
  (:requirements :fluents :durative-actions)
  (:predicates (ran) (running))
  (:functions (fuel))
  (:durative-action generate :parameters () :duration (= ?duration 20)
    :condition (over all (>= (fuel) 0))
    :effect (and (at start (running)) (decrease (fuel) (* #t 1)) (at end (ran)))))
)";
const char* kGeneratorProblem = R"(
(define (problem run) (:domain gen) (:init (= (fuel) 30)) (:goal (ran)))
)";

TEST(TimeRelaxation, EndsAfterDurations) {
  // Without the rule, the end effect (ran) would be reachable at once: 0.
  EXPECT_DOUBLE_EQ(h0(ground_or_fail(kGeneratorDomain, kGeneratorProblem), 100.0), 20.0);
  // A range: the heater runs at least 2 s before its end can come.
  EXPECT_GE(h0(ground_or_fail(kHeaterDomain, kHeaterProblem), 12.0), 2.0);
}

// Energy from switching a battery on (once: it consumes `off`) and from the
// sun, which comes at t = 10 by a timed literal and an event.
const char* kSolarDomain = R"(
(define (domain solar)
  (:requirements :fluents :negative-preconditions :timed-initial-literals)
  (:predicates (off) (night) (sun) (sent))
  (:functions (energy))
  (:action switch-on :parameters () :precondition (off) :effect (and (not (off)) (increase (energy) 100)))
  (:event sunrise :parameters () :precondition (and (night) (sun))
    :effect (and (not (night)) (increase (energy) 400)))
  (:action send :parameters () :precondition (>= (energy) 500) :effect (sent)))
)";
const char* kSolarProblem = R"(
(define (problem s) (:domain solar)
  (:init (= (energy) 0) (off) (night) (at 10 (sun)))
  (:goal (sent)) (:metric minimize (total-time)))
)";

TEST(TimeRelaxation, OneShotOnce) {
  // Switching on five times would give 500 at once; it can happen once.
  core::Task task = ground_or_fail(kSolarDomain, kSolarProblem);
  const TaskFacts facts = analyse_task(task, {100.0, true});
  ASSERT_TRUE(facts.one_shot.actions[0]);
  EXPECT_DOUBLE_EQ(h0(task, 100.0), 10.0);
}

TEST(TimeRelaxation, LayerJumpsKeepTheEstimate) {
  // Several layers at a time where nothing discrete changes: the same first
  // layer at which the goal can hold.
  for (auto [d, p] : {std::pair{kGeneratorDomain, kGeneratorProblem}, std::pair{kSolarDomain, kSolarProblem},
                      std::pair{kDoorDomain, kDoorProblem}, std::pair{kHeaterDomain, kHeaterProblem}}) {
    core::Task task = ground_or_fail(d, p);
    EXPECT_DOUBLE_EQ(h0(task, 100.0, true), h0(task, 100.0, false)) << task.domain_name;
  }
}

TEST(TimeRelaxation, KinematicTime) {
  // The car must cover 4 m and stop with |a| <= 1: 4 s at least, which the
  // bang-bang envelope proves from rest; the relaxation alone sees the
  // band reachable at once (4 m needs 2 s at the relaxed top speed at most).
  const core::Task task = ground_or_fail(kCarDomain, kCarProblem);
  const TaskFacts facts = analyse_task(task, {10.0, true});
  ASSERT_EQ(facts.motions.size(), 1u);
  EXPECT_DOUBLE_EQ(facts.motions[0].a_lo, -1.0);
  EXPECT_DOUBLE_EQ(facts.motions[0].a_hi, 1.0);
  EXPECT_DOUBLE_EQ(h0(task, 10.0), 4.0);
}

}  // namespace
}  // namespace pddl::planner::testing
