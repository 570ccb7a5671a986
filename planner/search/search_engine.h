// The shape every search of the planner has (after Fast Downward's
// SearchAlgorithm): initialize() once, then step() until it says the search
// is over; the base class owns what all of them share: the budgets (time,
// memory), progress lines, the search space with its duplicate detection,
// the successor generator, the statistics and the plan read back from a
// goal. A* and greedy best-first are one subclass (best_first.h); other
// modes (anytime, universal tables) are others.
#pragma once

#include <chrono>

#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/search.h"
#include "planner/search/search_space.h"
#include "planner/search/successors.h"

namespace pddl::planner {

class SearchEngine {
 public:
  SearchEngine(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
               const SearchOptions& options);
  virtual ~SearchEngine() = default;
  SearchEngine(const SearchEngine&) = delete;
  SearchEngine& operator=(const SearchEngine&) = delete;

  enum class Step : std::uint8_t {
    CONTINUE,  // more to do
    DONE,      // the search is over; result_ says how
  };

  // initialize(), then step() until the search ends or a budget runs out.
  SearchResult run();
  // The same in pieces, so that several searches can take turns
  // (anytime.h): begin(), then advance() while it says CONTINUE, then end().
  void begin();
  Step advance();
  SearchResult end();
  // The least f of what is still open (A*: a lower bound on the optimum).
  virtual double open_bound() const { return stats_.last_f; }
  const SearchStatistics& statistics() const { return stats_; }

 protected:
  // Sets result_.status when the search cannot start (invalid initial state).
  virtual void initialize() = 0;
  virtual Step step() = 0;
  // Called once after the last step: fill result_ (plan, status).
  virtual void finish(bool stopped) = 0;
  virtual std::size_t open_size() const { return 0; }

  // The quantity searched: the metric (negated when maximised), or total
  // time when the problem states none.
  double path_metric(const core::State& s) const;
  // The initial state, its start-of-plan events applied; false (and
  // result_ says INITIAL_STATE_INVALID, with why) when that is invalid.
  bool start_state(core::State& s0);
  // Is record `id` reached by a happening VAL would see as the plan's last?
  bool goal_at_a_happening(StateId id) const;
  bool is_goal(StateId id, const core::State& s) const;
  // Did the step from s to succ end a durative action exactly now (a
  // happening VAL sees)?
  static bool ends_now(const core::State& s, const core::State& succ);
  // Checked between steps: true (and result_.status set) when out of time
  // or memory.
  bool out_of_budget();
  void report_progress(bool force);
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  const core::Task& task_;
  core::Simulator& sim_;
  const TaskFacts& facts_;
  Heuristic& heuristic_;
  const SearchOptions& options_;
  SearchSpace space_;
  SuccessorGenerator successors_;
  PruneCounter prunes_;
  SearchStatistics stats_;
  SearchResult result_;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_progress_ = 0.0;
  bool stopped_ = false;
  bool over_ = false;
};

}  // namespace pddl::planner
