// Beam search for plans (no optimality claim): the bounded search's second
// way of finding plans, beside weighted A* ([BeamPlans], bounded_search in
// anytime.h).
//
// Layer by layer from the initial state (a layer is every successor of the
// one before), it keeps the `width` successors of least g + W h (ties: least
// h), the others dropped for good. Duplicates and dominated states are
// dropped as in A* (search_space.h), across layers too, and so is every
// state with g + h at or above a known plan's cost (h is admissible, so it
// cannot lead to a cheaper plan). A goal in a layer is a plan; the
// cheapest one seen is the result. The search ends when a layer is empty.
//
// Why: where weighted A* settles depends on small changes of h, and on a
// journey of many like stretches it settles with a few of them driven
// wastefully (the 100 m rover: 1400.8 where 66 alike stretches cost 1391.6).
// Ranking a whole layer by its estimated total compares every alternative at
// the same depth, so one badly driven stretch loses its place to the well
// driven ones; and a beam's memory is width times depth, not the frontier
// of a best-first search. W > 1 because an admissible h misses more of a
// longer remainder: by g + h, the states at a depth that have gone least
// far look cheapest, and a beam of them starves (measured on 100 m, widths
// 16 to 512 at W = 1: one plan, 1423.7, where W = 1.1 gave 1398.6 at width
// 16 and 1395.2 at 256).
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/search/search_engine.h"

namespace pddl::planner {

class BeamSearch final : public SearchEngine {
 public:
  BeamSearch(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
             const SearchOptions& options, std::size_t width, double weight);

  // A plan of this cost is known: states with g + h at or above it cannot
  // beat it and are not kept (a bound above the present one changes nothing).
  void set_upper_bound(double cost) { upper_bound_ = std::min(upper_bound_, cost); }
  // The layers done so far.
  std::size_t depth() const { return depth_; }

 private:
  struct Candidate {
    core::State state;
    double g = 0.0;
    double h = 0.0;
    std::int32_t parent = -1;
    Label label;
    bool ends_now = false;
  };

  void initialize() override;
  Step step() override;
  void finish(bool stopped) override;
  std::size_t open_size() const override { return layer_.size() - next_ + candidates_.size(); }

  // A successor: dropped when dominated, a dead end or too dear; else a
  // candidate for the next layer.
  void consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now);
  // The next layer: the `width_` best candidates that nothing stored dominates.
  void select_layer();

  std::size_t width_;
  double weight_;
  std::vector<Candidate> candidates_;
  std::vector<StateId> layer_;
  std::size_t next_ = 0;  // the next record of layer_ to expand
  std::size_t depth_ = 0;
  double metric0_ = 0.0;
  double upper_bound_ = std::numeric_limits<double>::infinity();
  StateId best_goal_;
  core::State best_goal_state_;
  double best_g_ = std::numeric_limits<double>::infinity();
  core::State current_;
};

// [BeamPlans] Beam searches of growing width (doubling from kFirstWidth to
// kLastWidth), at W = WeightSchedule::first_weight(w), one after another, each cut by
// the best plan known when it starts (and by cheaper ones as they come): a
// narrow beam finds a plan soon, a wider one a better plan later. They run
// in steps between the bounded search's own (bounded_search, anytime.h).
class BeamPlans {
 public:
  static constexpr std::size_t kFirstWidth = 16;
  static constexpr std::size_t kLastWidth = 2048;

  // `options` as the bounded search has them; the beams report through its
  // progress lines and stop with its limits.
  BeamPlans(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
            const SearchOptions& options);
  ~BeamPlans();

  // One expansion of the current beam, which first learns of `incumbent`
  // (the best plan known anywhere). True when that step ended a beam with a
  // plan cheaper than `incumbent`: best() has it.
  bool advance(double incumbent);
  // Every width has run (or a limit stopped them).
  bool done() const { return done_; }
  // The cheapest plan the beams found.
  const std::optional<SearchResult>& best() const { return best_; }
  // The counts of every beam that has ended (expanded, generated, ...).
  const SearchStatistics& counts() const { return counts_; }

 private:
  void start(double incumbent);

  const core::Task& task_;
  core::Simulator& sim_;
  const TaskFacts& facts_;
  Heuristic& heuristic_;
  SearchOptions options_;
  std::function<void(const std::string&)> say_;
  SearchStatistics counts_;
  std::unique_ptr<BeamSearch> beam_;
  double weight_;
  std::size_t width_ = kFirstWidth;
  bool done_ = false;
  std::optional<SearchResult> best_;
};

}  // namespace pddl::planner
