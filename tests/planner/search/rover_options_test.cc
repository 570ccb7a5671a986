// The planner's --bound and --threads on the rover case study, end to end
// (planner/run.h): the printed result line, its proven lower bound against
// the known optimum, and a plan from two threads that holds in continuous
// time.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "planner/run.h"

namespace pddl::planner {
namespace {

constexpr double kOptimum = 1345.675157;  // problems/known-answers.tsv

RunOptions rover_run() {
  RunOptions opt;
  opt.domain = PDDL_SOURCE_DIR "/domains/rover-domain.pddl";
  opt.problem = PDDL_SOURCE_DIR "/problems/rover-problem.pddl";
  opt.external_path = {ROVER_LIBRARY_DIR};
  return opt;
}

TEST(RoverBound, PrintsTheCostTheLowerBoundAndAGapWithinW) {
  RunOptions opt = rover_run();
  opt.optimal = true;
  opt.search.bound = 0.1;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  std::smatch m;
  const std::string e = err.str();
  ASSERT_TRUE(std::regex_search(e, m, std::regex(R"(\[search\] cost ([0-9.]+), lower bound ([0-9.]+), gap ([0-9.]+)%)")))
      << e;
  const double cost = std::stod(m[1]), lower = std::stod(m[2]), gap = std::stod(m[3]);
  EXPECT_LE(lower, kOptimum + 1e-3);  // printed to 6 digits
  EXPECT_GE(cost, kOptimum - 1e-3);
  EXPECT_LE(cost, 1.1 * kOptimum + 1e-3);
  EXPECT_LE(gap, 10.0 + 1e-3);
  EXPECT_NE(e.find("plan valid"), std::string::npos) << e;
}

TEST(RoverBound, TheDefaultModeGoesOnToTheOptimum) {
  RunOptions opt = rover_run();
  opt.search.bound = 0.1;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  EXPECT_NE(err.str().find("[bound] optimal"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find(", gap 0% (optimal)"), std::string::npos) << err.str();
}

TEST(RoverThreads, TwoThreadsPrintAnOptimalPlanThatHolds) {
  RunOptions opt = rover_run();
  opt.optimal = true;
  opt.search.threads = 2;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  const std::string e = err.str();
  EXPECT_NE(e.find("HDA* on 2 threads"), std::string::npos) << e;
  EXPECT_NE(e.find("solved (optimal)"), std::string::npos) << e;
  EXPECT_NE(e.find("plan valid"), std::string::npos) << e;
}

TEST(RoverBound, OnTwoThreadsTheProverEndsAtTheOptimum) {
  // --bound --threads 2 (bounded_pair.h): weighted A* and A* below its
  // plans; the anytime reading ends when one of them proves the optimum.
  RunOptions opt = rover_run();
  opt.search.bound = 0.1;
  opt.search.threads = 2;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  const std::string e = err.str();
  EXPECT_NE(e.find("A* proving the bound on a second thread"), std::string::npos) << e;
  EXPECT_NE(e.find("2 threads, weighted A* and A*"), std::string::npos) << e;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(e, m, std::regex(R"(\[search\] cost ([0-9.]+), lower bound ([0-9.]+), gap 0% \(optimal\))")))
      << e;
  EXPECT_NEAR(std::stod(m[1]), kOptimum, 6e-3);  // printed to 6 significant digits
  EXPECT_NE(e.find("plan valid"), std::string::npos) << e;
}

}  // namespace
}  // namespace pddl::planner
