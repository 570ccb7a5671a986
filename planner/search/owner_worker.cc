#include "planner/search/owner_worker.h"

namespace pddl::planner {

bool OwnerWorker::start_root() {
  core::State s0;
  if (!start_state(s0)) return false;
  metric0_ = path_metric(s0);
  if (me_ == 0) route(s0, Parent{});
  return true;
}

void OwnerWorker::route(const core::State& s, const Parent& from) {
  const int owner = owner_of(space_.key_hash(s), workers_);
  if (owner == me_) {
    consider(s, from, true);  // packed by key_hash() just now
  } else {
    send_away(owner, s, from);
  }
}

// As BestFirstSearch::consider, at the owner: dominance, heuristic, cut by
// the incumbent, open list.
void OwnerWorker::consider(const core::State& s, const Parent& from, bool packed) {
  ++stats_.generated;
  if (packed ? space_.dominated_packed(from.g) : space_.dominated(s, from.g)) {
    ++stats_.dominated;
    return;
  }
  ++stats_.evaluated;
  const double h = heuristic_.estimate(s);
  if (h == kDeadEnd || from.g + h >= incumbent() - 1e-9) {
    ++stats_.dead_ends;
    return;
  }
  NodeInfo info{from.g, h, s.time, from.parent, from.label, false, false, !s.fired_now.empty(), from.ends_now};
  const StateId id = space_.add(s, info);
  parent_worker_.push_back(from.parent_thread);
  open_.push({from.g + h, h, seq_++, id.value()});
}

void OwnerWorker::expand(StateId id, const core::State& s) {
  ++stats_.expanded;
  successors_.generate(s, prunes_, [&](const Label& label, const core::State& succ) {
    route(succ, Parent{path_metric(succ) - metric0_, id.value(), me_, label, ends_now(s, succ)});
  });
  after_expand();
}

bool OwnerWorker::work_once() {
  const double bound = incumbent();
  while (!open_.empty() && open_.top().f < bound - 1e-9) {
    const AStarEntry top = open_.top();
    open_.pop();
    const StateId id(top.id);
    if (!space_.close(id, current_, stats_.reopened_stale)) continue;
    stats_.last_f = top.f;
    if (is_goal(id, current_)) {
      offer_goal(id, current_);  // the others go on until none can beat it
    } else {
      expand(id, current_);
    }
    return true;
  }
  return false;
}

}  // namespace pddl::planner
