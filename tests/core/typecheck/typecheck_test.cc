// Type checking: each kind of mistake gives one located, exact message, and
// several mistakes in one file are all reported.
#include <gtest/gtest.h>

#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::messages;

// Checks `domain` (and `problem`, when not empty) and returns every diagnostic.
// `strict`: as with --strict (tolerated input is an error).
std::vector<std::string> check(const std::string& domain, const std::string& problem = "",
                               bool strict = false) {
  DiagnosticSink sink(strict);
  ast::File d = parse_text(domain, "d.pddl", sink);
  ast::File p;
  if (!problem.empty()) p = parse_text(problem, "p.pddl", sink);
  EXPECT_FALSE(d.domains.empty());
  if (d.domains.empty()) return messages(sink);
  typecheck(d.domains[0], p.problems.empty() ? nullptr : &p.problems[0], sink);
  return messages(sink);
}

const char* kHeader = "(define (domain t) (:requirements :typing :fluents)\n";

TEST(TypeCheck, CleanDomainAndProblemGiveNoDiagnostics) {
  auto m = check(std::string(kHeader) +
                     "(:types rover waypoint - object)\n"
                     "(:predicates (at ?r - rover ?w - waypoint))\n"
                     "(:functions (energy ?r - rover))\n"
                     "(:action go :parameters (?r - rover ?a ?b - waypoint)\n"
                     " :precondition (and (at ?r ?a) (> (energy ?r) 1) (not (= ?a ?b)))\n"
                     " :effect (and (not (at ?r ?a)) (at ?r ?b) (decrease (energy ?r) 1))))\n",
                 "(define (problem p) (:domain t) (:objects r1 - rover w1 w2 - waypoint)\n"
                 "(:init (at r1 w1) (= (energy r1) 5)) (:goal (at r1 w2)))\n");
  EXPECT_TRUE(m.empty()) << m[0];
}

// Under --strict (the lenient reading is in lenient_test.cc).
TEST(TypeCheck, UnknownPredicateInEventPrecondition) {
  auto m = check(std::string(kHeader) +
                 "(:predicates (on))\n"
                 "(:event fall :parameters () :precondition (at) :effect (not (on))))\n", "", true);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:3:43: error: unknown predicate 'at' in precondition of event 'fall'");
}

TEST(TypeCheck, UnknownAndDuplicateTypes) {
  auto m = check(std::string(kHeader) +
                 "(:types a b - object a - object)\n"
                 "(:predicates (p ?x - c)))\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:2:22: error: duplicate type 'a'");
  EXPECT_EQ(m[1], "d.pddl:3:17: error: unknown type 'c' in predicate 'p'");
}

// Issue #15, item 14: a type that is its own ancestor has no place in the
// hierarchy (it was accepted silently).
TEST(TypeCheck, CyclicTypesAreAnError) {
  auto m = check(std::string(kHeader) +
                 "(:types tank - vessel vessel - tank pump - object)\n"
                 "(:predicates (full ?t - tank)))\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:2:9: error: type 'tank' is its own ancestor: tank - vessel - tank");
  auto three = check(std::string(kHeader) + "(:types a - b b - c c - a))\n");
  ASSERT_EQ(three.size(), 1u);
  EXPECT_EQ(three[0], "d.pddl:2:9: error: type 'a' is its own ancestor: a - b - c - a");
}

TEST(TypeCheck, TypeDeclaredAsItsOwnSubtypeIsAnError) {
  auto m = check(std::string(kHeader) + "(:types tank - tank))\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:2:9: error: type 'tank' is declared as a subtype of itself");
}

TEST(TypeCheck, DuplicatePredicatesFunctionsConstantsAndObjects) {
  auto m = check(std::string(kHeader) +
                     "(:constants k k - object)\n"
                     "(:predicates (p) (p))\n"
                     "(:functions (f) (f)))\n",
                 "(define (problem q) (:domain t) (:objects o o))\n", true);
  // Under --strict; the lenient reading tolerates the predicate and the
  // function ([DuplicateDeclaration], lenient_test.cc).
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], "d.pddl:2:15: error: duplicate constant 'k'");
  EXPECT_EQ(m[1], "d.pddl:3:19: error: duplicate predicate 'p' (first at line 3)");
  EXPECT_EQ(m[2], "d.pddl:4:18: error: duplicate function 'f' (first at line 4)");
  EXPECT_EQ(m[3], "p.pddl:1:45: error: duplicate object 'o'");
}

TEST(TypeCheck, WrongArityOfPredicateAndFunction) {
  auto m = check(std::string(kHeader) +
                 "(:predicates (p ?x))\n"
                 "(:functions (f ?x))\n"
                 "(:action a :parameters (?x) :precondition (and (p ?x ?x) (> (f) 0))\n"
                 " :effect (p ?x)))\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:4:48: error: predicate 'p' takes 1 argument but 2 given in "
                  "precondition of action 'a'");
  EXPECT_EQ(m[1], "d.pddl:4:61: error: function 'f' takes 1 argument but 0 given in "
                  "precondition of action 'a'");
}

TEST(TypeCheck, VariableOutsideItsScope) {
  auto m = check(std::string(kHeader) +
                 "(:predicates (p ?x) (q ?x))\n"
                 "(:action a :parameters (?x)\n"
                 " :precondition (and (exists (?y) (p ?y)) (q ?y))\n"
                 " :effect (p ?z)))\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:4:45: error: unknown variable '?y' in precondition of action 'a'");
  EXPECT_EQ(m[1], "d.pddl:5:13: error: unknown variable '?z' in effect of action 'a'");
}

// Under --strict, as the next two (lenient_test.cc has the lenient reading).
TEST(TypeCheck, ObjectOfTheWrongType) {
  auto m = check(std::string(kHeader) +
                     "(:types vehicle place - object rover - vehicle)\n"
                     "(:predicates (at ?v - vehicle ?p - place) (home ?p - (either place rover))))\n",
                 "(define (problem q) (:domain t) (:objects r - rover w - place)\n"
                 "(:init (at r w) (at w r) (home r) (home w)) (:goal (at r w)))\n", true);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "p.pddl:2:21: error: argument 1 of predicate 'at' expects type 'vehicle' but "
                  "'w' has type 'place' in init");
  EXPECT_EQ(m[1], "p.pddl:2:23: error: argument 2 of predicate 'at' expects type 'place' but "
                  "'r' has type 'rover' in init");
}

TEST(TypeCheck, VariableOfADisjointType) {
  // A parameter wider than the predicate's type is fine (the grounder simply
  // finds no atom for the wrong objects); a disjoint one is a mistake.
  auto m = check(std::string(kHeader) +
                 "(:types vehicle place - object rover - vehicle)\n"
                 "(:predicates (at ?v - rover))\n"
                 "(:action a :parameters (?v - vehicle ?p - place) :precondition (at ?v)\n"
                 " :effect (at ?p)))\n", "", true);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:5:14: error: argument 1 of predicate 'at' expects type 'rover' but "
                  "variable '?p' has type 'place' in effect of action 'a'");
}

TEST(TypeCheck, UnknownFunctionsAndObjectsAsNumbers) {
  auto m = check(std::string(kHeader) +
                 "(:constants c)\n"
                 "(:functions (x))\n"
                 "(:process p :parameters (?o) :precondition (> (y) c)\n"
                 " :effect (increase (x) (* #t (sqrt 1 2)))))\n", "", true);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "d.pddl:4:47: error: unknown function 'y' in precondition of process 'p'");
  EXPECT_EQ(m[1], "d.pddl:4:51: error: object 'c' used as a number in precondition of process 'p'");
  EXPECT_EQ(m[2], "d.pddl:5:30: error: 'sqrt' takes 1 argument but 2 given in effect of process 'p'");
}

TEST(TypeCheck, BareZeroAryFluentIsTolerated) {
  auto m = check(std::string(kHeader) +
                 "(:functions (soc) (x))\n"
                 "(:action a :parameters () :precondition (> soc 1) :effect (increase (x) soc)))\n");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "d.pddl:3:44: warning: bare fluent name 'soc' (write '(soc)') in precondition "
                  "of action 'a'");
  EXPECT_EQ(m[1], "d.pddl:3:73: warning: bare fluent name 'soc' (write '(soc)') in effect of "
                  "action 'a'");

  DiagnosticSink strict(true);
  ast::File f = parse_text(std::string(kHeader) + "(:functions (soc))\n"
                           "(:action a :parameters () :precondition (> soc 1) :effect (and)))\n",
                           "d.pddl", strict);
  typecheck(f.domains[0], nullptr, strict);
  EXPECT_TRUE(strict.has_errors());
}

TEST(TypeCheck, DomainNameMismatchIsTolerated) {
  auto m = check(std::string(kHeader) + "(:predicates (p)))\n",
                 "(define (problem q) (:domain other) (:init) (:goal (p)))\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find("warning:"), std::string::npos) << m[0];
  EXPECT_NE(m[0].find("'other'"), std::string::npos) << m[0];
}

TEST(TypeCheck, UndeclaredSymbolsInInitAreToleratedAndAliasesResolve) {
  auto m = check(std::string(kHeader) +
                     "(:predicates (p)) (:functions (air-flow))\n"
                     "(:action a :parameters () :precondition (> (air_flow) 0) :effect (p)))\n",
                 "(define (problem q) (:domain t) (:init (extra) (= (uptime) 1) (= (air-flow) 2))\n"
                 " (:goal (p)))\n");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "d.pddl:3:44: warning: function 'air_flow' is declared as 'air-flow'");
  EXPECT_EQ(m[1], "p.pddl:1:40: warning: undeclared predicate 'extra' in init is ignored");
  EXPECT_EQ(m[2], "p.pddl:1:51: warning: undeclared function 'uptime' in init is ignored");
}

TEST(TypeCheck, ProblemObjectsAreNotVisibleInTheDomain) {
  auto m = check(std::string(kHeader) +
                     "(:predicates (p ?x))\n"
                     "(:action a :parameters () :precondition (p o1) :effect (and)))\n",
                 "(define (problem q) (:domain t) (:objects o1) (:init) (:goal (p o1)))\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:3:44: error: unknown object 'o1' in precondition of action 'a'");
}

TEST(TypeCheck, ObjectEqualityAndNumericComparison) {
  auto m = check(std::string(kHeader) +
                 "(:functions (f))\n"
                 "(:action a :parameters (?x ?y) :precondition (and (= ?x ?y) (= (f) 2) (= ?x (f)))\n"
                 " :effect (and)))\n");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "d.pddl:3:71: error: '=' compares an object with a number in precondition of "
                  "action 'a'");
}

TEST(TypeCheck, DerivedPredicatesAndDurativeTags) {
  auto m = check(std::string(kHeader) +
                 "(:predicates (p) (d))\n"
                 "(:derived (d) (p))\n"
                 "(:derived (e) (p))\n"
                 "(:action a :parameters () :precondition (at start (p)) :effect (d)))\n");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "d.pddl:4:11: error: derived predicate 'e' is not declared in :predicates");
  EXPECT_EQ(m[1], "d.pddl:5:41: error: 'at start' is not allowed here, in precondition of action 'a'");
  EXPECT_EQ(m[2], "d.pddl:5:64: error: derived predicate 'd' cannot be changed in effect of "
                  "action 'a'");
}

TEST(TypeCheck, SymbolTableResolvesTypesAndObjects) {
  DiagnosticSink sink;
  ast::File d = parse_text(std::string(kHeader) +
                               "(:types vehicle - object rover truck - vehicle place)\n"
                               "(:constants depot - place)\n"
                               "(:predicates (at ?v - vehicle ?p - place))\n"
                               "(:external-functions (:library \"lib\") (g ?a ?b - number)))\n",
                           "d.pddl", sink);
  ast::File p = parse_text("(define (problem q) (:domain t) (:objects r1 r2 - rover t1 - truck "
                           "w - place) (:init) (:goal (and)))\n",
                           "p.pddl", sink);
  SymbolTable s = typecheck(d.domains[0], &p.problems[0], sink);
  ASSERT_FALSE(sink.has_errors()) << messages(sink)[0];
  EXPECT_EQ(s.constant_count, 1u);
  EXPECT_EQ(s.object_names, (std::vector<std::string>{"depot", "r1", "r2", "t1", "w"}));
  auto vehicle = *s.type_id("vehicle");
  auto place = *s.type_id("place");
  EXPECT_EQ(s.objects_of({vehicle}), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.objects_of({place}), (std::vector<int>{0, 4}));
  EXPECT_EQ(s.objects_of({*s.type_id("truck"), place}), (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(s.classify_apply("g"), ApplyKind::EXTERNAL);
  EXPECT_EQ(s.classify_apply("sqrt"), ApplyKind::BUILTIN);
  EXPECT_EQ(s.classify_apply("total-time"), ApplyKind::TOTAL_TIME);
  EXPECT_EQ(s.classify_apply("nope"), ApplyKind::UNKNOWN);
  EXPECT_EQ(s.externals.at(0).arity, 2);
  EXPECT_EQ(s.externals.at(0).library, "lib");
}

}  // namespace
}  // namespace pddl::core
