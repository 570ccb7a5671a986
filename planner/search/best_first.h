// Best-first search over the discretised model: A* (f = g + h, optimal with
// an admissible h) and greedy best-first (h first, g to break ties).
//
// The path cost is the change of the problem's metric (negated for
// maximize). Every transition's increment is checked: A* is optimal only
// when they are all non-negative. When one is negative the search notes it,
// keeps going past the first goal as a branch and bound over the whole
// space within the horizon, and returns the best plan it saw.
#pragma once

#include <queue>
#include <vector>

#include "planner/search/search_engine.h"

namespace pddl::planner {

class BestFirstSearch final : public SearchEngine {
 public:
  using SearchEngine::SearchEngine;

  // A* only: a plan of this cost is known (anytime.h). States with f at or
  // above it are not kept, and the search is over once the least f open
  // reaches it: then nothing cheaper exists.
  void set_upper_bound(double cost) { upper_bound_ = cost; }
  double open_bound() const override { return open_.empty() ? stats_.last_f : open_.top().primary; }
  bool found() const { return best_goal_.valid(); }

 private:
  struct OpenEntry {
    double primary;    // f for A*, h for greedy best-first
    double secondary;  // h for A* (prefer deeper), g for greedy
    std::uint64_t seq;
    std::int32_t id;
  };
  struct OpenCompare {
    // std::priority_queue pops the largest: "a < b" means a is popped later.
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
      if (a.primary != b.primary) return a.primary > b.primary;
      if (a.secondary != b.secondary) return a.secondary > b.secondary;
      return a.seq > b.seq;  // FIFO among ties: deterministic
    }
  };

  void initialize() override;
  Step step() override;
  void finish(bool stopped) override;
  std::size_t open_size() const override { return open_.size(); }

  // A successor (or the root, parent < 0): dominance, heuristic, open list.
  void consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now);
  // Is record `id` reached by a happening VAL would see as the plan's last?
  bool goal_at_a_happening(StateId id) const;
  bool greedy() const { return options_.mode == SearchMode::SATISFICING; }
  bool is_goal(StateId id, const core::State& s) const;
  void expand(StateId id, const core::State& s);

  std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenCompare> open_;
  std::uint64_t seq_ = 0;
  double metric0_ = 0.0;
  double parent_g_ = 0.0;
  bool negative_ = false;
  StateId best_goal_;
  core::State best_goal_state_;
  double best_g_ = std::numeric_limits<double>::infinity();
  double upper_bound_ = std::numeric_limits<double>::infinity();
  core::State current_;
};

}  // namespace pddl::planner
