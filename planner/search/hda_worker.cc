#include "planner/search/hda_worker.h"

#include <chrono>
#include <thread>
#include <utility>

namespace pddl::planner {

HdaWorker::HdaWorker(HdaShared& shared, int me, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                     Heuristic& heuristic, const SearchOptions& options)
    : OwnerWorker(me, static_cast<int>(shared.inbox.size()), task, sim, facts, heuristic, options),
      shared_(shared), outbox_(shared.inbox.size()) {}

void HdaWorker::initialize() {
  if (start_root()) flush();
}

void HdaWorker::send_away(int owner, const core::State& s, const Parent& from) {
  outbox_[static_cast<std::size_t>(owner)].push_back(HdaMessage{s, from});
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
  if (work_once()) return Step::CONTINUE;
  return idle_or_done() ? Step::DONE : Step::CONTINUE;
}

void HdaWorker::finish(bool stopped) {
  if (stopped) shared_.abort.store(true);  // a limit here ends them all
  report_progress(true);
}

}  // namespace pddl::planner
