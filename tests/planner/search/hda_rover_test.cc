// HDA* on 2 threads (--threads 2, hda.h) on the rover family's fast rows of
// problems/known-answers.tsv: the same outcome and optimal cost as serial
// A* and as the table, with the search options the planner uses.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <optional>
#include <thread>
#include <sstream>

#include "core/load/load.h"
#include "core/task/tolerance.h"
#include "planner/search/search.h"

namespace pddl::planner {
namespace {

core::Task load(const std::string& problem) {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  auto task = core::load_task(PDDL_SOURCE_DIR "/domains/rover-domain.pddl", PDDL_SOURCE_DIR "/problems/" + problem,
                              lo, sink);
  std::ostringstream msgs;
  sink.print(msgs);
  if (!task) throw std::runtime_error(msgs.str());
  return std::move(*task);
}

// As planner/run.cc searches (its simulator options, the auto heuristic).
SearchResult solve(const core::Task& task, int threads, SearchOptions options = {}) {
  core::SimOptions so;
  so.ordering = core::Ordering::SEQUENTIAL;
  so.over_all_at_end = true;
  so.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  so.integration.atol = core::tol::kPlannerAdaptiveRtol;
  core::Simulator sim(task, so);
  options.threads = threads;
  const TaskFacts facts = analyse_task(task, {options.horizon, true});
  const HeuristicOptions ho{options.dt, options.horizon, true};
  options.make_heuristic = [&] { return make_heuristic("auto", task, facts, ho); };
  auto h = options.make_heuristic();
  return search(task, sim, facts, *h, options);
}

struct Row {
  std::string problem;
  int exit = 0;
  std::string cost;
};

// The rows checked by the test suite (checked_by = test).
std::vector<Row> fast_rows() {
  std::ifstream in(PDDL_SOURCE_DIR "/problems/known-answers.tsv");
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    Row r;
    std::string expect, by;
    std::getline(f, r.problem, '\t');
    f >> r.exit >> r.cost >> expect >> by;
    if (by == "test") rows.push_back(r);
  }
  return rows;
}

TEST(HdaRover, TwoThreadsFindTheKnownOptimaOfTheFastRows) {
  const std::vector<Row> rows = fast_rows();
  ASSERT_GE(rows.size(), 4u) << "problems/known-answers.tsv should list the rover family";
  for (const Row& row : rows) {
    core::Task task = load(row.problem);
    const SearchResult serial = solve(task, 1);
    const SearchResult hda = solve(task, 2);
    EXPECT_EQ(hda.stats.threads, 2) << row.problem;
    EXPECT_EQ(hda.status, serial.status) << row.problem;
    EXPECT_EQ(hda.status == SearchStatus::SOLVED, row.exit == 0) << row.problem;
    if (row.cost == "-") continue;
    const double want = std::stod(row.cost);
    EXPECT_TRUE(hda.optimal) << row.problem;
    EXPECT_NEAR(serial.cost, want, 1e-6 * want) << row.problem;
    EXPECT_NEAR(hda.cost, want, 1e-6 * want) << row.problem;
  }
}

// [HdaFirstPlan] The default (anytime) mode on threads: the greedy first
// plan beside HDA*, then HDA* cut by it; the rows' optima either way.
TEST(HdaRover, TheDefaultModeOnThreadsFindsTheKnownOptima) {
  for (const Row& row : fast_rows()) {
    if (row.cost == "-") continue;
    core::Task task = load(row.problem);
    SearchOptions o;
    o.mode = SearchMode::ANYTIME;
    o.greedy_after = 0.0;  // the greedy search at once, beside the workers
    const SearchResult r = solve(task, 2, o);
    const double want = std::stod(row.cost);
    ASSERT_EQ(r.status, SearchStatus::SOLVED) << row.problem;
    EXPECT_TRUE(r.optimal) << row.problem;
    EXPECT_NEAR(r.cost, want, 1e-6 * want) << row.problem;
    EXPECT_NEAR(r.lower_bound, r.cost, 1e-9) << row.problem;
    EXPECT_GE(r.stats.first_plan_cost, want * (1 - 1e-6)) << row.problem;
  }
}

// Stopped once the greedy plan is in (the workers slowed down until then,
// so that they cannot finish first): that plan, not proven optimal, with a
// lower bound read off the open lists and inboxes that is sound (at most
// the known optimum) and not trivial (the 5 m rover's start is estimated
// above 1290: StretchSchedule.AStretchFromRestStartsOnADecisionInstant).
TEST(HdaRover, TheDefaultModeOnThreadsStoppedGivesTheFirstPlanAndASoundBound) {
  core::Task task = load("rover-5m.pddl");
  std::atomic<bool> announced{false};
  SearchOptions o;
  o.mode = SearchMode::ANYTIME;
  o.greedy_after = 0.0;
  o.progress = [&](const std::string& line) {
    if (line.find("[anytime] plan 1") != std::string::npos) announced.store(true);
  };
  o.stop = [&]() -> std::optional<SearchStatus> {
    if (announced.load()) return SearchStatus::TIME_LIMIT;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    return std::nullopt;
  };
  const SearchResult r = solve(task, 2, o);
  const double optimum = 1371.327289;  // problems/known-answers.tsv
  ASSERT_TRUE(announced.load());
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  EXPECT_FALSE(r.optimal);
  EXPECT_FALSE(r.plan.empty());
  EXPECT_GE(r.cost, optimum * (1 - 1e-6));
  EXPECT_NEAR(r.stats.first_plan_cost, r.cost, 1e-9);
  EXPECT_LE(r.lower_bound, optimum * (1 + 1e-9));
  EXPECT_GT(r.lower_bound, 1290.0);
}

}  // namespace
}  // namespace pddl::planner
