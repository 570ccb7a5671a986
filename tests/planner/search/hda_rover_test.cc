// HDA* on 2 threads (--threads 2, hda.h) on the rover family's fast rows of
// problems/known-answers.tsv: the same outcome and optimal cost as serial
// A* and as the table, with the search options the planner uses.
#include <gtest/gtest.h>

#include <fstream>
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
SearchResult solve(const core::Task& task, int threads) {
  core::SimOptions so;
  so.ordering = core::Ordering::SEQUENTIAL;
  so.over_all_at_end = true;
  so.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  so.integration.atol = core::tol::kPlannerAdaptiveRtol;
  core::Simulator sim(task, so);
  SearchOptions options;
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

}  // namespace
}  // namespace pddl::planner
