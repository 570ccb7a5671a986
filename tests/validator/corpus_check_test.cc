// Corpus plans whose verdict an issue fixed, checked as written in the corpus
// (../shared/benchmarks; skipped, saying so, when it is absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/load/load.h"
#include "validator/check.h"
#include "validator/plan_reader.h"

namespace pddl::validator {
namespace {

namespace fs = std::filesystem;

CheckResult check_files(const fs::path& domain, const fs::path& problem, const fs::path& plan_path) {
  DiagnosticSink sink;
  std::optional<core::Task> task = core::load_task(domain.string(), problem.string(), core::LoadOptions{}, sink);
  std::ostringstream msg;
  sink.print(msg);
  EXPECT_TRUE(task) << msg.str();
  std::optional<Plan> plan = read_plan_file(plan_path.string(), sink);
  EXPECT_TRUE(plan);
  if (!task || !plan) return {};
  return check_plan(*task, *plan, CheckOptions{}, sink);
}

// Issue #12.2: VAL's vending-machine sample. The second coin, dropped at
// 2.001, reaches the tray at exactly 4.001, where the plan enters the third
// coin; `received` must open the slot first [EventAtStep]. The Nyx folder
// holds a copy of the same plan.
TEST(CorpusPlans, VendingMachineSampleIsValid) {
  const fs::path root = fs::path(PDDL_SHARED_DIR) / "benchmarks";
  const fs::path val = root / "vending-machine--val";
  if (!fs::exists(val)) GTEST_SKIP() << val << " is absent";
  for (const fs::path& plan : {val / "vendingmachineplan.txt", root / "vending-machine--nyx" / "vendingmachineplan.txt"}) {
    CheckResult r = check_files(val / "vendingmachine.pddl", val / "vendingmachine-problem.pddl", plan);
    EXPECT_TRUE(r.report.valid) << plan << "\n" << render_text(r.report);
    ASSERT_TRUE(r.report.metric);
    EXPECT_DOUBLE_EQ(*r.report.metric, 6.001);
  }
}

// Issue #12.2: car--nyx's first plan, every step 0.001 s later. `stop` at
// 11.001 needs (= (v) 0), and v passes through 0 exactly there; computed,
// it is 8.9e-16 [ConditionAtStep]. VAL accepts it.
TEST(CorpusPlans, CarPlanShiftedByAMillisecondIsValid) {
  const fs::path car = fs::path(PDDL_SHARED_DIR) / "benchmarks" / "car--nyx";
  if (!fs::exists(car)) GTEST_SKIP() << car << " is absent";
  DiagnosticSink sink;
  std::optional<core::Task> task =
      core::load_task((car / "car.pddl").string(), (car / "pb01.pddl").string(), core::LoadOptions{}, sink);
  std::optional<Plan> plan = read_plan_file((car / "plans" / "plan1_pb01.pddl").string(), sink);
  ASSERT_TRUE(task && plan);
  ASSERT_EQ(plan->steps.size(), 4u);
  EXPECT_TRUE(check_plan(*task, *plan, CheckOptions{}, sink).report.valid);
  for (PlanStep& st : plan->steps) st.time += 0.001;
  CheckResult r = check_plan(*task, *plan, CheckOptions{}, sink);
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
}

}  // namespace
}  // namespace pddl::validator
