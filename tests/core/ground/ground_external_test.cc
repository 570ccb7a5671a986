// External numeric functions: finding and binding a library through the C
// ABI, calling it from compiled expressions, and the load-time errors.
#include <gtest/gtest.h>

#include "core/task/expression.h"
#include "core/ground/external.h"
#include "tests/core/ground/ground_test_util.h"

namespace pddl::core {
namespace {

using testing::errors;
using testing::ground_text;

std::string domain_with(const std::string& library, const std::string& functions) {
  return "(define (domain e) (:requirements :fluents)\n"
         " (:functions (x) (y))\n"
         " (:external-functions (:library \"" + library + "\") " + functions + ")\n"
         " (:action a :parameters () :precondition (< (weighted-sum (x) (y)) 100)\n"
         "  :effect (and (increase (x) 1) (assign (y) (weighted-sum (x) (+ (y) 1))))))\n";
}

const char* kProblem =
    "(define (problem p) (:domain e) (:init (= (x) 1) (= (y) 2)) (:goal (> (y) 50)))\n";

GroundOptions test_dirs() {
  GroundOptions o;
  o.external_dirs = {PDDL_EXT_TEST_DIR};
  o.use_environment = false;
  return o;
}

TEST(External, BindsAndCallsThroughTheCAbi) {
  auto l = ground_text(domain_with("pddl_ext_test", "(weighted-sum ?a ?b - number)"), kProblem,
                       test_dirs());
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  const Task& t = *l.task;
  ASSERT_EQ(t.externals.size(), 1u);
  EXPECT_EQ(t.externals[0].name, "weighted-sum");
  EXPECT_EQ(t.externals[0].arity, 2);
  EXPECT_EQ(t.library_handles.size(), 1u);
  const NumExpr& v = t.actions[0].effects[0].numeric[1].value;
  EXPECT_EQ(v.code.back().op, Op::EXTERNAL);
  std::vector<double> values = {1.0, 2.0};  // x, y
  EvalContext ctx{values, 0.0, 0.0, &t.externals};
  EXPECT_DOUBLE_EQ(evaluate(v, ctx), 2 * 1.0 + 3 * 3.0);
  const Comparison& c = t.actions[0].precondition.comparison;
  EXPECT_DOUBLE_EQ(evaluate(c.lhs, ctx), 2 * 1.0 + 3 * 2.0);
}

TEST(External, LibraryByPathAndSeveralFunctions) {
  std::string path = std::string(PDDL_EXT_TEST_DIR) + "/libpddl_ext_test.so";
  auto l = ground_text(domain_with(path, "(weighted-sum ?a ?b - number) (count-args ?a ?b ?c - number)"),
                       kProblem, GroundOptions{});
  ASSERT_TRUE(l.task) << errors(l.sink).at(0);
  ASSERT_EQ(l.task->externals.size(), 2u);
  double args[3] = {0, 0, 0};
  EXPECT_EQ(l.task->externals[1].fn(args, 3), 3.0);
}

TEST(External, MissingLibraryIsALocatedError) {
  auto l = ground_text(domain_with("no_such_lib", "(weighted-sum ?a ?b - number)"), kProblem,
                       test_dirs());
  EXPECT_FALSE(l.task);
  ASSERT_EQ(l.sink.error_count(), 1u);
  std::string m = format_diagnostic(l.sink.diagnostics().back());
  EXPECT_EQ(m.rfind("domain.pddl:3:", 0), 0u) << m;
  EXPECT_NE(m.find("error: cannot find external library 'no_such_lib' (tried: " +
                   std::string(PDDL_EXT_TEST_DIR) + "/libno_such_lib.so, "),
            std::string::npos)
      << m;
}

TEST(External, MissingSymbolIsALocatedError) {
  auto l = ground_text(domain_with("pddl_ext_test", "(weighted-sum ?a ?b - number) (no-such-fn ?a - number)"),
                       kProblem, test_dirs());
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "external library '" + std::string(PDDL_EXT_TEST_DIR) +
                      "/libpddl_ext_test.so' has no symbol 'pddl_ext_no_such_fn' for function "
                      "'no-such-fn'");
}

TEST(External, WrongAbiVersionIsAnError) {
  auto l = ground_text(domain_with("pddl_ext_badabi", "(weighted-sum ?a ?b - number)"), kProblem,
                       test_dirs());
  EXPECT_FALSE(l.task);
  auto e = errors(l.sink);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("is written for ABI version 99, expected 1"), std::string::npos) << e[0];
}

TEST(External, SearchOrderAndNames) {
  ExternalSearch s{{"/flag"}, "/domain/dir", false};
  EXPECT_EQ(external_search_dirs(s)[0], "/flag");
  EXPECT_EQ(external_search_dirs(s)[1], "/domain/dir");
  EXPECT_EQ(external_library_file_names("rp"), (std::vector<std::string>{"librp.so", "rp.so", "rp"}));
  EXPECT_EQ(external_symbol_name("engine-power"), "pddl_ext_engine_power");
  EXPECT_EQ(external_symbol_name("rover.power"), "pddl_ext_rover_power");
}

TEST(External, WrongArityIsATypeError) {
  DiagnosticSink sink;
  ast::File d = parse_text(domain_with("x", "(weighted-sum ?a - number)"), "d.pddl", sink);
  ASSERT_FALSE(d.domains.empty());
  typecheck(d.domains[0], nullptr, sink);
  auto e = errors(sink);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "external function 'weighted-sum' takes 1 argument but 2 given in precondition "
                  "of action 'a'");
}

}  // namespace
}  // namespace pddl::core
