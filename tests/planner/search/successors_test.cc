// The successor rules of planner/search/successors.h, each by the name it has
// there, and the anytime search (anytime.h).
#include <gtest/gtest.h>

#include "planner/analysis/task_facts.h"
#include "planner/search/state_registry.h"
#include "planner/search/successors.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/timed_tasks.h"

namespace pddl::planner::testing {
namespace {

using Successors = std::vector<std::pair<Label, core::State>>;

Successors successors_of(SuccessorGenerator& gen, const core::State& s, PruneCounter* prunes = nullptr) {
  Successors out;
  PruneCounter local;
  gen.generate(s, prunes ? *prunes : local, [&](const Label& l, const core::State& n) { out.emplace_back(l, n); });
  return out;
}

int count(const Successors& succ, core::Snap::Kind kind) {
  int n = 0;
  for (const auto& [label, state] : succ) n += label.kind == Label::Kind::SNAP && label.snap.kind == kind;
  return n;
}

const core::State* waited(const Successors& succ) {
  for (const auto& [label, state] : succ)
    if (label.kind == Label::Kind::WAIT) return &state;
  return nullptr;
}

core::State started(core::Simulator& sim) {
  core::State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  return s;
}

TEST(TwoDecisionDurations, ARangeCostsOneStartAndOneEndPerTick) {
  core::Task task = ground_or_fail(kHeaterDomain, kHeaterProblem);
  core::Simulator sim(task);
  SuccessorGenerator gen(task, sim, SuccessorOptions{1.0, 12.0, 1, false, nullptr});
  Successors succ = successors_of(gen, started(sim));
  // One open start, not one per duration 2, 3, 4, 5, 6.
  ASSERT_EQ(count(succ, core::Snap::Kind::START), 1);
  core::State s;
  for (const auto& [label, state] : succ)
    if (label.kind == Label::Kind::SNAP) s = state;
  ASSERT_EQ(s.running.size(), 1u);
  EXPECT_TRUE(s.running[0].open);
  // An END only where the range allows it: not at 1 s, at 2 s to 6 s.
  for (int t = 1; t <= 6; ++t) {
    succ = successors_of(gen, s);
    EXPECT_EQ(count(succ, core::Snap::Kind::END), t >= 3 ? 1 : 0) << "at t=" << t - 1;
    const core::State* w = waited(succ);
    ASSERT_NE(w, nullptr);
    s = *w;
  }
}

TEST(TwoDecisionDurations, TheEndIsForcedAtTheLongestDuration) {
  core::Task task = ground_or_fail(kHeaterDomain, kHeaterProblem);
  core::Simulator sim(task);
  core::State s = started(sim);
  const core::Snap open = core::Snap::start_open(core::DurativeId(0));
  ASSERT_TRUE(sim.apply_happening(s, std::span<const core::Snap>(&open, 1)).ok());
  ASSERT_TRUE(sim.advance(s, 7.0).ok());
  EXPECT_TRUE(s.running.empty());
  EXPECT_DOUBLE_EQ(s.values[0], 12.0);  // 6 s at 2 per second, then it ended
}

TEST(TwoDecisionDurations, AnEndBeforeTheLeastDurationIsAViolation) {
  core::Task task = ground_or_fail(kHeaterDomain, kHeaterProblem);
  core::Simulator sim(task);
  core::State s = started(sim);
  const core::Snap open = core::Snap::start_open(core::DurativeId(0));
  ASSERT_TRUE(sim.apply_happening(s, std::span<const core::Snap>(&open, 1)).ok());
  ASSERT_TRUE(sim.advance(s, 1.0).ok());
  const core::Snap end = core::Snap::end(core::DurativeId(0));
  EXPECT_FALSE(sim.applicable(s, end));
  core::State t = s;
  EXPECT_EQ(sim.apply_happening(t, std::span<const core::Snap>(&end, 1)).violation, core::Violation::DURATION);
  ASSERT_TRUE(sim.advance(s, 2.0).ok());
  EXPECT_TRUE(sim.applicable(s, end));
}

TEST(WaitJumps, SkipTicksWithNoDecisionAndLoseNoPlan) {
  core::Task task = ground_or_fail(kDoorDomain, kDoorProblem);
  core::Simulator sim(task);
  SuccessorGenerator jumping(task, sim, SuccessorOptions{1.0, 12.0, 1, true, nullptr});
  core::State s = started(sim);
  const Successors from0 = successors_of(jumping, s);
  const core::State* w = waited(from0);
  ASSERT_NE(w, nullptr);
  EXPECT_DOUBLE_EQ(w->time, 1.0);  // the detour was still possible at 0: one tick
  const Successors from1 = successors_of(jumping, *w);
  w = waited(from1);
  ASSERT_NE(w, nullptr);
  EXPECT_DOUBLE_EQ(w->time, 7.0);  // nothing to decide from 1 until the door opens
  EXPECT_EQ(jumping.jumped(), 5);
  // Complete: the same optimum with and without jumps.
  for (bool jump : {true, false}) {
    const TaskFacts facts = analyse_task(task, {12.0, true});
    auto h = make_heuristic("blind", task, facts, HeuristicOptions{1.0, 12.0, true});
    SearchOptions so;
    so.horizon = 12.0;
    so.jump = jump;
    core::Simulator search_sim(task);
    SearchResult r = search(task, search_sim, facts, *h, so);
    ASSERT_EQ(r.status, SearchStatus::SOLVED);
    EXPECT_DOUBLE_EQ(r.cost, 1.0) << (jump ? "with jumps" : "without jumps");
  }
}

TEST(WaitJumps, AWaitThatChangesNothingIsADeadEnd) {
  core::Task task = ground_or_fail(kDoorDomain, kDoorProblem);
  // Through the door already impossible: no door, no detour.
  core::Simulator sim(task);
  SuccessorGenerator gen(task, sim, SuccessorOptions{1.0, 12.0, 1, true, nullptr});
  core::State s = started(sim);
  s.atoms.assign(s.atoms.size(), false);
  s.next_timed_effect = static_cast<std::uint32_t>(task.timed_effects.size());
  PruneCounter prunes;
  Successors succ = successors_of(gen, s, &prunes);
  EXPECT_TRUE(succ.empty());
  bool said = false;
  for (const auto& [n, why] : prunes.reasons()) said = said || why.find("waiting changes nothing") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(NoSelfOverlap, AGroundActionDoesNotOverlapItselfUnlessAllowed) {
  const char* domain = R"(
(define (domain pumps)
  (:requirements :fluents :durative-actions)
  (:functions (level))
  (:durative-action pump :parameters () :duration (= ?duration 3)
    :effect (increase (level) (* #t 1))))
)";
  const char* problem = R"(
(define (problem p) (:domain pumps) (:init (= (level) 0)) (:goal (>= (level) 5)))
)";
  core::Task task = ground_or_fail(domain, problem);
  core::Simulator sim(task);
  core::State s = started(sim);
  const core::Snap start = core::Snap::start(core::DurativeId(0), 3.0);
  ASSERT_TRUE(sim.apply_happening(s, std::span<const core::Snap>(&start, 1)).ok());
  SuccessorGenerator one(task, sim, SuccessorOptions{1.0, 12.0, 1, false, nullptr});
  EXPECT_EQ(count(successors_of(one, s), core::Snap::Kind::START), 0);
  SuccessorGenerator two(task, sim, SuccessorOptions{1.0, 12.0, 2, false, nullptr});
  EXPECT_EQ(count(successors_of(two, s), core::Snap::Kind::START), 1);
}

TEST(AgedOpenInstances, WhenAnEndlessOpenInstanceStartedLeavesTheKey) {
  const char* domain = R"(
(define (domain lamp)
  (:requirements :fluents :durative-actions :duration-inequalities)
  (:predicates (lit))
  (:durative-action shine :parameters () :duration (>= ?duration 0)
    :effect (and (at start (lit)) (at end (not (lit))))))
)";
  const char* problem = R"(
(define (problem p) (:domain lamp) (:init) (:goal (lit)))
)";
  core::Task task = ground_or_fail(domain, problem);
  core::Simulator sim(task);
  core::State a = started(sim), b = a;
  const core::Snap open = core::Snap::start_open(core::DurativeId(0));
  ASSERT_TRUE(sim.apply_happening(a, std::span<const core::Snap>(&open, 1)).ok());
  ASSERT_TRUE(sim.advance(a, 3.0).ok());
  ASSERT_TRUE(sim.advance(b, 1.0).ok());
  ASSERT_TRUE(sim.apply_happening(b, std::span<const core::Snap>(&open, 1)).ok());
  ASSERT_TRUE(sim.advance(b, 3.0).ok());
  const VariableRoles roles = analyse_variables(task, true);
  StateRegistry registry(task, roles, 0.0);
  registry.pack(a);
  const StateId id = registry.insert_packed();
  registry.pack(b);
  EXPECT_EQ(registry.find_packed(), id);  // one key: started at 0 or at 1
  core::State back;
  registry.unpack(id, back);
  EXPECT_EQ(back, a);  // and the record keeps the exact start
}

TEST(Anytime, AFirstPlanThenTheProvenOptimum) {
  core::Task task = ground_or_fail(kDoorDomain, kDoorProblem);
  const TaskFacts facts = analyse_task(task, {12.0, true});
  auto h = make_heuristic("trr", task, facts, HeuristicOptions{1.0, 12.0, true});
  SearchOptions so;
  so.horizon = 12.0;
  so.mode = SearchMode::ANYTIME;
  so.greedy_after = 0.0;  // the greedy first plan at once
  core::Simulator sim(task);
  SearchResult r = search(task, sim, facts, *h, so);
  ASSERT_EQ(r.status, SearchStatus::SOLVED);
  EXPECT_TRUE(r.optimal);
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  EXPECT_GE(r.stats.first_plan_cost, r.cost);
}

}  // namespace
}  // namespace pddl::planner::testing
