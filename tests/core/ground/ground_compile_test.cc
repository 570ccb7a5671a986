// Compiled conditions (NNF) and numeric expressions: the structure the
// grounder produces, and agreement of its evaluation with values computed by
// hand over every combination of the inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/task/expression.h"
#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::atom_index;
using testing::errors;
using testing::ground_text;
using testing::var_index;

// One action `a` with the given precondition and effect over p, q, r ?o, x, y, z.
testing::Loaded ground_action(const std::string& pre, const std::string& eff = "(and)") {
  std::string d =
      "(define (domain n) (:requirements :typing :adl :fluents)\n"
      " (:types obj)\n"
      " (:predicates (p) (q) (r ?o - obj) (s ?o - obj))\n"
      " (:functions (x) (y) (z) (k))\n"
      " (:action a :parameters () :precondition " + pre + " :effect " + eff + ")\n"
      // Make p, q, r changeable (not static) and x, y, z too.
      " (:action touch :parameters (?o - obj) :precondition (and)\n"
      "  :effect (and (p) (q) (r ?o) (not (p)) (not (q)) (not (r ?o))\n"
      "               (assign (x) 0) (assign (y) 0) (assign (z) 0))))\n";
  std::string p =
      "(define (problem n1) (:domain n) (:objects o1 o2 - obj)\n"
      " (:init (s o1) (= (k) 2) (= (x) 0) (= (y) 0) (= (z) 0)) (:goal (and)))\n";
  return ground_text(d, p);
}

const Condition& precondition_of_a(const testing::Loaded& l) {
  return l.task->actions[static_cast<std::size_t>(testing::index_of(l.task->actions, "a"))]
      .precondition;
}

TEST(Compile, NegationIsPushedToAtomsAndComparisons) {
  auto l = ground_action("(not (and (p) (or (q) (< (x) 3))))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  const Condition& c = precondition_of_a(l);
  // (or (not p) (and (not q) (>= x 3)))
  ASSERT_EQ(c.kind, Condition::Kind::OR);
  ASSERT_EQ(c.kids.size(), 2u);
  EXPECT_EQ(c.kids[0].kind, Condition::Kind::NOT_ATOM);
  ASSERT_EQ(c.kids[1].kind, Condition::Kind::AND);
  EXPECT_EQ(c.kids[1].kids[0].kind, Condition::Kind::NOT_ATOM);
  EXPECT_EQ(c.kids[1].kids[1].comparison.op, CmpOp::GE);
  int p = atom_index(t, "p"), q = atom_index(t, "q"), x = var_index(t, "x");
  for (int bits = 0; bits < 4; ++bits) {
    for (double xv : {2.0, 3.0, 4.0}) {
      std::vector<bool> atoms(t.atom_names.size(), false);
      atoms[static_cast<std::size_t>(p)] = bits & 1;
      atoms[static_cast<std::size_t>(q)] = bits & 2;
      std::vector<double> values(t.numvar_names.size(), 0.0);
      values[static_cast<std::size_t>(x)] = xv;
      bool expected = !((bits & 1) && ((bits & 2) || xv < 3));
      EXPECT_EQ(holds(c, atoms, EvalContext{values}), expected) << bits << " " << xv;
    }
  }
}

TEST(Compile, ImplyAndNegatedImply) {
  auto l = ground_action("(and (imply (p) (> (x) 1)) (not (imply (q) (<= (y) 0))))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  const Condition& c = precondition_of_a(l);
  int p = atom_index(t, "p"), q = atom_index(t, "q");
  int x = var_index(t, "x"), y = var_index(t, "y");
  for (int bits = 0; bits < 4; ++bits) {
    for (double v : {0.0, 1.0, 2.0}) {
      std::vector<bool> atoms(t.atom_names.size(), false);
      atoms[static_cast<std::size_t>(p)] = bits & 1;
      atoms[static_cast<std::size_t>(q)] = bits & 2;
      std::vector<double> values(t.numvar_names.size(), 0.0);
      values[static_cast<std::size_t>(x)] = v;
      values[static_cast<std::size_t>(y)] = v;
      bool expected = (!(bits & 1) || v > 1) && ((bits & 2) && !(v <= 0));
      EXPECT_EQ(holds(c, atoms, EvalContext{values}), expected) << bits << " " << v;
    }
  }
}

TEST(Compile, QuantifiersExpandOverObjectsAndStaticsFold) {
  // (s ?o) is static (true for o1 only), so the exists keeps only (r o1).
  auto l = ground_action("(and (forall (?o - obj) (not (r ?o))) (exists (?o - obj) (and (s ?o) (r ?o))))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  const Condition& c = precondition_of_a(l);
  ASSERT_EQ(c.kind, Condition::Kind::AND);
  ASSERT_EQ(c.kids.size(), 3u);
  EXPECT_EQ(c.kids[0].kind, Condition::Kind::NOT_ATOM);
  EXPECT_EQ(c.kids[0].atom, AtomId(atom_index(t, "r o1")));
  EXPECT_EQ(c.kids[1].atom, AtomId(atom_index(t, "r o2")));
  EXPECT_EQ(c.kids[2].kind, Condition::Kind::ATOM);
  EXPECT_EQ(c.kids[2].atom, AtomId(atom_index(t, "r o1")));
}

TEST(Compile, ObjectEqualityIsDecidedAtGrounding) {
  auto l = ground_action("(and (forall (?a ?b - obj) (or (= ?a ?b) (r ?a))))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  // Pairs (o1,o2) and (o2,o1) remain: (r o1) and (r o2); pairs (o1,o1), (o2,o2) vanish.
  const Condition& c = precondition_of_a(l);
  ASSERT_EQ(c.kind, Condition::Kind::AND);
  ASSERT_EQ(c.kids.size(), 2u);
  EXPECT_EQ(c.kids[0].atom, AtomId(atom_index(t, "r o1")));
  EXPECT_EQ(c.kids[1].atom, AtomId(atom_index(t, "r o2")));
}

TEST(Compile, StaticFalseConditionRemovesTheAction) {
  auto l = ground_action("(and (p) (> (k) 5))");
  ASSERT_TRUE(l.task);
  EXPECT_EQ(testing::index_of(l.task->actions, "a"), -1);
}

TEST(Compile, ArithmeticMatchesHandComputedValues) {
  auto l = ground_action(
      "(and)",
      "(and (assign (z) (+ (* 2 (x)) (/ (y) 4) (- (^ (x) 2)) (sqrt (y)) (max (x) (y) 1)"
      "                    (min (x) (y)) (abs (- (x) (y))) (- (x) (y)) (* (k) 3)))"
      "     (increase (x) (+ (exp 0) (log 1) (sin 0) (cos 0) (tan 0) (atan2 0 1) (* (k) (k)))))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  const Action& a = t.actions[static_cast<std::size_t>(testing::index_of(t.actions, "a"))];
  ASSERT_EQ(a.effects.size(), 1u);
  ASSERT_EQ(a.effects[0].numeric.size(), 2u);
  const NumExpr& z = a.effects[0].numeric[0].value;
  const NumExpr& inc = a.effects[0].numeric[1].value;
  // The constant part folds to one number: 1 + 0 + 0 + 1 + 0 + 0 + 4.
  ASSERT_TRUE(inc.is_constant());
  EXPECT_DOUBLE_EQ(inc.code[0].value, 6.0);
  for (double xv : {-1.5, 0.0, 3.0}) {
    for (double yv : {0.0, 16.0, 2.25}) {
      std::vector<double> values(t.numvar_names.size(), 0.0);
      values[static_cast<std::size_t>(var_index(t, "x"))] = xv;
      values[static_cast<std::size_t>(var_index(t, "y"))] = yv;
      double expected = 2 * xv + yv / 4 - xv * xv + std::sqrt(yv) + std::max({xv, yv, 1.0}) +
                        std::min(xv, yv) + std::fabs(xv - yv) + (xv - yv) + 6.0;
      EXPECT_DOUBLE_EQ(evaluate(z, EvalContext{values}), expected) << xv << " " << yv;
    }
  }
}

TEST(Compile, NegatedComparisonsFlipTheOperator) {
  auto l = ground_action("(and (not (< (x) 1)) (not (<= (x) 2)) (not (= (x) 3)) (not (>= (x) 4)) (not (> (x) 5)))");
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Condition& c = precondition_of_a(l);
  ASSERT_EQ(c.kids.size(), 5u);
  std::vector<CmpOp> ops;
  for (const Condition& k : c.kids) ops.push_back(k.comparison.op);
  EXPECT_EQ(ops, (std::vector<CmpOp>{CmpOp::GE, CmpOp::GT, CmpOp::NE, CmpOp::LT, CmpOp::LE}));
}

}  // namespace
}  // namespace pddl::core
