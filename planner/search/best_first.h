// Best-first search over the discretised model: A* (f = g + h, optimal with
// an admissible h) and greedy best-first (h first, g to break ties).
//
// The path cost is the change of the problem's metric (negated for
// maximize). Every transition's increment is checked: A* is optimal only
// when they are all non-negative. When one is negative the search notes it,
// keeps going past the first goal as a branch and bound over the whole
// space within the horizon, and returns the best plan it saw.
//
// Bounded (SearchOptions::bound = w >= 0, best_first_bound.cc): open lists
// ordered by g + W h (weighted A*, at two weights W), and a second heap
// holds every open record by g + h. As in optimistic search (Thayer and
// Ruml, 2008), each W is greedier than the bound asks (weight_schedule.h),
// since the bound is proven on the second heap, not by W. Records are never reopened in place: a
// cheaper path to a stored state is a new record (search_space.h), so some
// record on an optimal path is always open with its optimal g, and the
// least g + h open (L) is at most the optimum C*. Once a plan of cost C is
// known, expansions are shared between the two heaps (the first finds
// cheaper plans, the second raises L), states with g + h >= C are cut, and
// the search stops when C <= (1 + w) L (OPTIMAL) or C <= L (ANYTIME, or
// the limits first): C / L - 1 is the proven gap.
//
// How the two heaps share the expansions, and how the weight falls when
// weighted A* goes quiet: [WeightSchedule], weight_schedule.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include "planner/search/search_engine.h"
#include "planner/search/bounded/weight_schedule.h"

namespace pddl::planner {

class BestFirstSearch final : public SearchEngine {
 public:
  using SearchEngine::SearchEngine;

  // A* only: a plan of this cost is known (anytime.h). States with f at or
  // above it are not kept, and the search is over once the least f open
  // reaches it: then nothing cheaper exists.
  void set_upper_bound(double cost) { upper_bound_ = cost; }
  double open_bound() const override;
  // Bounded: a plan of this cost, ending at end_time, was found elsewhere (a greedy search,
  // anytime.h): it is the incumbent until a cheaper one is popped, and the
  // search ends once the bound holds for it (the result then has no plan
  // of its own, and open_bound() is the proven lower bound).
  void offer_plan(double cost, double end_time);
  // A plan is known: popped here, or offered.
  bool found() const { return std::isfinite(best_g_); }
  // Bounded: the cheapest plan's cost (+inf when none).
  double incumbent() const { return best_g_; }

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
  std::size_t open_size() const override { return bounded() ? by_f_.size() : open_.size(); }

  // A successor (or the root, parent < 0): dominance, heuristic, open list.
  void consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now);
  bool greedy() const { return options_.mode == SearchMode::SATISFICING; }
  bool bounded() const { return !greedy() && options_.bound >= 0.0 && !negative_; }
  // Bounded, [WeightSchedule]: weighted A* quiet for long enough? Then
  // the open list re-keyed for the schedule's next weight.
  void maybe_quiet();
  // The prover of bounded_pair.h: its open list reached the known plan (or
  // ran out): that plan is optimal, and the search is over.
  void proved_optimal(BoundShare& share) const;
  // Bounded: the next record to expand (from either heap, see above), or
  // -1 when both are empty; a goal ends the search once the bound holds.
  Step step_bounded();
  void finish_bounded();
  std::int32_t pop_bounded();
  // Bounded: a goal popped (a cheaper plan?), and whether the bound holds.
  void bounded_goal(StateId id, const core::State& s);
  bool bound_holds();
  // Bounded: the least g + h of the records still open (stale entries
  // dropped first); +inf when none.
  double least_open_f();
  void announce_bound(const char* why);
  void expand(StateId id, const core::State& s);

  using OpenHeap = std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenCompare>;
  OpenHeap open_;
  // Bounded: the second weighted heap ([WeightSchedule]); heap(0) is open_.
  OpenHeap open_alt_;
  OpenHeap& heap(std::size_t i) { return i == 0 ? open_ : open_alt_; }
  // Bounded: the next live record of weighted heap i, or -1 when it has none.
  std::int32_t pop_weighted(std::size_t i);
  // Bounded: (g + h, id) of every record pushed, least first (lazy deletion).
  using FEntry = std::pair<double, std::int32_t>;
  std::priority_queue<FEntry, std::vector<FEntry>, std::greater<>> by_f_;
  // Bounded: the weights of the weighted heaps and the heaps' shares
  // ([WeightSchedule]), and where in a round of the shares we are.
  WeightSchedule schedule_{0.0, 1, 1};
  std::uint32_t turn_ = 0;
  double lower_ = 0.0;      // bounded: the last proven lower bound
  double announced_at_ = -1.0;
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
