// Grounding: counts, static pruning, reachability pruning, order, names,
// continuous effects, durative actions, timed literals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/task/expression.h"
#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::atom_index;
using testing::errors;
using testing::ground_text;
using testing::index_of;
using testing::var_index;

const char* kRovers =
    "(define (domain g) (:requirements :typing :fluents)\n"
    " (:types rover waypoint)\n"
    " (:predicates (at ?r - rover ?w - waypoint) (link ?a ?b - waypoint) (visited ?w - waypoint))\n"
    " (:functions (energy ?r - rover) (cost ?a ?b - waypoint) (total))\n"
    " (:action move :parameters (?r - rover ?a ?b - waypoint)\n"
    "  :precondition (and (at ?r ?a) (link ?a ?b) (>= (energy ?r) (cost ?a ?b)))\n"
    "  :effect (and (not (at ?r ?a)) (at ?r ?b) (visited ?b)\n"
    "               (decrease (energy ?r) (cost ?a ?b)) (increase (total) 1))))\n";

const char* kRoversProblem =
    "(define (problem p) (:domain g)\n"
    " (:objects r1 - rover w1 w2 w3 w4 - waypoint)\n"
    " (:init (at r1 w1) (link w1 w2) (link w2 w3) (link w4 w1)\n"
    "        (= (energy r1) 10) (= (cost w1 w2) 3) (= (cost w2 w3) 4) (= (cost w4 w1) 1))\n"
    " (:goal (visited w3)) (:metric minimize (total)))\n";

TEST(Ground, StaticAndReachabilityPruning) {
  auto l = ground_text(kRovers, kRoversProblem);
  ASSERT_TRUE(l.task) << (errors(l.sink).empty() ? "" : errors(l.sink)[0]);
  const Task& t = *l.task;
  // 4*4 tuples, 3 pass the static `link`, and `at r1 w4` is never reachable.
  EXPECT_EQ(l.stats.instantiated, 3u);
  EXPECT_EQ(l.stats.pruned_unreachable, 1u);
  ASSERT_EQ(t.actions.size(), 2u);
  EXPECT_EQ(t.actions[0].name, "move r1 w1 w2");
  EXPECT_EQ(t.actions[1].name, "move r1 w2 w3");
  EXPECT_EQ(l.stats.static_predicates, 1u);  // link
  EXPECT_EQ(l.stats.static_functions, 1u);   // cost
  EXPECT_EQ(t.atom_names, (std::vector<std::string>{"at r1 w1", "at r1 w2", "at r1 w3",
                                                    "visited w2", "visited w3"}));
  EXPECT_EQ(t.numvar_names, (std::vector<std::string>{"energy r1", "total"}));
  EXPECT_EQ(t.initial_atoms, (std::vector<bool>{true, false, false, false, false}));
  EXPECT_EQ(t.initial_values[0], 10.0);
  // (total) has no value in :init, is only increased and only the metric
  // reads it: a cost counter, which starts at 0 [UnassignedFluent].
  EXPECT_EQ(t.initial_values[1], 0.0);
  // The static cost is folded into the comparison: (>= (energy r1) 3).
  const Condition& pre = t.actions[0].precondition;
  ASSERT_EQ(pre.kind, Condition::Kind::AND);
  ASSERT_EQ(pre.kids.size(), 2u);
  EXPECT_EQ(pre.kids[0].kind, Condition::Kind::ATOM);
  EXPECT_EQ(pre.kids[0].atom, AtomId(0));
  const Comparison& cmp = pre.kids[1].comparison;
  EXPECT_EQ(cmp.op, CmpOp::GE);
  ASSERT_EQ(cmp.lhs.code.size(), 1u);
  EXPECT_EQ(cmp.lhs.code[0].op, Op::VAR);
  EXPECT_TRUE(cmp.rhs.is_constant());
  EXPECT_EQ(cmp.rhs.code[0].value, 3.0);
  // Effects: one unconditional set, with the static cost folded too.
  ASSERT_EQ(t.actions[1].effects.size(), 1u);
  const EffectSet& e = t.actions[1].effects[0];
  EXPECT_EQ(e.adds, (std::vector<AtomId>{AtomId(2), AtomId(4)}));
  EXPECT_EQ(e.dels, (std::vector<AtomId>{AtomId(1)}));
  ASSERT_EQ(e.numeric.size(), 2u);
  EXPECT_EQ(e.numeric[0].op, AssignOp::DECREASE);
  EXPECT_EQ(e.numeric[0].value.code[0].value, 4.0);
  ASSERT_TRUE(t.metric);
  EXPECT_EQ(t.metric->expr.code[0].op, Op::VAR);
  EXPECT_EQ(t.goal.kind, Condition::Kind::ATOM);
  EXPECT_EQ(t.goal.atom, AtomId(4));
}

TEST(Ground, OperatorLimitStopsAnExplodingGrounding) {
  GroundOptions o;
  o.max_operators = 2;
  auto l = ground_text(kRovers, kRoversProblem, o);
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "grounding produces more than 2 operators");
}

TEST(Ground, SameInputGivesTheSameTask) {
  auto a = ground_text(kRovers, kRoversProblem);
  auto b = ground_text(kRovers, kRoversProblem);
  ASSERT_TRUE(a.task && b.task);
  EXPECT_EQ(a.task->atom_names, b.task->atom_names);
  ASSERT_EQ(a.task->actions.size(), b.task->actions.size());
  for (std::size_t i = 0; i < a.task->actions.size(); ++i) {
    EXPECT_EQ(a.task->actions[i].precondition, b.task->actions[i].precondition);
    EXPECT_EQ(a.task->actions[i].effects, b.task->actions[i].effects);
  }
}

const char* kCar =
    "(define (domain c) (:requirements :fluents :time)\n"
    " (:predicates (running) (done))\n"
    " (:functions (x) (v) (k) (limit))\n"
    " (:action start :parameters () :precondition (not (running)) :effect (running))\n"
    " (:process move :parameters () :precondition (running)\n"
    "  :effect (and (increase (x) (* #t (v))) (increase (v) (* 2 #t)) (decrease (k) #t)\n"
    "               (increase (x) (* (/ (* (limit) #t) 4) (- 1)))))\n"
    " (:event stop :parameters () :precondition (and (running) (>= (x) (limit)))\n"
    "  :effect (and (not (running)) (done))))\n";

const char* kCarProblem =
    "(define (problem p) (:domain c) (:init (= (x) 0) (= (v) 1) (= (k) 5) (= (limit) 10))\n"
    " (:goal (done)) (:metric minimize (total-time)))\n";

TEST(Ground, ProcessRatesAreTheCoefficientsOfHashT) {
  auto l = ground_text(kCar, kCarProblem);
  ASSERT_TRUE(l.task) << (errors(l.sink).empty() ? "" : errors(l.sink)[0]);
  const Task& t = *l.task;
  ASSERT_EQ(t.processes.size(), 1u);
  ASSERT_EQ(t.events.size(), 1u);
  ASSERT_EQ(t.actions.size(), 1u);
  const auto& rates = t.processes[0].rates;
  ASSERT_EQ(rates.size(), 4u);
  std::vector<double> values = {0, 1.5, 5};  // x, v, k (limit is static)
  ASSERT_EQ(t.numvar_names, (std::vector<std::string>{"x", "v", "k"}));
  EvalContext ctx{values};
  EXPECT_EQ(rates[0].var, NumVarId(var_index(t, "x")));
  EXPECT_DOUBLE_EQ(evaluate(rates[0].rate, ctx), 1.5);  // (* #t (v))
  EXPECT_DOUBLE_EQ(evaluate(rates[1].rate, ctx), 2.0);  // (* 2 #t)
  EXPECT_DOUBLE_EQ(evaluate(rates[2].rate, ctx), -1.0);  // decrease by #t
  EXPECT_TRUE(rates[3].rate.is_constant());
  EXPECT_DOUBLE_EQ(evaluate(rates[3].rate, ctx), -2.5);  // (* (/ (* 10 #t) 4) -1)
  ASSERT_TRUE(t.metric);
  EXPECT_EQ(t.metric->expr.code, (std::vector<Instr>{{Op::TIME, 0, -1, 0.0}}));
}

TEST(Ground, NonLinearHashTIsAnError) {
  std::string d =
      "(define (domain c) (:requirements :fluents)\n"
      " (:functions (x))\n"
      " (:process p :parameters () :precondition (and)\n"
      "  :effect (and (increase (x) (* #t #t)) (increase (x) (+ #t 1)) (increase (x) 2))))\n";
  auto l = ground_text(d, "(define (problem q) (:domain c) (:init (= (x) 0)) (:goal (and)))");
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0], "continuous effect must be linear in #t (a rate times #t) in effect of process 'p'");
  EXPECT_EQ(e[1], "continuous effect must be linear in #t (a rate times #t) in effect of process 'p'");
  EXPECT_EQ(e[2], "a continuous effect needs #t (write (* #t rate)), in effect of process 'p'");
}

TEST(Ground, EffectErrorsAreReportedOncePerOperatorNotPerInstance) {
  std::string d =
      "(define (domain c) (:requirements :typing :fluents)\n"
      " (:types o) (:predicates (on ?x - o))\n"
      " (:functions (x ?x - o))\n"
      " (:process p :parameters (?x - o) :precondition (and)\n"
      "  :effect (and (increase (x ?x) (* #t (x ?x) #t)) (on ?x))))\n";
  auto l = ground_text(d, "(define (problem q) (:domain c) (:objects a b c - o)\n"
                          " (:init (= (x a) 0) (= (x b) 0) (= (x c) 0)) (:goal (and)))");
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "continuous effect must be linear in #t (a rate times #t) in effect of process 'p'");
  EXPECT_EQ(e[1], "a process can only have continuous (#t) effects, in effect of process 'p'");
}

TEST(Ground, HashTOutsideARateIsToleratedAndReadsAsZero) {
  // Patty's delta encodings write #t in event conditions.
  std::string d =
      "(define (domain c) (:requirements :fluents)\n"
      " (:predicates (ticked)) (:functions (ck) (tk))\n"
      " (:process tick :parameters () :precondition (and) :effect (increase (ck) (* #t 1)))\n"
      " (:event tic :parameters () :precondition (= (ck) (+ (tk) #t))\n"
      "  :effect (and (ticked) (assign (tk) (ck)))))\n";
  auto l = ground_text(d, "(define (problem q) (:domain c) (:init (= (ck) 0) (= (tk) 0)) (:goal (ticked)))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  EXPECT_EQ(l.sink.warning_count(), 1u);
  EXPECT_EQ(l.sink.diagnostics()[0].message,
            "#t outside a continuous effect is read as 0 in precondition of event 'tic'");
  EXPECT_TRUE(l.sink.diagnostics()[0].tolerated);
  const Comparison& c = l.task->events[0].precondition.comparison;
  std::vector<double> values = {2.0, 2.0};
  EXPECT_DOUBLE_EQ(evaluate(c.rhs, EvalContext{values}), 2.0);
}

TEST(Ground, UntaggedDiscreteEffectOfADurativeActionIsAnError) {
  std::string d =
      "(define (domain c) (:requirements :durative-actions)\n"
      " (:predicates (p))\n"
      " (:durative-action a :parameters () :duration (= ?duration 1) :condition (and)\n"
      "  :effect (p)))\n";
  auto l = ground_text(d, "(define (problem q) (:domain c) (:init) (:goal (p)))");
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "a discrete effect of a durative action must be 'at start' or 'at end', in "
                  "effect of durative action 'a'");
}

const char* kGenerator =
    "(define (domain gen) (:requirements :typing :durative-actions :fluents :timed-initial-literals)\n"
    " (:types gen)\n"
    " (:predicates (idle ?g - gen) (ok))\n"
    " (:functions (fuel ?g - gen) (cap ?g - gen) (energy))\n"
    " (:durative-action burn :parameters (?g - gen)\n"
    "  :duration (and (>= ?duration 1) (<= ?duration (cap ?g)))\n"
    "  :condition (and (at start (idle ?g)) (over all (> (fuel ?g) 0)) (at end (ok)))\n"
    "  :effect (and (at start (not (idle ?g))) (at end (idle ?g))\n"
    "               (decrease (fuel ?g) (* #t 2))\n"
    "               (at end (increase (energy) (* ?duration 3))))))\n";

const char* kGeneratorProblem =
    "(define (problem p) (:domain gen) (:objects g1 g2 - gen)\n"
    " (:init (idle g1) (= (fuel g1) 10) (= (fuel g2) 5) (= (cap g1) 7) (= (cap g2) 8) (= (energy) 0)\n"
    "        (at 5 (ok)) (at 9 (not (ok))) (at 5 (= (energy) 1)))\n"
    " (:goal (> (energy) 20)))\n";

TEST(Ground, DurativeActionsAndTimedLiterals) {
  auto l = ground_text(kGenerator, kGeneratorProblem);
  ASSERT_TRUE(l.task) << (errors(l.sink).empty() ? "" : errors(l.sink)[0]);
  const Task& t = *l.task;
  // g2 is never idle: pruned by reachability.
  ASSERT_EQ(t.durative_actions.size(), 1u);
  const DurativeAction& d = t.durative_actions[0];
  EXPECT_EQ(d.name, "burn g1");
  ASSERT_EQ(d.duration.size(), 2u);
  EXPECT_EQ(d.duration[0].op, CmpOp::GE);
  EXPECT_EQ(d.duration[0].bound.code[0].value, 1.0);
  EXPECT_EQ(d.duration[1].op, CmpOp::LE);
  EXPECT_EQ(d.duration[1].bound.code[0].value, 7.0);  // static (cap g1) folded
  EXPECT_EQ(d.at_start.kind, Condition::Kind::ATOM);
  EXPECT_EQ(d.over_all.kind, Condition::Kind::COMPARE);
  EXPECT_EQ(d.at_end.atom, AtomId(atom_index(t, "ok")));
  ASSERT_EQ(d.start_effects.size(), 1u);
  EXPECT_EQ(d.start_effects[0].dels.size(), 1u);
  ASSERT_EQ(d.end_effects.size(), 1u);
  ASSERT_EQ(d.end_effects[0].numeric.size(), 1u);
  std::vector<double> values(t.numvar_names.size(), 0.0);
  EvalContext ctx{values, 0.0, 4.0};
  EXPECT_DOUBLE_EQ(evaluate(d.end_effects[0].numeric[0].value, ctx), 12.0);  // ?duration * 3
  ASSERT_EQ(d.continuous.size(), 1u);
  EXPECT_EQ(t.numvar_names[d.continuous[0].var.index()], "fuel g1");
  EXPECT_DOUBLE_EQ(evaluate(d.continuous[0].rate, ctx), -2.0);
  // Timed literals, grouped by time and sorted.
  ASSERT_EQ(t.timed_effects.size(), 2u);
  EXPECT_EQ(t.timed_effects[0].time, 5.0);
  EXPECT_EQ(t.timed_effects[0].effect.adds.size(), 1u);
  EXPECT_EQ(t.timed_effects[0].effect.numeric.size(), 1u);
  EXPECT_EQ(t.timed_effects[1].time, 9.0);
  EXPECT_EQ(t.timed_effects[1].effect.dels.size(), 1u);
}

TEST(Ground, DerivedPredicatesAndGlobalConstraints) {
  std::string d =
      "(define (domain dp) (:requirements :typing :derived-predicates :fluents)\n"
      " (:types room)\n"
      " (:predicates (lit ?r - room) (dark ?r - room) (door ?a ?b - room))\n"
      " (:functions (temp ?r - room))\n"
      " (:derived (dark ?r - room) (not (lit ?r)))\n"
      " (:action switch :parameters (?r - room) :precondition (dark ?r)\n"
      "  :effect (and (lit ?r) (increase (temp ?r) 1)))\n"
      " (:constraint warm :parameters (?r - room) :condition (<= (temp ?r) 30)))\n";
  auto l = ground_text(d,
                       "(define (problem q) (:domain dp) (:objects a b - room)\n"
                       " (:init (lit a) (= (temp a) 20) (= (temp b) 25)) (:goal (lit b)))\n");
  ASSERT_TRUE(l.task) << (errors(l.sink).empty() ? "" : errors(l.sink)[0]);
  const Task& t = *l.task;
  ASSERT_EQ(t.axioms.size(), 2u);
  EXPECT_TRUE(t.atom_is_derived[t.axioms[0].head.index()]);
  EXPECT_EQ(t.atom_names[t.axioms[0].head.index()], "dark a");
  EXPECT_EQ(t.axioms[0].body.kind, Condition::Kind::NOT_ATOM);
  EXPECT_EQ(t.actions.size(), 2u);
  EXPECT_EQ(t.global_constraints.size(), 2u);
}

TEST(Ground, GoalThatCanNeverHoldIsFalse) {
  auto l = ground_text(kRovers,
                       "(define (problem p) (:domain g) (:objects r1 - rover w1 w2 - waypoint)\n"
                       " (:init (at r1 w1) (= (energy r1) 1)) (:goal (visited w2)))\n");
  ASSERT_TRUE(l.task);
  EXPECT_EQ(l.task->goal.kind, Condition::Kind::FALSE);
  EXPECT_TRUE(l.task->actions.empty());
}

}  // namespace
}  // namespace pddl::core
