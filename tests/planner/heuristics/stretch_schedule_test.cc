// The ordered bound (planner/heuristics/stretch_schedule.h) on the rover: along the
// optimal plan it never exceeds the cost still to pay, and it says more than
// the progress bound's LP alone. (Every state of the small cart is checked
// by Optimality.AdmissibleHeuristicsNeverOverestimate.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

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

// Replays `plan` step by step and compares the heuristic with the exact
// cost still to pay (to the plan's end) at every state on the way.
Checked check_along(const core::Task& task, core::Simulator& sim, Heuristic& heuristic,
                    const std::vector<PlanStep>& plan, double horizon);

// Plans the problem, then checks along its plan.
Checked check_along_the_plan(const std::string& problem) {
  core::Task task = load_rover(problem);
  core::Simulator sim(task);
  SearchOptions so;
  so.horizon = 3600;
  const TaskFacts facts = analyse_task(task, {so.horizon, true});
  auto h = make_heuristic("progress", task, facts, HeuristicOptions{1.0, so.horizon, true});
  SearchResult r = search(task, sim, facts, *h, so);
  EXPECT_EQ(r.status, SearchStatus::SOLVED);
  Checked out = check_along(task, sim, *h, r.plan, so.horizon);
  EXPECT_NEAR(out.cost, r.cost, 1e-6);
  return out;
}

// Checks along a plan file of the project (`t: (action)` lines, written by
// the planner at dt = 1 s: each step applies at the decision instant t is
// an epsilon after).
Checked check_along_the_file(const std::string& problem, const std::string& plan_file) {
  core::Task task = load_rover(problem);
  core::Simulator sim(task);
  const double horizon = 3600;
  const TaskFacts facts = analyse_task(task, {horizon, true});
  auto h = make_heuristic("progress", task, facts, HeuristicOptions{1.0, horizon, true});
  std::ifstream in(std::string(PDDL_SOURCE_DIR) + "/problems/" + plan_file);
  EXPECT_TRUE(in) << plan_file;
  std::vector<PlanStep> plan;
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':'), open = line.find('('), close = line.find(')');
    if (line.empty() || line[0] == ';' || colon == std::string::npos || open == std::string::npos) continue;
    PlanStep step;
    step.time = std::floor(std::stod(line.substr(0, colon)) + 1e-6);
    step.snap = core::Snap::action(core::ActionId(static_cast<std::int32_t>(
        action_index(task, line.substr(open + 1, close - open - 1)))));
    plan.push_back(step);
  }
  EXPECT_FALSE(plan.empty()) << plan_file;
  return check_along(task, sim, *h, plan, horizon);
}

Checked check_along(const core::Task& task, core::Simulator& sim, Heuristic& heuristic,
                    const std::vector<PlanStep>& plan, double horizon) {
  Checked out;
  SuccessorGenerator gen(task, sim, 1.0, horizon);
  PruneCounter prunes;
  // The plan's cost first: the replay to its end.
  std::vector<core::State> states;
  core::State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  std::size_t step = 0;
  while (true) {
    states.push_back(s);
    const bool act = step < plan.size() && std::abs(plan[step].time - s.time) < 1e-9;
    if (!act && step >= plan.size()) break;
    std::optional<core::State> next;
    gen.generate(s, prunes, [&](const Label& l, const core::State& n) {
      if (next) return;
      if (act ? l.kind == Label::Kind::SNAP && l.snap == plan[step].snap : l.kind == Label::Kind::WAIT) next = n;
    });
    if (!next) {
      ADD_FAILURE() << "the plan does not replay at t=" << s.time;
      break;
    }
    if (act) ++step;
    s = *next;
  }
  out.cost = sim.metric_value(states.back()) - sim.metric_value(states.front());
  out.h0 = heuristic.estimate(states.front());
  for (const core::State& at : states) {
    const double to_go = sim.metric_value(states.back()) - sim.metric_value(at);
    EXPECT_LE(heuristic.estimate(at), to_go + 1e-6) << " at t=" << at.time;
    if (to_go > 1e-9) out.last_gap = to_go - heuristic.estimate(at);
    ++out.states;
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

// [RestStartsOnAnInstant] On the optimal 5 m plan (three coolings) the
// bound at the start is 1297.4 of 1371.3 (1291.4 when a dwell was followed
// by a stretch from the dwell's end, rounded down to a slice): every later
// stretch moves from a decision instant only.
TEST(StretchSchedule, AStretchFromRestStartsOnADecisionInstant) {
  Checked five = check_along_the_file("rover-5m.pddl", "rover-5m.optimal.plan");
  EXPECT_NEAR(five.cost, 1371.3272887745027, 1e-6);  // problems/known-answers.tsv
  EXPECT_GT(five.states, 80);
  EXPECT_GT(five.h0, 1295.0);
}

}  // namespace
}  // namespace pddl::planner::testing
