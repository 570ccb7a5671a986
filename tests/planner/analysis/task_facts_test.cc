// The facts about a task are computed once per planner run and printed by
// --explain (planner/analysis/task_facts.h).
#include <gtest/gtest.h>

#include <sstream>

#include "planner/analysis/analysis_counts.h"
#include "planner/run.h"

namespace pddl::planner {
namespace {

RunOptions rover_run() {
  RunOptions opt;
  opt.domain = PDDL_SOURCE_DIR "/domains/rover-domain.pddl";
  opt.problem = PDDL_SOURCE_DIR "/problems/rover-problem.pddl";
  opt.external_path = {ROVER_LIBRARY_DIR};
  opt.no_validate = true;
  return opt;
}

TEST(TaskFacts, EachAnalysisRunsOncePerPlannerRun) {
  analysis_counts().reset();
  RunOptions opt = rover_run();
  opt.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  const AnalysisCounts& c = analysis_counts();
  EXPECT_EQ(c.task_facts, 1);
  EXPECT_EQ(c.constraint_box, 1);
  EXPECT_EQ(c.clock_rates, 1);
  EXPECT_EQ(c.exactly_one_groups, 1);
  EXPECT_EQ(c.variable_roles, 1);
  EXPECT_EQ(c.time_shift, 1);
  EXPECT_EQ(c.safe_levels, 1);
  EXPECT_EQ(c.progress_facts, 1);
  EXPECT_EQ(c.metric_sign, 1);
}

TEST(TaskFacts, ExplainPrintsWhatWasProvenAboutTheRover) {
  RunOptions opt = rover_run();
  opt.explain = true;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  const std::string e = err.str();
  EXPECT_NE(e.find("[facts] metric-only fluents (carried as g): cost"), std::string::npos) << e;
  EXPECT_NE(e.find("[facts] dominance fluents, more is better: charge"), std::string::npos) << e;
  EXPECT_NE(e.find("[facts] time-shift dominance: on (shifted: clock, next-tick)"), std::string::npos) << e;
  EXPECT_NE(e.find("dwell landmark: 6 s in cooling"), std::string::npos) << e;
  EXPECT_NE(e.find("kinematic chain: d' = v, v' = a"), std::string::npos) << e;
}

TEST(TaskFacts, ATimeShiftThatIsOffSaysWhy) {
  RunOptions opt = rover_run();
  opt.explain = true;
  opt.no_dominance = true;
  std::ostringstream out, err;
  ASSERT_EQ(run(opt, out, err), 0) << err.str();
  EXPECT_NE(err.str().find("time-shift dominance: off (--no-dominance)"), std::string::npos) << err.str();
  EXPECT_EQ(err.str().find("off ()"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace pddl::planner
