#include "planner/search/hda_worker.h"

#include <chrono>
#include <thread>
#include <utility>

namespace pddl::planner {

HdaWorker::HdaWorker(HdaShared& shared, int me, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                     Heuristic& heuristic, const SearchOptions& options)
    : SearchEngine(task, sim, facts, heuristic, options),
      shared_(shared), me_(me), threads_(static_cast<int>(shared.inbox.size())),
      outbox_(shared.inbox.size()) {}

void HdaWorker::initialize() {
  // Every thread simulates the start (the same on each, so the same
  // metric0); only the first one sends the root to its owner.
  core::State s0;
  if (!start_state(s0)) return;
  metric0_ = path_metric(s0);
  if (me_ != 0) return;
  route(s0, Parent{});
  flush();
}

void HdaWorker::route(const core::State& s, const Parent& from) {
  const int owner = owner_of(space_.key_hash(s), threads_);
  if (owner == me_) {
    consider(s, from, true);  // packed by key_hash() just now
  } else {
    outbox_[static_cast<std::size_t>(owner)].push_back(HdaMessage{s, from});
  }
}

// As BestFirstSearch::consider, at the owner: dominance, heuristic, cut by
// the incumbent, open list.
void HdaWorker::consider(const core::State& s, const Parent& from, bool packed) {
  ++stats_.generated;
  if (packed ? space_.dominated_packed(from.g) : space_.dominated(s, from.g)) {
    ++stats_.dominated;
    return;
  }
  ++stats_.evaluated;
  const double h = heuristic_.estimate(s);
  if (h == kDeadEnd || from.g + h >= shared_.incumbent.load(std::memory_order_relaxed) - 1e-9) {
    ++stats_.dead_ends;
    return;
  }
  NodeInfo info{from.g, h, s.time, from.parent, from.label, false, false, !s.fired_now.empty(), from.ends_now};
  const StateId id = space_.add(s, info);
  parent_thread_.push_back(static_cast<std::int16_t>(from.parent_thread));
  open_.push({from.g + h, h, seq_++, id.value()});
}

void HdaWorker::expand(StateId id, const core::State& s) {
  ++stats_.expanded;
  successors_.generate(s, prunes_, [&](const Label& label, const core::State& succ) {
    route(succ, Parent{path_metric(succ) - metric0_, id.value(), me_, label, ends_now(s, succ)});
  });
}

void HdaWorker::offer_goal(StateId id, const core::State& s) {
  const double g = space_.node(id).g;
  std::lock_guard<std::mutex> hold(shared_.goal_lock);
  if (g >= shared_.incumbent.load()) return;
  shared_.incumbent.store(g);
  shared_.goal_thread = me_;
  shared_.goal_id = id.value();
  shared_.goal_state = s;
}

void HdaWorker::flush() {
  for (std::size_t t = 0; t < outbox_.size(); ++t) {
    std::vector<HdaMessage>& out = outbox_[t];
    if (out.empty()) continue;
    // Counted before they can be taken in (see the header).
    shared_.work.fetch_add(static_cast<std::int64_t>(out.size()));
    HdaInbox& in = shared_.inbox[t];
    std::lock_guard<std::mutex> hold(in.lock);
    for (HdaMessage& m : out) in.messages.push_back(std::move(m));
    in.has_mail.store(true, std::memory_order_release);
    out.clear();
  }
}

void HdaWorker::take_inbox() {
  {
    HdaInbox& in = shared_.inbox[static_cast<std::size_t>(me_)];
    if (!in.has_mail.load(std::memory_order_acquire)) return;  // no lock while nothing came
    std::lock_guard<std::mutex> hold(in.lock);
    batch_.swap(in.messages);
    in.has_mail.store(false, std::memory_order_relaxed);
  }
  if (idle_) {  // busy again before the messages stop counting
    shared_.work.fetch_add(1);
    idle_ = false;
    idle_spins_ = 0;
  }
  for (const HdaMessage& m : batch_) consider(m.state, m.from, false);
  shared_.work.fetch_sub(static_cast<std::int64_t>(batch_.size()));
  batch_.clear();
}

// Nothing here can beat the incumbent: wait for messages, or for all to be
// idle (the header's count).
bool HdaWorker::idle_or_done() {
  if (!idle_) {
    idle_ = true;
    shared_.work.fetch_sub(1);
  }
  if (shared_.work.load() == 0) return true;
  // Spin a little (a message usually comes soon), then sleep, so that an
  // idle thread does not take a core from busy ones.
  if (++idle_spins_ < 64) {
    std::this_thread::yield();
  } else {
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return false;
}

SearchEngine::Step HdaWorker::step() {
  if (shared_.abort.load(std::memory_order_relaxed)) return Step::DONE;
  take_inbox();
  const double incumbent = shared_.incumbent.load(std::memory_order_relaxed);
  while (!open_.empty() && open_.top().f < incumbent - 1e-9) {
    const AStarEntry top = open_.top();
    open_.pop();
    const StateId id(top.id);
    if (!space_.close(id, current_, stats_.reopened_stale)) continue;
    stats_.last_f = top.f;
    if (is_goal(id, current_)) {
      offer_goal(id, current_);  // the others go on until none can beat it
    } else {
      expand(id, current_);
      flush();
    }
    return Step::CONTINUE;
  }
  return idle_or_done() ? Step::DONE : Step::CONTINUE;
}

void HdaWorker::finish(bool stopped) {
  if (stopped) shared_.abort.store(true);  // a limit here ends them all
  report_progress(true);
}

}  // namespace pddl::planner
