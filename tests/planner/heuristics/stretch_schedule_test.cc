// The ordered bound (planner/heuristics/stretch_schedule.h) on the rover: along the
// optimal plan it never exceeds the cost still to pay, and it says more than
// the progress bound's LP alone. (Every state of the small cart is checked
// by Optimality.AdmissibleHeuristicsNeverOverestimate.)
#include <gtest/gtest.h>

#include "planner/heuristics/heuristic.h"
#include "planner/search/search.h"
#include "planner/search/successors.h"
#include "tests/planner/task_lookup.h"

namespace pddl::planner::testing {
namespace {

struct Checked {
  double h0 = 0.0;
  double cost = 0.0;
  int states = 0;
  double last_gap = 0.0;  // cost still to pay minus the estimate, at the last state before the goal
};

// Plans the problem, then replays the plan step by step and compares the
// heuristic with the exact cost still to pay at every state on the way.
Checked check_along_the_plan(const std::string& problem) {
  core::Task task = load_rover(problem);
  core::Simulator sim(task);
  SearchOptions so;
  so.horizon = 3600;
  const TaskFacts facts = analyse_task(task, {so.horizon, true});
  auto h = make_heuristic("progress", task, facts, HeuristicOptions{1.0, so.horizon, true});
  SearchResult r = search(task, sim, facts, *h, so);
  EXPECT_EQ(r.status, SearchStatus::SOLVED);
  Checked out;
  out.cost = r.cost;
  SuccessorGenerator gen(task, sim, 1.0, so.horizon);
  PruneCounter prunes;
  core::State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  out.h0 = h->estimate(s);
  std::size_t step = 0;
  while (true) {
    const double to_go = r.cost - sim.metric_value(s);
    EXPECT_LE(h->estimate(s), to_go + 1e-6) << problem << " at t=" << s.time;
    if (to_go > 1e-9) out.last_gap = to_go - h->estimate(s);
    ++out.states;
    const bool act = step < r.plan.size() && std::abs(r.plan[step].time - s.time) < 1e-9;
    if (!act && step >= r.plan.size()) break;
    std::optional<core::State> next;
    gen.generate(s, prunes, [&](const Label& l, const core::State& n) {
      if (next) return;
      if (act ? l.kind == Label::Kind::SNAP && l.snap == r.plan[step].snap : l.kind == Label::Kind::WAIT) next = n;
    });
    if (!next) {
      ADD_FAILURE() << "the plan does not replay at t=" << s.time;
      break;
    }
    if (act) ++step;
    s = *next;
  }
  return out;
}

TEST(StretchSchedule, NeverExceedsTheCostToGoAlongTheOptimalRoverPlans) {
  Checked base = check_along_the_plan("rover-problem.pddl");
  EXPECT_GT(base.states, 40);
  EXPECT_NEAR(base.cost, 1345.6751571458858, 1e-6);
  // The LP alone gives 1037.6 at the start; the ordered bound more.
  EXPECT_GT(base.h0, 1150.0);
  Checked three = check_along_the_plan("rover-3m.pddl");  // two coolings: the table of later pairs
  EXPECT_GT(three.states, 50);
  EXPECT_GT(three.h0, 1200.0);
}

// In the 2 m plan's last second the rover brakes from 4.5 cm/s with 0.97 cm
// still needed; it must travel 2.25 cm to stop and can arrive only at the
// next decision instant. Charging both ([StopDistance],
// [GoalOnADecisionInstant]) leaves 1.9 of the 35.1 still to pay unseen
// (18.8 before).
TEST(StretchSchedule, TheLastStretchTravelsItsStopAndLastsToADecisionInstant) {
  Checked base = check_along_the_plan("rover-problem.pddl");
  EXPECT_LT(base.last_gap, 5.0);
}

}  // namespace
}  // namespace pddl::planner::testing
