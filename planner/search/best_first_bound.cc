// Bounded-suboptimal best-first search (SearchOptions::bound): weighted A*
// with a proven lower bound read off a second heap of g + h; the argument
// is in best_first.h.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/search/best_first.h"
#include "planner/search/bounded/bound_share.h"

namespace pddl::planner {

namespace {

// C / L - 1: the plan costs at most this much more than the optimum.
double gap(double cost, double lower) {
  if (cost <= lower + 1e-9) return 0.0;
  return lower > 0.0 ? cost / lower - 1.0 : std::numeric_limits<double>::infinity();
}

}  // namespace

double BestFirstSearch::open_bound() const {
  if (bounded()) return lower_;
  return open_.empty() ? stats_.last_f : open_.top().primary;
}

double BestFirstSearch::least_open_f() {
  while (!by_f_.empty()) {
    const NodeInfo& node = space_.node(StateId(by_f_.top().second));
    if (!node.closed && !node.dead) return by_f_.top().first;
    by_f_.pop();  // expanded from the other heap, or superseded
  }
  return std::numeric_limits<double>::infinity();
}

std::int32_t BestFirstSearch::pop_weighted(std::size_t i) {
  OpenHeap& open = heap(i);
  while (!open.empty()) {
    const std::int32_t id = open.top().id;
    open.pop();
    const NodeInfo& node = space_.node(StateId(id));
    if (node.closed || node.dead) {  // expanded from another heap, or superseded
      ++stats_.reopened_stale;
      space_.release(StateId(id));
      continue;
    }
    // Queued before the plan that now makes it useless: left to the heap of
    // g + h, where its g + h >= C keeps L at C.
    if (node.g + node.h >= upper_bound_ - 1e-9) continue;
    schedule_.popped();
    return id;
  }
  return -1;  // every live record is in every live heap: nothing is open
}

std::int32_t BestFirstSearch::pop_bounded() {
  // A round: the schedule's share of pops of least g + h (none before the
  // first plan), then one from each live weighted heap.
  if (found()) maybe_quiet();
  const std::size_t live = schedule_.live_heaps();
  const std::uint32_t share = found() ? schedule_.f_share() : 0;
  const std::uint32_t round = share + static_cast<std::uint32_t>(live);
  const std::uint32_t at = round == 0 ? 0 : turn_++ % round;
  if (live == 0 || at < share) {
    if (!std::isfinite(least_open_f())) return -1;
    const std::int32_t id = by_f_.top().second;
    by_f_.pop();
    return id;
  }
  std::size_t pick = at - share;  // the pick-th live heap
  for (std::size_t i = 0; i < schedule_.heaps(); ++i) {
    if (!schedule_.live(i)) continue;
    if (pick-- == 0) return pop_weighted(i);
  }
  return -1;
}

void BestFirstSearch::maybe_quiet() {
  const std::uint64_t spell = schedule_.quiet();
  if (spell == 0) return;
  turn_ = 0;
  // Re-key the open records still worth a pop under the new weights.
  for (std::size_t i = 0; i < schedule_.heaps(); ++i) {
    OpenHeap& open = heap(i);
    const double w = schedule_.weight(i);
    std::vector<OpenEntry> keep;
    if (schedule_.live(i)) keep.reserve(open.size());
    for (; !open.empty(); open.pop()) {
      OpenEntry e = open.top();
      const NodeInfo& node = space_.node(StateId(e.id));
      if (!schedule_.live(i) || node.closed || node.dead || node.g + node.h >= upper_bound_ - 1e-9) continue;
      e.primary = node.g + w * node.h;
      keep.push_back(e);
    }
    open = OpenHeap(OpenCompare{}, std::move(keep));
  }
  if (!options_.progress) return;
  std::ostringstream line;
  line.precision(4);
  line << "[bound] weighted A* found nothing cheaper in " << spell << " pops: ";
  if (schedule_.stopped()) {
    line << "it stops; every pop is of least g + h";
    options_.progress(line.str());
    return;
  }
  line << "weights";
  for (std::size_t i = 0; i < schedule_.heaps(); ++i) line << ' ' << schedule_.weight(i);
  if (!options_.share) line << ", " << schedule_.f_share() << " pops of least g + h a round";
  options_.progress(line.str());
}

void BestFirstSearch::announce_bound(const char* why) {
  if (!options_.progress) return;
  std::ostringstream line;
  line.precision(8);
  line << "[bound] " << why << ": cost " << best_g_ << ", lower bound " << lower_ << ", gap "
       << 100.0 * gap(best_g_, lower_) << "% (w " << options_.bound << ") at t=" << elapsed() << " s";
  options_.progress(line.str());
  announced_at_ = elapsed();
}

void BestFirstSearch::offer_plan(double cost, double end_time) {
  if (cost >= best_g_) return;
  best_g_ = cost;
  upper_bound_ = cost;  // states that cannot beat it are cut from now on
  if (options_.share) options_.share->offer(cost);  // by the prover too (bounded_pair.h)
  schedule_.found_plan(end_time / options_.dt);  // [WeightSchedule]: not quiet
  if (++stats_.plans_found == 1) {
    stats_.first_plan_cost = cost;
    stats_.first_plan_seconds = elapsed();
  }
  lower_ = std::max(lower_, std::min(best_g_, least_open_f()));
  announce_bound(("plan " + std::to_string(stats_.plans_found)).c_str());
}

void BestFirstSearch::bounded_goal(StateId id, const core::State& s) {
  const double g = space_.node(id).g;
  if (g >= best_g_) return;
  best_goal_ = id;
  best_goal_state_ = s;
  offer_plan(g, s.time);
}

bool BestFirstSearch::bound_holds() {
  const double before = lower_;
  lower_ = std::max(lower_, std::min(best_g_, least_open_f()));
  if (BoundShare* share = options_.share) {  // the prover's bound (bounded_pair.h)
    lower_ = std::max(lower_, std::min(best_g_, share->proven.load()));
    if (share->over.load()) return true;
  }
  stats_.last_f = lower_;
  if (!found()) return false;
  if (best_g_ <= lower_ + 1e-9) return true;  // C = L: optimal
  // Each rise of L is an improvement of the proof; a line at most every
  // progress interval.
  if (lower_ > before && elapsed() - announced_at_ >= options_.progress_interval) announce_bound("bound");
  return options_.mode == SearchMode::OPTIMAL && best_g_ <= (1.0 + options_.bound) * lower_ + 1e-9;
}

SearchEngine::Step BestFirstSearch::step_bounded() {
  const std::int32_t raw = pop_bounded();
  if (raw < 0) return Step::DONE;  // nothing open: the best plan found (if any) is optimal
  const StateId id(raw);
  NodeInfo& node = space_.node(id);
  node.closed = true;
  space_.state(id, current_);
  space_.release(id);
  if (is_goal(id, current_)) {
    bounded_goal(id, current_);  // with non-negative increments a goal's successors cost no less
  } else {
    expand(id, current_);
  }
  return bound_holds() ? Step::DONE : Step::CONTINUE;
}

void BestFirstSearch::finish_bounded() {
  lower_ = std::max(lower_, std::min(best_g_, least_open_f()));
  if (!best_goal_.valid() || space_.node(best_goal_).g > best_g_) return;  // the offered plan is the best
  const double metric = task_.metric ? sim_.metric_value(best_goal_state_) : best_goal_state_.time;
  space_.extract(best_goal_, best_goal_state_, metric, result_);
  result_.status = SearchStatus::SOLVED;
  const bool sound = heuristic_.admissible() && options_.precision == 0.0;
  result_.optimal = sound && best_g_ <= lower_ + 1e-9;
  if (sound) result_.lower_bound = std::min(lower_, best_g_);
  announce_bound(result_.optimal ? "optimal" : "best plan");
}

}  // namespace pddl::planner
