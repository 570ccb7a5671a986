// Shared by the planner tests: ground inline PDDL, enumerate a discretised
// task exhaustively (the independent reference for optimality), and run A*.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/sim/replay.h"
#include "core/sim/simulator.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/search.h"
#include "planner/search/successors.h"
#include "tests/core/ground/ground_test_util.h"

namespace pddl::planner::testing {

inline core::Task ground_or_fail(const std::string& domain, const std::string& problem) {
  core::testing::Loaded l = core::testing::ground_text(domain, problem);
  for (const auto& m : core::testing::messages(l.sink)) ADD_FAILURE() << m;
  if (!l.task) throw std::runtime_error("grounding failed");
  return std::move(*l.task);
}

// The metric the search minimises, computed the same way but independently.
inline double path_metric(const core::Task& task, core::Simulator& sim, const core::State& s) {
  if (!task.metric) return s.time;
  double m = sim.metric_value(s);
  return task.metric->minimize ? m : -m;
}

// The plan replayed from the initial state (core/sim/replay.h, as the
// planner checks its own plans): its metric increase, or NaN when it
// fails or does not reach the goal.
inline double replayed_cost(const core::Task& task, const SearchResult& r) {
  std::vector<core::ResolvedStep> steps;
  for (const PlanStep& p : r.plan) steps.push_back({p.time, p.snap});
  core::Simulator sim(task);
  core::State s0 = sim.initial_state();
  if (!sim.start(s0).ok()) return std::numeric_limits<double>::quiet_NaN();
  const double m0 = path_metric(task, sim, s0);
  const core::ReplayResult rr = core::replay(task, steps, core::SimOptions{}, 0.0, nullptr, r.end_time);
  if (!rr.valid()) return std::numeric_limits<double>::quiet_NaN();
  return path_metric(task, sim, rr.final_state) - m0;
}

// Cheapest metric increase from `s` to a goal by exhaustive enumeration of
// every path up to the horizon, at most `max_snaps` snaps per instant. It
// memoises on the exact state (so shared subtrees are solved once) but has
// no dominance, no heuristic and no state packing: an independent check of
// the search. +inf if no goal is reachable.
// `visit(state, cost_to_go)` sees every state with its exact value.
class Enumerator {
 public:
  Enumerator(const core::Task& task, double dt, double horizon, int max_snaps)
      : task_(task), sim_(task), gen_(task, sim_, dt, horizon), max_snaps_(max_snaps) {}

  double solve(std::function<void(const core::State&, double)> visit = nullptr) {
    visit_ = std::move(visit);
    core::State s0 = sim_.initial_state();
    if (!sim_.start(s0).ok()) return kInf;
    return value(s0, 0);
  }

  core::Simulator& sim() { return sim_; }
  std::int64_t nodes() const { return nodes_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  static std::string key_of(const core::State& s, int snaps_here) {
    std::string k;
    auto put = [&k](const void* p, std::size_t n) { k.append(static_cast<const char*>(p), n); };
    for (bool b : s.atoms) k.push_back(b ? '1' : '0');
    for (double v : s.values) put(&v, sizeof v);
    put(&s.time, sizeof s.time);
    for (const auto& r : s.running) {
      auto a = r.action.value();
      put(&a, sizeof a);
      put(&r.start, sizeof r.start);
      put(&r.duration, sizeof r.duration);
      put(&r.min_duration, sizeof r.min_duration);
      k.push_back(r.open ? 'o' : 'c');
    }
    for (auto e : s.fired_now) {
      auto v = e.value();
      put(&v, sizeof v);
    }
    put(&snaps_here, sizeof snaps_here);
    return k;
  }

  double value(const core::State& s, int snaps_here) {
    std::string key = key_of(s, snaps_here);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    double v = compute(s, snaps_here);
    memo_.emplace(std::move(key), v);
    return v;
  }

  // The search's goal test (best_first.cc): the goal holds, also when only
  // waiting reached it, and no open durative instance still runs.
  bool is_goal(const core::State& s) const {
    for (const auto& r : s.running)
      if (r.open) return false;
    return sim_.goal_holds(s);
  }

  double compute(const core::State& s, int snaps_here) {
    ++nodes_;
    if (is_goal(s)) {
      if (visit_) visit_(s, 0.0);
      return 0.0;
    }
    double here = path_metric(task_, sim_, s);
    double best = kInf;
    std::vector<std::pair<Label, core::State>> succ;
    PruneCounter prunes;
    gen_.generate(s, prunes, [&](const Label& l, const core::State& n) { succ.emplace_back(l, n); });
    for (const auto& [label, next] : succ) {
      bool snap = label.kind == Label::Kind::SNAP;
      if (snap && snaps_here >= max_snaps_) continue;
      double v = value(next, snap ? snaps_here + 1 : 0);
      best = std::min(best, path_metric(task_, sim_, next) - here + v);
    }
    if (visit_) visit_(s, best);
    return best;
  }

  const core::Task& task_;
  core::Simulator sim_;
  SuccessorGenerator gen_;
  int max_snaps_;
  std::int64_t nodes_ = 0;
  std::unordered_map<std::string, double> memo_;
  std::function<void(const core::State&, double)> visit_;
};

inline SearchResult astar(const core::Task& task, const std::string& heuristic, double dt,
                          double horizon, bool dominance = true, bool hash_compaction = false) {
  core::Simulator sim(task);
  HeuristicOptions ho{dt, horizon, true};
  const TaskFacts facts = analyse_task(task, {horizon, dominance});
  auto h = make_heuristic(heuristic, task, facts, ho);
  SearchOptions so;
  so.dt = dt;
  so.horizon = horizon;
  so.hash_compaction = hash_compaction;
  return search(task, sim, facts, *h, so);
}

}  // namespace pddl::planner::testing
