// [BeamPlans] (planner/search/bounded/beam.h) on the small tasks, against
// the optimum found by exhaustive enumeration: every plan a beam returns
// replays through the simulator to the goal at the cost it claims, never
// below the optimum and below any bound it was given; a beam wide enough
// for every state is exhaustive and finds the optimum.
#include <gtest/gtest.h>

#include "planner/search/bounded/beam.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/small_tasks.h"

namespace pddl::planner::testing {
namespace {

struct Beamed {
  SearchResult result;
  std::size_t layers = 0;
};

Beamed beam(const core::Task& task, const std::string& heuristic, double horizon, std::size_t width,
            double weight, double upper_bound = std::numeric_limits<double>::infinity()) {
  core::Simulator sim(task);
  const TaskFacts facts = analyse_task(task, {horizon, true});
  auto h = make_heuristic(heuristic, task, facts, HeuristicOptions{1.0, horizon, true});
  SearchOptions so;
  so.horizon = horizon;
  so.mode = SearchMode::SATISFICING;
  BeamSearch engine(task, sim, facts, *h, so, width, weight);
  engine.set_upper_bound(upper_bound);
  Beamed b;
  b.result = engine.run();
  b.layers = engine.depth();
  return b;
}

class Beam : public ::testing::TestWithParam<Case> {};

TEST_P(Beam, EveryPlanReplaysAtItsCostAndNoneBeatsTheOptimum) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  ASSERT_TRUE(std::isfinite(optimum));
  for (const char* h : {"blind", "progress"}) {
    for (std::size_t width : {1, 2, 4, 16}) {
      for (double weight : {1.0, 1.1, 2.0}) {
        const std::string what = std::string(c.name) + " with " + h + ", width " + std::to_string(width) +
                                 ", weight " + std::to_string(weight);
        const Beamed b = beam(task, h, c.horizon, width, weight);
        if (b.result.status != SearchStatus::SOLVED) {
          EXPECT_EQ(b.result.status, SearchStatus::UNSOLVABLE) << what;  // the beam lost every path
          continue;
        }
        EXPECT_GE(b.result.cost, optimum - 1e-6) << what;
        EXPECT_NEAR(replayed_cost(task, b.result), b.result.cost, 1e-6) << what;
        // Given its own plan as the bound, a beam finds nothing as dear.
        const Beamed cut = beam(task, h, c.horizon, width, weight, b.result.cost);
        if (cut.result.status == SearchStatus::SOLVED) {
          EXPECT_LT(cut.result.cost, b.result.cost - 1e-9) << what;
          EXPECT_NEAR(replayed_cost(task, cut.result), cut.result.cost, 1e-6) << what;
        }
      }
    }
  }
}

TEST_P(Beam, AWidthAboveEveryLayerIsExhaustiveAndFindsTheOptimum) {
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  for (const char* h : {"blind", "progress"}) {
    const Beamed b = beam(task, h, c.horizon, std::size_t{1} << 24, 1.1);
    ASSERT_EQ(b.result.status, SearchStatus::SOLVED) << c.name << " with " << h;
    EXPECT_NEAR(b.result.cost, optimum, 1e-6) << c.name << " with " << h;
    EXPECT_NEAR(replayed_cost(task, b.result), optimum, 1e-6) << c.name << " with " << h;
    // Cut at the optimum, nothing is left to find.
    const Beamed none = beam(task, h, c.horizon, std::size_t{1} << 24, 1.1, optimum);
    EXPECT_EQ(none.result.status, SearchStatus::UNSOLVABLE) << c.name << " with " << h;
  }
}

TEST_P(Beam, WideningBeamsOfferOnlyCheaperPlansAndEnd) {
  // BeamPlans as the bounded search drives it: each plan it reports beats
  // the incumbent it was given, and it ends after its last width.
  const Case& c = GetParam();
  core::Task task = ground_or_fail(c.domain, c.problem);
  const double optimum = Enumerator(task, 1.0, c.horizon, 3).solve();
  core::Simulator sim(task);
  const TaskFacts facts = analyse_task(task, {c.horizon, true});
  auto h = make_heuristic("progress", task, facts, HeuristicOptions{1.0, c.horizon, true});
  SearchOptions so;
  so.horizon = c.horizon;
  so.bound = 0.05;
  BeamPlans beams(task, sim, facts, *h, so);
  double incumbent = std::numeric_limits<double>::infinity();
  int plans = 0;
  for (int steps = 0; !beams.done(); ++steps) {
    ASSERT_LT(steps, 10'000'000) << c.name << ": the beams never end";
    if (!beams.advance(incumbent)) continue;
    ASSERT_TRUE(beams.best().has_value()) << c.name;
    EXPECT_LT(beams.best()->cost, incumbent) << c.name;
    EXPECT_GE(beams.best()->cost, optimum - 1e-6) << c.name;
    EXPECT_NEAR(replayed_cost(task, *beams.best()), beams.best()->cost, 1e-6) << c.name;
    incumbent = beams.best()->cost;
    ++plans;
  }
  EXPECT_GE(plans, 1) << c.name << ": a width of " << BeamPlans::kLastWidth << " should find a plan here";
  EXPECT_GT(beams.counts().expanded, 0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, Beam, small_tasks(), case_name);

}  // namespace
}  // namespace pddl::planner::testing
