#include "planner/search/best_first.h"

#include <cmath>

#include "planner/search/bounded/bound_share.h"

namespace pddl::planner {

void BestFirstSearch::initialize() {
  core::State s0;
  if (!start_state(s0)) return;
  metric0_ = path_metric(s0);
  // With a second thread raising the bound (bounded_pair.h), weighted A*
  // takes every pop.
  schedule_ = WeightSchedule(options_.bound, options_.share ? 0 : 1, options_.quiet_pops);
  consider(-1, Label{}, s0, false);
}

void BestFirstSearch::consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now) {
  ++stats_.generated;
  const double g = path_metric(s) - metric0_;
  if (parent >= 0 && g < parent_g_ - 1e-9) negative_ = true;
  if (space_.dominated(s, g)) {
    ++stats_.dominated;
    return;
  }
  double h = 0.0;
  if (!negative_) {
    ++stats_.evaluated;
    h = heuristic_.estimate(s);
    if (h == kDeadEnd) {
      ++stats_.dead_ends;
      return;
    }
  }
  if (!greedy() && !negative_ && g + h >= upper_bound_ - 1e-9) {  // cannot beat the known plan
    ++stats_.dead_ends;
    return;
  }
  NodeInfo info{g, h, s.time, parent, label, false, false, !s.fired_now.empty(), ends_now};
  const StateId id = space_.add(s, info);
  if (bounded()) {
    for (std::size_t i = 0; i < schedule_.heaps(); ++i) {
      if (schedule_.live(i)) heap(i).push({g + schedule_.weight(i) * h, h, seq_, id.value()});
    }
    ++seq_;
    by_f_.push({g + h, id.value()});
    return;
  }
  open_.push({greedy() ? h : g + h, greedy() ? g : h, seq_++, id.value()});
}

void BestFirstSearch::expand(StateId id, const core::State& s) {
  ++stats_.expanded;
  parent_g_ = space_.node(id).g;
  successors_.generate(s, prunes_, [&](const Label& label, const core::State& succ) {
    // Did this step end a durative action exactly now (a happening VAL sees)?
    consider(id.value(), label, succ, ends_now(s, succ));
  });
}

SearchEngine::Step BestFirstSearch::step() {
  if (bounded()) return step_bounded();
  BoundShare* share = greedy() ? nullptr : options_.share;  // the prover of bounded_pair.h, or nullptr
  if (share) {
    if (share->over.load()) return Step::DONE;
    upper_bound_ = std::min(upper_bound_, share->incumbent.load());
  }
  while (!open_.empty()) {
    const OpenEntry top = open_.top();
    if (!greedy() && !negative_ && top.primary >= upper_bound_ - 1e-9) {  // the known plan is optimal
      if (share) proved_optimal(*share);
      return Step::DONE;
    }
    // Stale or not, the least f queued is at most the least f open, and so
    // at most the optimum, while it is below the known plan.
    if (share) share->prove(top.primary);
    open_.pop();
    const StateId id(top.id);
    if (!space_.close(id, current_, stats_.reopened_stale)) continue;
    stats_.last_f = top.primary;
    if (is_goal(id, current_)) {
      if (const NodeInfo& node = space_.node(id); node.g < best_g_) {
        best_g_ = node.g;
        best_goal_ = id;
        best_goal_state_ = current_;
      }
      // With non-negative increments the first goal popped is optimal (A*)
      // or good enough (greedy). Otherwise keep going: branch and bound.
      if (!negative_) {
        if (share) share->over.store(true);
        return Step::DONE;
      }
      continue;
    }
    expand(id, current_);
    return Step::CONTINUE;
  }
  if (share) proved_optimal(*share);  // nothing below the known plan is left
  return Step::DONE;
}

void BestFirstSearch::proved_optimal(BoundShare& share) const {
  if (std::isfinite(upper_bound_)) {
    share.prove(upper_bound_);
    share.incumbent_optimal.store(true);
  }
  share.over.store(true);
}

void BestFirstSearch::finish(bool stopped) {
  if (bounded()) {
    finish_bounded();
  } else if (best_goal_.valid() && (!stopped || negative_)) {
    const double metric = task_.metric ? sim_.metric_value(best_goal_state_) : best_goal_state_.time;
    space_.extract(best_goal_, best_goal_state_, metric, result_);
    result_.status = SearchStatus::SOLVED;
    result_.optimal = options_.mode == SearchMode::OPTIMAL && heuristic_.admissible() && !stopped &&
                      options_.precision == 0.0;
  }
  result_.negative_increments = negative_;
  report_progress(true);
}

}  // namespace pddl::planner
