// The lenient reading (issue #12): what ENHSP reads and the corpus has is
// accepted with a located "(tolerated)" warning that says what was assumed,
// and --strict keeps the error it always gave. Each case is tested both ways.
#include <gtest/gtest.h>

#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::ground_text;
using testing::messages;

std::vector<std::string> check(const std::string& domain, const std::string& problem, bool strict) {
  DiagnosticSink sink(strict);
  ast::File d = parse_text(domain, "d.pddl", sink);
  ast::File p = parse_text(problem, "p.pddl", sink);
  if (d.domains.empty() || p.problems.empty()) return messages(sink);
  typecheck(d.domains[0], &p.problems[0], sink);
  return messages(sink);
}

// descent--patty's delta encoding: the goal says (not (crashed)), which no
// file declares and nothing asserts.
const char* kCrashDomain =
    "(define (domain lander) (:requirements :typing)\n"
    "(:types site)\n"
    "(:predicates (landed))\n"
    "(:action land :parameters (?s - site) :precondition (clear ?s) :effect (landed)))\n";
const char* kCrashProblem =
    "(define (problem p) (:domain lander) (:objects s1 - site)\n"
    "(:init (clear s1)) (:goal (and (landed) (not (crashed)))))\n";

TEST(Lenient, UndeclaredPredicateIsDeclaredFromItsFirstUse) {
  auto m = check(kCrashDomain, kCrashProblem, false);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:4:53: warning: unknown predicate 'clear' in precondition of action 'land'; "
                  "declared from this use as (clear site), false wherever nothing makes it true (tolerated)");
  EXPECT_EQ(m[1], "p.pddl:2:46: warning: unknown predicate 'crashed' in goal; declared from this use "
                  "as (crashed), false wherever nothing makes it true (tolerated)");
}

TEST(Lenient, UndeclaredPredicateIsAnErrorUnderStrict) {
  auto m = check(kCrashDomain, kCrashProblem, true);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "d.pddl:4:53: error: unknown predicate 'clear' in precondition of action 'land'");
  EXPECT_EQ(m[1], "p.pddl:2:8: error: undeclared predicate 'clear' in init is ignored");
  EXPECT_EQ(m[2], "p.pddl:2:46: error: unknown predicate 'crashed' in goal");
}

TEST(Lenient, UndeclaredPredicateNeverAssertedIsFalse) {
  auto l = ground_text(kCrashDomain, kCrashProblem);
  ASSERT_TRUE(l.task) << messages(l.sink).back();
  // (not (crashed)) is true everywhere and drops out; (clear s1) is a fact
  // of :init, so `land s1` is applicable.
  ASSERT_EQ(l.task->goal.kind, Condition::Kind::ATOM);
  EXPECT_EQ(l.task->atom_names[l.task->goal.atom.index()], "landed");
  ASSERT_EQ(l.task->actions.size(), 1u);
  EXPECT_EQ(l.task->actions[0].precondition.kind, Condition::Kind::TRUE);

  auto crashed = ground_text(kCrashDomain,
                             "(define (problem p) (:domain lander) (:objects s1 - site)\n"
                             "(:init) (:goal (crashed)))\n");
  ASSERT_TRUE(crashed.task);
  EXPECT_EQ(crashed.task->goal.kind, Condition::Kind::FALSE);
}

// utc2--patty: (time) is increased by a process and read by the goal, and
// never declared.
const char* kTimeDomain =
    "(define (domain clocked) (:requirements :fluents :continuous-effects)\n"
    "(:predicates (on))\n"
    "(:process handle_time :parameters () :precondition (on) :effect (increase (time) (* #t 1))))\n";
const char* kTimeProblem =
    "(define (problem p) (:domain clocked) (:init (on) (= (time) 0)) (:goal (>= (time) 5)))\n";

TEST(Lenient, UndeclaredFunctionIsDeclaredFromItsFirstUse) {
  auto m = check(kTimeDomain, kTimeProblem, false);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:3:75: warning: unknown function 'time' in effect of process 'handle_time'; "
                  "declared from this use as (time) (tolerated)");
  auto l = ground_text(kTimeDomain, kTimeProblem);
  ASSERT_TRUE(l.task);
  EXPECT_EQ(l.task->numvar_names, (std::vector<std::string>{"time"}));
  EXPECT_EQ(l.task->initial_values, (std::vector<double>{0.0}));
}

TEST(Lenient, UndeclaredFunctionIsAnErrorUnderStrict) {
  auto m = check(kTimeDomain, kTimeProblem, true);
  ASSERT_GE(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:3:75: error: unknown function 'time' in effect of process 'handle_time'");
}

// medication: (min-check-passed) is a fact of :init and a goal, declared nowhere.
TEST(Lenient, UndeclaredFactOfInitThatTheGoalReadsIsKept) {
  const std::string domain =
      "(define (domain m) (:requirements :strips) (:predicates (p))\n"
      "(:action a :parameters () :precondition () :effect (p)))\n";
  const std::string problem =
      "(define (problem q) (:domain m) (:init (checked) (other)) (:goal (and (p) (checked))))\n";
  auto m = check(domain, problem, false);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "p.pddl:1:40: warning: unknown predicate 'checked' in init; declared from this use "
                  "as (checked), false wherever nothing makes it true (tolerated)");
  EXPECT_EQ(m[1], "p.pddl:1:50: warning: undeclared predicate 'other' in init is ignored");
  auto l = ground_text(domain, problem);
  ASSERT_TRUE(l.task);
  // (checked) holds initially and nothing changes it: the goal is (p).
  ASSERT_EQ(l.task->goal.kind, Condition::Kind::ATOM);
  EXPECT_EQ(l.task->atom_names[l.task->goal.atom.index()], "p");
}

const char* kTypedDomain =
    "(define (domain t) (:requirements :typing)\n"
    "(:types vehicle place)\n"
    "(:predicates (at ?v - vehicle ?p - place))\n"
    "(:action a :parameters (?v - vehicle ?p - place) :precondition (at ?p ?v) :effect (and)))\n";
const char* kTypedProblem =
    "(define (problem q) (:domain t) (:objects r - vehicle w - place)\n"
    "(:init (at w r)) (:goal (at r w)))\n";

TEST(Lenient, MistypedArgumentIsReadAsWritten) {
  auto m = check(kTypedDomain, kTypedProblem, false);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], "d.pddl:4:68: warning: argument 1 of predicate 'at' expects type 'vehicle' but variable "
                  "'?p' has type 'place' in precondition of action 'a'; read as written (tolerated)");
  EXPECT_EQ(m[3], "p.pddl:2:14: warning: argument 2 of predicate 'at' expects type 'place' but 'r' has "
                  "type 'vehicle' in init; read as written (tolerated)");
  // The atom as written exists: the action instance reads (at w r).
  auto l = ground_text(kTypedDomain, kTypedProblem);
  ASSERT_TRUE(l.task);
  ASSERT_EQ(l.task->actions.size(), 1u);
  EXPECT_EQ(l.task->actions[0].name, "a r w");
}

TEST(Lenient, MistypedArgumentIsAnErrorUnderStrict) {
  auto m = check(kTypedDomain, kTypedProblem, true);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], "d.pddl:4:68: error: argument 1 of predicate 'at' expects type 'vehicle' but variable "
                  "'?p' has type 'place' in precondition of action 'a'");
}

// [DuplicateDeclaration] linear-car-simple--patty declares (d) and (D), (a)
// and (A): one name each in case-insensitive PDDL, and VAL reads them so.
const char* kTwiceDomain =
    "(define (domain car) (:requirements :fluents)\n"
    "(:predicates (on ?x) (ON ?y))\n"
    "(:functions (d) (v) (D))\n"
    "(:action go :parameters () :precondition (> (D) 0) :effect (increase (d) 1)))\n";
const char* kTwiceProblem =
    "(define (problem p) (:domain car) (:init (= (d) 0) (= (D) 2)) (:goal (>= (d) 3)))\n";

TEST(Lenient, DuplicateDeclaration) {
  auto m = check(kTwiceDomain, kTwiceProblem, false);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:2:23: warning: duplicate predicate 'on' (first at line 2): names are "
                  "case-insensitive, so this declares the same predicate again; read as one (tolerated)");
  EXPECT_EQ(m[1], "d.pddl:3:22: warning: duplicate function 'd' (first at line 3): names are "
                  "case-insensitive, so this declares the same function again; read as one (tolerated)");
  auto l = ground_text(kTwiceDomain, kTwiceProblem);
  ASSERT_TRUE(l.task) << messages(l.sink).back();
  // One fluent d, given 0 then 2 in :init: the last value holds.
  EXPECT_EQ(l.task->numvar_names, (std::vector<std::string>{"d"}));
  EXPECT_EQ(l.task->initial_values, (std::vector<double>{2.0}));
}

TEST(Lenient, DuplicateDeclarationIsAnErrorUnderStrict) {
  auto m = check(kTwiceDomain, kTwiceProblem, true);
  ASSERT_GE(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:2:23: error: duplicate predicate 'on' (first at line 2)");
}

TEST(Lenient, DuplicateDeclarationWithAnotherSignatureIsAnError) {
  auto m = check("(define (domain car) (:requirements :fluents) (:functions (f) (F ?x)))\n",
                 "(define (problem p) (:domain car) (:init) (:goal (and)))\n", false);
  ASSERT_GE(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:1:64: error: duplicate function 'f' with another signature (first at line 1)");
}

}  // namespace
}  // namespace pddl::core
