// The rover model end to end on a trip short enough for the test suite
// (30 cm, no cooling): optimal cost agrees across heuristics and across the
// external and inline formulations of Equation 1, and the plan holds in
// continuous time. The full case study is measured by bench/rover_family.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/load/load.h"
#include "planner/output/plan_report.h"
#include "planner/output/plan_writer.h"
#include "planner/search/search.h"

namespace pddl::planner {
namespace {

core::Task load(const std::string& domain, const std::string& problem) {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  auto task = core::load_task(PDDL_SOURCE_DIR "/" + domain, PDDL_SOURCE_DIR "/" + problem, lo, sink);
  std::ostringstream msgs;
  sink.print(msgs);
  if (!task) throw std::runtime_error(msgs.str());
  return std::move(*task);
}

SearchResult solve(const core::Task& task, const std::string& heuristic) {
  core::Simulator sim(task);
  SearchOptions so;
  so.horizon = 60;
  const TaskFacts facts = analyse_task(task, {so.horizon, true});
  auto h = make_heuristic(heuristic, task, facts, HeuristicOptions{1.0, 60.0, true});
  return search(task, sim, facts, *h, so);
}

std::string plan_text(const core::Task& task, const SearchResult& r) {
  std::ostringstream out;
  write_plan(out, schedule_for_val(task, r.plan, 0.001), 3);
  return out.str();
}

const char* kShort = "tests/planner/data/rover-short.pddl";

TEST(RoverShortTrip, BlindAndInformedSearchAgreeOnTheOptimum) {
  core::Task task = load("domains/rover-domain.pddl", kShort);
  SearchResult blind = solve(task, "blind");
  SearchResult trr = solve(task, "trr");
  SearchResult progress = solve(task, "progress");
  ASSERT_EQ(blind.status, SearchStatus::SOLVED);
  ASSERT_EQ(trr.status, SearchStatus::SOLVED);
  ASSERT_EQ(progress.status, SearchStatus::SOLVED);
  EXPECT_NEAR(trr.cost, blind.cost, 1e-6);
  EXPECT_NEAR(progress.cost, blind.cost, 1e-6);
  // Blind search gains from the same dominance rules (time shift, safe
  // levels), so the margin is smaller than it was: 364 against 1003 states.
  EXPECT_LT(trr.stats.expanded * 2, blind.stats.expanded) << "the heuristic should prune";
}

TEST(RoverShortTrip, InlineEquationGivesTheSamePlanAndCost) {
  core::Task external = load("domains/rover-domain.pddl", kShort);
  core::Task inline_eq = load("domains/rover-inline-domain.pddl", kShort);
  SearchResult a = solve(external, "trr");
  SearchResult b = solve(inline_eq, "trr");
  ASSERT_EQ(a.status, SearchStatus::SOLVED);
  ASSERT_EQ(b.status, SearchStatus::SOLVED);
  EXPECT_NEAR(a.cost, b.cost, 1e-6);
  EXPECT_EQ(plan_text(external, a), plan_text(inline_eq, b));
}

TEST(RoverShortTrip, ThePlanHoldsInContinuousTime) {
  core::Task task = load("domains/rover-domain.pddl", kShort);
  SearchResult r = solve(task, "trr");
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  std::vector<WrittenStep> steps = schedule_for_val(task, r.plan, 0.001);
  core::SimOptions vo;
  vo.ordering = core::Ordering::VAL;
  vo.scan_step = 0.01;
  core::ReplayResult check = fit_to_val(task, steps, vo, 0.001, 20);
  ASSERT_TRUE(check.valid()) << core::describe(task, check.outcome);
  // The VAL reading spaces commands an epsilon after their ticks: the cost
  // differs from the planner's reading by little.
  EXPECT_NEAR(check.metric, r.metric, 0.01 * r.metric);
  auto at = std::find(task.numvar_names.begin(), task.numvar_names.end(), "d");
  ASSERT_NE(at, task.numvar_names.end());
  const double d = check.final_state.values[static_cast<std::size_t>(at - task.numvar_names.begin())];
  EXPECT_NEAR(d, 30.0, 1.0) << "at rest within tol of d-final";
}

TEST(RoverShortTrip, TheReportHasARowPerSecondWithTheMovingFluents) {
  // Like the paper's Tables 2-3: per second the rules and the course
  // length, speed, charge and cost at its end.
  core::Task task = load("domains/rover-domain.pddl", kShort);
  SearchResult r = solve(task, "progress");
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  core::SimOptions vo;
  vo.ordering = core::Ordering::VAL;
  PlanReport report = make_plan_report(task, to_resolved(schedule_for_val(task, r.plan, 0.001)), vo, 0.001, 1.0,
                                       clock_rates(task));
  for (const char* col : {"d", "v", "a", "charge", "cost"}) {
    EXPECT_NE(std::find(report.columns.begin(), report.columns.end(), col), report.columns.end()) << col;
  }
  EXPECT_EQ(std::find(report.columns.begin(), report.columns.end(), "clock"), report.columns.end());
  ASSERT_EQ(report.rows.size(), static_cast<std::size_t>(std::ceil(report.duration - 1e-9)));
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(report.columns.begin(), report.columns.end(), name) -
                                    report.columns.begin());
  };
  // Charge only falls and cost only grows, row by row; the rover ends at rest
  // near 30 cm.
  for (std::size_t k = 1; k < report.rows.size(); ++k) {
    EXPECT_LE(report.rows[k].values[column("charge")], report.rows[k - 1].values[column("charge")]);
    EXPECT_GE(report.rows[k].values[column("cost")], report.rows[k - 1].values[column("cost")]);
  }
  EXPECT_NEAR(report.rows.back().values[column("v")], 0.0, 1e-9);
  EXPECT_NEAR(report.rows.back().values[column("cost")], report.metric, 1e-9);
  EXPECT_FALSE(report.rows.front().rules.empty());
}

}  // namespace

}  // namespace pddl::planner
