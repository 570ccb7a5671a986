// Fluent values the grounder diagnoses (issue #15, items 2 and 15; docs/semantics.md
// [UnassignedFluent]): an initial value that is not a number, a metric that can
// only be undefined, a fluent given two values, a fluent read with no value.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::ground_text;
using testing::messages;

const char* kPump =
    "(define (domain pump) (:requirements :fluents)\n"
    "(:predicates (done))\n"
    "(:functions (cost) (level) (rate))\n"
    "(:action fill :parameters () :precondition (and (not (done)) (>= (level) 0))\n"
    " :effect (and (done) (increase (cost) 3) (assign (level) (rate)))))\n";

std::string problem(const std::string& init, const std::string& metric = "(cost)") {
  return "(define (problem p) (:domain pump)\n(:init " + init + ")\n(:goal (done)) (:metric minimize " +
         metric + "))\n";
}

TEST(GroundValues, InitialValueThatIsNotANumberIsAnError) {
  auto l = ground_text(kPump, problem("(= (level) 0) (= (rate) (* 2 (/ 1 0))) (= (cost) 0)"));
  EXPECT_FALSE(l.task);
  EXPECT_EQ(messages(l.sink).back(),
            "problem.pddl:2:37: error: the initial value of (rate) is not a number: (/ 1 0) divides by zero");
  auto root = ground_text(kPump, problem("(= (level) 0) (= (rate) (sqrt -1)) (= (cost) 0)"));
  EXPECT_FALSE(root.task);
  EXPECT_EQ(messages(root.sink).back(),
            "problem.pddl:2:32: error: the initial value of (rate) is not a number: (sqrt -1) is the "
            "square root of a negative number");
}

TEST(GroundValues, MetricThatCanOnlyBeUndefinedIsAnError) {
  // (rate) has no value and no effect changes it.
  auto l = ground_text(kPump, problem("(= (level) 0) (= (cost) 0)", "(rate)"));
  EXPECT_FALSE(l.task);
  EXPECT_EQ(messages(l.sink).back(), "problem.pddl:3:34: error: the metric can only be undefined: "
                                     "(rate) has no value in :init and no effect gives it one");
  auto nan = ground_text(kPump, problem("(= (level) 0) (= (rate) 1) (= (cost) 0)", "(/ 0 0)"));
  EXPECT_FALSE(nan.task);
  EXPECT_EQ(messages(nan.sink).back(), "problem.pddl:3:34: error: the metric is not a number: (/ 0 0)");
}

TEST(GroundValues, CostCounterWithNoInitialValueStartsAtZero) {
  auto l = ground_text(kPump, problem("(= (level) 0) (= (rate) 1)"));
  ASSERT_TRUE(l.task) << messages(l.sink).back();
  EXPECT_EQ(messages(l.sink),
            (std::vector<std::string>{
                "problem.pddl:3:34: warning: (cost) has no value in :init; only increase and decrease "
                "change it and only the metric reads it, so it starts at 0, as VAL's increase reads an "
                "unassigned fluent"}));
  EXPECT_EQ(l.task->initial_values[static_cast<std::size_t>(testing::var_index(*l.task, "cost"))], 0.0);
}

TEST(GroundValues, FluentReadWithNoValueIsWarnedWhereItIsRead) {
  // (level) is read by the precondition and only assigned: undefined until
  // then. (rate) is static and has no value: undefined for good.
  auto l = ground_text(kPump, problem("(= (cost) 0)"));
  ASSERT_TRUE(l.task) << messages(l.sink).back();
  EXPECT_EQ(messages(l.sink),
            (std::vector<std::string>{
                "domain.pddl:4:66: warning: (level) has no value in :init; where it is read before an "
                "effect assigns it, a comparison that reads it is false and increase or decrease start it "
                "from 0, as VAL reads an unassigned fluent",
                "domain.pddl:5:58: warning: (rate) has no value in :init and no effect gives it one: a "
                "comparison that reads it is always false"}));
  EXPECT_TRUE(std::isnan(l.task->initial_values[static_cast<std::size_t>(testing::var_index(*l.task, "level"))]));
}

TEST(GroundValues, FluentWithNoValueThatNothingReadsIsNotWarned) {
  const std::string domain =
      "(define (domain d) (:requirements :fluents) (:predicates (done)) (:functions (x))\n"
      "(:action a :parameters () :precondition () :effect (and (done) (assign (x) 1))))\n";
  auto l = ground_text(domain, "(define (problem p) (:domain d) (:init) (:goal (done)))\n");
  ASSERT_TRUE(l.task);
  EXPECT_TRUE(messages(l.sink).empty()) << messages(l.sink).front();
}

TEST(GroundValues, ConflictingInitialValuesWarnAndTheLastCounts) {
  auto l = ground_text(kPump, problem("(= (level) 1) (= (rate) 1) (= (cost) 0) (= (level) 2) (= (rate) 1)"));
  ASSERT_TRUE(l.task);
  EXPECT_EQ(messages(l.sink),
            (std::vector<std::string>{"problem.pddl:2:48: warning: (level) is given a value twice in :init: "
                                      "1 at line 2, then 2; the last one counts, as in VAL"}));
  EXPECT_EQ(l.task->initial_values[static_cast<std::size_t>(testing::var_index(*l.task, "level"))], 2.0);
}

}  // namespace
}  // namespace pddl::core
