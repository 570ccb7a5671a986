// Plan reader: each dialect by inline text, exact error messages for bad
// text, and every reference plan of the shared corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "validator/plan_reader.h"

namespace pddl::validator {
namespace {

namespace fs = std::filesystem;

std::optional<Plan> read(std::string_view text, DiagnosticSink& sink) {
  return read_plan(text, "plan.txt", sink);
}

// All diagnostics, one per line, as the user would see them.
std::string messages(const DiagnosticSink& sink) {
  std::ostringstream out;
  sink.print(out);
  return out.str();
}

std::string first_error(std::string_view text) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(text, sink);
  EXPECT_FALSE(plan.has_value()) << text;
  EXPECT_TRUE(sink.has_errors()) << text;
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == Severity::ERROR) return format_diagnostic(d);
  }
  return "";
}

// ---------------------------------------------------------------------------
// Dialects

TEST(PlanReader, ValTimestampedWithDurationsCommentsAndBlankLines) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "; a hand-written plan\n"
      "0.000: (Accelerate Car) [5]\n"
      "\n"
      "5.001 : (drive   car start\tend) ; arrives at 6\n"
      "6: (STOP car)[0.5]\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(messages(sink), "");
  EXPECT_EQ(plan->dialect, DIALECT_VAL);
  EXPECT_TRUE(plan->timed);
  EXPECT_FALSE(plan->end_time);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].time, 0.0);
  EXPECT_EQ(plan->steps[0].action, "accelerate car");
  EXPECT_EQ(plan->steps[0].duration, 5.0);
  EXPECT_EQ(plan->steps[0].loc.line, 2);
  EXPECT_EQ(plan->steps[0].loc.column, 1);
  EXPECT_EQ(plan->steps[1].time, 5.001);
  EXPECT_EQ(plan->steps[1].action, "drive car start end");
  EXPECT_FALSE(plan->steps[1].duration);
  EXPECT_EQ(plan->steps[2].action, "stop car");
  EXPECT_EQ(plan->steps[2].duration, 0.5);
  EXPECT_EQ(plan->steps[2].loc.file, "plan.txt");
}

TEST(PlanReader, LpgDurationAndCostBrackets) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "; Time 0.02\n"
      "0.0003:   (BOARD P1 PLANE1 CITY0) [D:20.0000; C:0.1000]\n"
      "20.0005:   (FLY PLANE1 CITY0 CITY1) [D:3.5000; C:0.1000] ; cruise\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_VAL);
  ASSERT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(plan->steps[0].action, "board p1 plane1 city0");
  EXPECT_EQ(plan->steps[0].duration, 20.0);
  EXPECT_EQ(plan->steps[1].time, 20.0005);
  EXPECT_EQ(plan->steps[1].duration, 3.5);
}

TEST(PlanReader, TimeWithoutColonIsToleratedButStrictRejectsIt) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read("0.5 (a)\n", sink);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->steps.at(0).time, 0.5);
  EXPECT_EQ(messages(sink), "plan.txt:1:1: warning: time without ':' after it\n");

  DiagnosticSink strict(true);
  EXPECT_TRUE(read("0.5 (a)\n", strict));  // read, but the caller sees an error
  EXPECT_EQ(messages(strict), "plan.txt:1:1: error: time without ':' after it\n");
}

TEST(PlanReader, SequentialPlanGetsTimesZeroOneTwo) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read("(pick ball1 rooma left)\n(move rooma roomb)\r\n(drop ball1 roomb left)", sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_SEQUENTIAL);
  EXPECT_FALSE(plan->timed);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].time, 0.0);
  EXPECT_EQ(plan->steps[1].time, 1.0);
  EXPECT_EQ(plan->steps[1].action, "move rooma roomb");  // the \r is not part of it
  EXPECT_EQ(plan->steps[2].time, 2.0);
}

TEST(PlanReader, EnhspWaitingLinesAndPlanEnd) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "0: (start_car)\n"
      "0: -----waiting---- [1.5]\n"
      "1.5: (accelerate)\n"
      "1.5: -----waiting----- [4.0]\n"
      "4.0: (stop_car)\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_ENHSP);
  ASSERT_EQ(plan->steps.size(), 3u);  // waiting is not a step
  EXPECT_EQ(plan->steps[2].time, 4.0);
  EXPECT_EQ(plan->end_time, 4.0);

  // @PlanEND says where time stops, even after the last waiting line.
  plan = read("0.0: (changeconfiguration j1 j1 c1 c2)\n0.0: -----waiting---- [3]\n10.0: @PlanEND\n", sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_ENHSP);
  EXPECT_EQ(plan->steps.size(), 1u);
  EXPECT_EQ(plan->end_time, 10.0);
}

TEST(PlanReader, EnhspLogReadsOnlyTheFoundPlanSection) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "Domain parsed\n"
      "line 18:0 extraneous input ')' expecting '('\n"
      "|F|:1\n"
      " g(n)= 8.0 h(n)=0.0\n"
      "Problem Solved\n"
      "\n"
      "Found Plan:\n"
      "0: (turnOn)\n"
      "0: -----waiting---- [1.0]\n"
      "1.0: (break)\n"
      "\n"
      "Plan-Length:3\n"
      "Elapsed Time: 1.0\n"
      "Metric (Search):8.0\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(messages(sink), "");
  EXPECT_EQ(plan->dialect, DIALECT_ENHSP_LOG);
  ASSERT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(plan->steps[0].action, "turnon");
  EXPECT_EQ(plan->steps[0].loc.line, 8);
  EXPECT_EQ(plan->steps[1].time, 1.0);
  EXPECT_EQ(plan->end_time, 1.0);
}

TEST(PlanReader, EnhspLogWithoutAPlanIsAnError) {
  EXPECT_EQ(first_error("Domain parsed\nProblem parsed\nGrounding..\nProblem unsolvable\n"),
            "plan.txt: error: this looks like a planner log without a 'Found Plan:' section "
            "(did the planner find a plan?)");
}

TEST(PlanReader, UpmurphiAndDinoPlansWithCommentBlocks) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "; --Plan #00001--------------------------\n"
      "; -- Discretisation: 0.100----------------\n"
      "; ---------------------------------------\n"
      "0.000: ( fullprepare unit1) [3.000]\n"
      "3.001: ( observe2 unit1) [8.000]\n"
      "; --Plan duration: 11.001, weight: 0110----\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_UPMURPHI);
  ASSERT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(plan->steps[1].action, "observe2 unit1");
  EXPECT_EQ(plan->steps[1].time, 3.001);
  EXPECT_EQ(plan->steps[1].duration, 8.0);

  // Without the header, `( action` alone marks the dialect.
  plan = read("0.000: ( generate gen) [70.000]\n", sink);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->dialect, DIALECT_UPMURPHI);

  // UPMurphi's untimed (sequential) output.
  plan = read("; --Plan #00001---\n( pick b1 left)\n( drop b1 left)\n", sink);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->dialect, DIALECT_UPMURPHI);
  EXPECT_FALSE(plan->timed);
  ASSERT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(plan->steps[1].time, 1.0);
  EXPECT_EQ(plan->steps[1].action, "drop b1 left");
}

TEST(PlanReader, NyxTabSeparatedBareNames) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "     0.000:\tAccelerate\t[0.0]\n"
      "     5.000:\tmove\tcar1 loc2\t[2.5]\n"
      "    11.000:\tstop\t[0.0]\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->dialect, DIALECT_NYX);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].action, "accelerate");
  EXPECT_FALSE(plan->steps[0].duration);  // Nyx's [0.0] means "instantaneous"
  EXPECT_EQ(plan->steps[1].action, "move car1 loc2");
  EXPECT_EQ(plan->steps[1].duration, 2.5);
  EXPECT_EQ(plan->steps[2].time, 11.0);
  EXPECT_EQ(plan->steps[0].loc.column, 6);
}

TEST(PlanReader, AnnotatedEventsAreKeptApartFromSteps) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read(
      "1.0: (start-move hallway cupboard)\n"
      "3.0: [event] (finish-move hallway cupboard) ; fires by itself\n"
      "3.0: (pick-up cup1 cupboard)\n",
      sink);
  ASSERT_TRUE(plan) << messages(sink);
  ASSERT_EQ(plan->steps.size(), 2u);
  ASSERT_EQ(plan->annotated_events.size(), 1u);
  EXPECT_EQ(plan->annotated_events[0].action, "finish-move hallway cupboard");
  EXPECT_EQ(plan->annotated_events[0].time, 3.0);
}

TEST(PlanReader, ByteOrderMarkAndEmptyPlan) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read("\xEF\xBB\xBF" "0: (a)\n", sink);
  ASSERT_TRUE(plan) << messages(sink);
  EXPECT_EQ(plan->steps.at(0).action, "a");

  plan = read("; nothing to do\n\n", sink);
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->steps.empty());
  EXPECT_FALSE(sink.has_errors());
}

// ---------------------------------------------------------------------------
// Bad plan text: located errors with exact messages

TEST(PlanReaderErrors, ExactMessages) {
  EXPECT_EQ(first_error("0: (a x\n"),
            "plan.txt:1:8: error: expected ')' to close the action opened at column 4");
  EXPECT_EQ(first_error("0: (a)\n\n  12.5: (drive car [3]\n"),
            "plan.txt:3:20: error: expected ')' to close the action opened at column 9");
  EXPECT_EQ(first_error("0: ()\n"), "plan.txt:1:5: error: expected an action name after '('");
  EXPECT_EQ(first_error("abc\n"),
            "plan.txt:1:1: error: expected a time or '(' to start a plan step");
  EXPECT_EQ(first_error("0: [1] (a)\n"), "plan.txt:1:4: error: expected '(' to start an action");
  EXPECT_EQ(first_error("1.5: (a) [x]\n"),
            "plan.txt:1:11: error: expected a number for the duration");
  EXPECT_EQ(first_error("1.5: (a) [2\n"), "plan.txt:1:12: error: expected ']' after the duration");
  EXPECT_EQ(first_error("1.5: (a) [-2]\n"), "plan.txt:1:10: error: a duration cannot be negative");
  EXPECT_EQ(first_error("-1: (a)\n"),
            "plan.txt:1:1: error: a plan step cannot happen at a negative time");
  EXPECT_EQ(first_error("0: (a) junk here\n"),
            "plan.txt:1:8: error: unexpected 'junk here' after the action");
  EXPECT_EQ(first_error("0: (a (b))\n"), "plan.txt:1:7: error: unexpected '(' inside an action");
  EXPECT_EQ(first_error("0:\n"), "plan.txt:1:3: error: expected an action after the time");
  EXPECT_EQ(first_error("0: -----waiting---- 3\n"),
            "plan.txt:1:21: error: expected '[' and the time waited to");
  EXPECT_EQ(first_error("0: -----waiting---- [soon]\n"),
            "plan.txt:1:22: error: expected a number for the time");
  EXPECT_EQ(first_error("@PlanEND\n"), "plan.txt:1:1: error: '@PlanEND' needs a time before it");
  EXPECT_EQ(first_error("1e999: (a)\n"), "plan.txt:1:1: error: expected a number for the time");
  EXPECT_EQ(first_error("0: (a)\n(b)\n"),
            "plan.txt:2:1: error: plan step without a time, but the step at line 1 has one");
}

TEST(PlanReaderErrors, SeveralErrorsPerFileThenGivesUp) {
  DiagnosticSink sink;
  EXPECT_FALSE(read("0: (a\n1: (b)\n2: (c\n", sink));
  EXPECT_EQ(messages(sink),
            "plan.txt:1:6: error: expected ')' to close the action opened at column 4\n"
            "plan.txt:3:6: error: expected ')' to close the action opened at column 4\n");

  std::string junk;
  for (int i = 0; i < 50; ++i) junk += "what\n";
  DiagnosticSink many;
  EXPECT_FALSE(read(junk, many));
  EXPECT_EQ(many.error_count(), 20u);
  EXPECT_EQ(format_diagnostic(many.diagnostics().back()),
            "plan.txt:20:0: note: too many errors; giving up on this plan");
}

TEST(PlanReaderErrors, MissingFile) {
  DiagnosticSink sink;
  EXPECT_FALSE(read_plan_file("/nonexistent/plan.txt", sink));
  EXPECT_EQ(messages(sink), "/nonexistent/plan.txt: error: cannot open plan file: No such file or directory\n");
}

TEST(PlanReaderErrors, DecimalCommaIsNamed) {
  DiagnosticSink sink;
  EXPECT_FALSE(read("0,000: (a)\n", sink));
  EXPECT_EQ(messages(sink), "plan.txt:1:1: error: malformed time '0,000': the decimal separator is '.', not ',' "
                            "(write '0.000')\n");
  DiagnosticSink bracket;
  EXPECT_FALSE(read("0.000: (a) [1,5]\n", bracket));
  EXPECT_EQ(messages(bracket), "plan.txt:1:13: error: malformed duration '1,5': the decimal separator is '.', "
                               "not ',' (write '1.5')\n");
}

TEST(PlanReaderErrors, ControlBytesAreEscapedAndLongTextIsCut) {
  DiagnosticSink sink;
  EXPECT_FALSE(read(std::string("0.000: (a) \0\x1b[2J", 16) + std::string(500, 'z') + "\n", sink));
  EXPECT_EQ(messages(sink), "plan.txt:1:12: error: unexpected '\\x00\\x1b[2J" + std::string(55, 'z') +
                                "...' after the action\n");
}

// Every prefix of a text holding each construct: read or rejected, never a crash.
TEST(PlanReaderErrors, EveryPrefixIsHandled) {
  const std::string text =
      "Found Plan:\n0: (a b) [1.5]\n0: -----waiting---- [1.0]\n1.0: [event] (e)\n"
      "  2.000:\tn\t[0.0]\n3: @PlanEND ; end\n";
  for (std::size_t n = 0; n <= text.size(); ++n) {
    DiagnosticSink sink;
    std::optional<Plan> plan = read(std::string_view(text).substr(0, n), sink);
    EXPECT_EQ(plan.has_value(), !sink.has_errors()) << n;
  }
}

// Random plan-like text (fixed seed): read or rejected, never a crash, and a
// rejection always says where.
TEST(PlanReaderErrors, RandomTextIsHandled) {
  const std::string alphabet = "0123456789.:;()[]-+ \t\n\rabcDWE@waiting";
  std::uint32_t seed = 12345;
  auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
  int accepted = 0, rejected = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    std::size_t length = next() % 80;
    for (std::size_t i = 0; i < length; ++i) text += alphabet[(next() >> 8) % alphabet.size()];
    DiagnosticSink sink;
    std::optional<Plan> plan = read(text, sink);
    EXPECT_EQ(plan.has_value(), !sink.has_errors()) << text;
    for (const Diagnostic& d : sink.diagnostics()) {
      if (d.severity == Severity::ERROR) {
        EXPECT_EQ(d.loc.file, "plan.txt") << text;
      }
    }
    ++(plan ? accepted : rejected);
  }
  // Both outcomes occur, so the loop exercised the parser's paths.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(rejected, 100);
}

// ---------------------------------------------------------------------------
// The corpus: every reference plan named in a SOURCE.md ("Plans: `a`, `b`")

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> corpus_plans(const fs::path& benchmarks) {
  std::vector<fs::path> plans;
  const std::regex name("`([^`]+)`");
  for (const fs::directory_entry& dir : fs::directory_iterator(benchmarks)) {
    fs::path source = dir.path() / "SOURCE.md";
    if (!fs::exists(source)) continue;
    std::istringstream lines(slurp(source));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("Plans:", 0) != 0 && line.rfind("- Plans:", 0) != 0) continue;
      for (std::sregex_iterator m(line.begin(), line.end(), name), e; m != e; ++m) {
        plans.push_back(dir.path() / (*m)[1].str());
      }
    }
  }
  std::sort(plans.begin(), plans.end());
  return plans;
}

class PlanReaderCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    benchmarks_ = fs::path(PDDL_SHARED_DIR) / "benchmarks";
    if (!fs::exists(benchmarks_)) GTEST_SKIP() << "no corpus at " << benchmarks_;
  }
  Plan read_ok(const std::string& relative) {
    DiagnosticSink sink;
    std::optional<Plan> plan = read_plan_file((benchmarks_ / relative).string(), sink);
    EXPECT_TRUE(plan) << messages(sink);
    return plan.value_or(Plan{});
  }
  fs::path benchmarks_;
};

TEST_F(PlanReaderCorpus, EveryReferencePlanReadsWithoutError) {
  std::vector<fs::path> plans = corpus_plans(benchmarks_);
  ASSERT_GE(plans.size(), 150u) << "the SOURCE.md files name fewer plans than expected";
  std::map<std::string, int> per_dialect;
  for (const fs::path& p : plans) {
    DiagnosticSink sink;
    std::optional<Plan> plan = read_plan_file(p.string(), sink);
    ASSERT_TRUE(plan) << messages(sink);
    EXPECT_FALSE(sink.has_errors()) << messages(sink);
    EXPECT_EQ(sink.warning_count(), 0u) << messages(sink);
    EXPECT_FALSE(plan->steps.empty()) << p;
    ++per_dialect[plan->dialect];
  }
  std::cout << "[corpus] " << plans.size() << " plan files:";
  for (const auto& [dialect, n] : per_dialect) std::cout << ' ' << dialect << '=' << n;
  std::cout << '\n';
}

// ENHSP's "Plan-Length:N" counts the lines of its plan section, steps and
// waiting lines alike: an independent check that no step was lost.
TEST_F(PlanReaderCorpus, EnhspLogsAgreeWithTheirPlanLength) {
  const std::regex length_re("Plan-Length:([0-9]+)");
  int checked = 0;
  for (const fs::path& p : corpus_plans(benchmarks_)) {
    // The robotics logs count the events they print; their plan sections omit them.
    if (p.string().find("robotics") != std::string::npos) continue;
    std::string text = slurp(p);
    std::smatch m;
    if (!std::regex_search(text, m, length_re)) continue;
    std::size_t waits = 0;
    for (std::size_t at = text.find("-----waiting"); at != std::string::npos;
         at = text.find("-----waiting", at + 1)) {
      ++waits;
    }
    DiagnosticSink sink;
    std::optional<Plan> plan = read_plan(text, p.string(), sink);
    ASSERT_TRUE(plan) << messages(sink);
    EXPECT_EQ(plan->dialect, DIALECT_ENHSP_LOG) << p;
    EXPECT_EQ(plan->steps.size() + waits, std::stoul(m[1].str())) << p;
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

TEST_F(PlanReaderCorpus, ValSample) {
  Plan plan = read_ok("coffee--val/coffeeplan.txt");
  EXPECT_EQ(plan.dialect, DIALECT_VAL);
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].time, 0.0);
  EXPECT_EQ(plan.steps[0].action, "heatwater water1");
  EXPECT_FALSE(plan.steps[0].duration);
  EXPECT_EQ(plan.steps[1].time, 120.0);
  EXPECT_EQ(plan.steps[1].action, "makecoffee coffee1 water1");
  EXPECT_EQ(plan.steps[1].duration, 1.0);
}

TEST_F(PlanReaderCorpus, UpmurphiPlanetaryLander) {
  Plan plan = read_ok("planetary-lander--upmurphi/planetary_lander_problem_plan.pddl");
  EXPECT_EQ(plan.dialect, DIALECT_UPMURPHI);
  ASSERT_EQ(plan.steps.size(), 3u);
  EXPECT_EQ(plan.steps[0].action, "fullprepare unit1");
  EXPECT_EQ(plan.steps[0].duration, 3.0);
  EXPECT_EQ(plan.steps[2].time, 11.002);
  EXPECT_EQ(plan.steps[2].action, "observe1 unit1");
  EXPECT_EQ(plan.steps[2].duration, 7.0);
}

TEST_F(PlanReaderCorpus, DinoLinearGenerator) {
  Plan plan = read_ok("linear-generator--dino/prob03_plan.pddl");
  EXPECT_EQ(plan.dialect, DIALECT_UPMURPHI);
  ASSERT_EQ(plan.steps.size(), 4u);
  EXPECT_EQ(plan.steps[0].duration, 1000.0);
  EXPECT_EQ(plan.steps[3].time, 980.0);
  EXPECT_EQ(plan.steps[3].action, "refuel gen tank3");
}

TEST_F(PlanReaderCorpus, NyxCar) {
  Plan plan = read_ok("car--nyx/plans/plan1_pb12.pddl");
  EXPECT_EQ(plan.dialect, DIALECT_NYX);
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[0].action, "accelerate");
  EXPECT_EQ(plan.steps[4].time, 10.0);
  EXPECT_EQ(plan.steps[4].action, "stop");
  EXPECT_FALSE(plan.steps[4].duration);
}

TEST_F(PlanReaderCorpus, EnhspLogLinearCarSimple) {
  Plan plan = read_ok("linear-car-simple--patty/plans/simple.pddl");
  EXPECT_EQ(plan.dialect, DIALECT_ENHSP_LOG);
  ASSERT_EQ(plan.steps.size(), 13u);  // Plan-Length:17 less 4 waiting lines
  EXPECT_EQ(plan.steps.front().action, "turnon");
  EXPECT_EQ(plan.steps.back().time, 4.0);
  EXPECT_EQ(plan.steps.back().action, "idle");  // an event, as ENHSP prints them
  EXPECT_EQ(plan.end_time, 4.0);
}

TEST_F(PlanReaderCorpus, EnhspCarNonlinearPlanFile) {
  Plan plan = read_ok(
      "car-nonlinear--enhsp/instances/instance_1_30.0_0.1_10.0.pddl_c_aibr_gw_1_hw_1_delta_1.0.plan");
  EXPECT_EQ(plan.dialect, DIALECT_VAL);
  ASSERT_EQ(plan.steps.size(), 6u);
  EXPECT_EQ(plan.steps[0].action, "start_car");
  EXPECT_EQ(plan.steps[5].time, 14.0);
}

TEST_F(PlanReaderCorpus, RoboticsInvalidPlanWithEventAnnotations) {
  Plan plan = read_ok("robotics-d2v3--pddlplus/plans/plus_complex_invalid_long_route.txt");
  EXPECT_EQ(plan.dialect, DIALECT_ENHSP);
  EXPECT_EQ(plan.steps.size(), 17u);
  ASSERT_EQ(plan.annotated_events.size(), 9u);
  EXPECT_EQ(plan.annotated_events[6].action, "deadline-violation");
  EXPECT_EQ(plan.annotated_events[6].time, 18.0001);
  EXPECT_EQ(plan.steps.back().time, 21.0);
  EXPECT_EQ(plan.steps.back().action, "serve-coffee cup1 table");
  EXPECT_EQ(plan.end_time, 18.0001);  // the last waiting line's target
}

}  // namespace
}  // namespace pddl::validator
