// One thread of hash-distributed A* (hda.h): it owns the states whose key
// hash falls to it, with its own open list, search space (duplicate
// detection and dominance), simulator and heuristic. A successor owned by
// another thread is sent to that thread's inbox; the owner checks it
// against its records, evaluates it and queues it.
//
// Termination: `work` counts the threads that are busy plus the messages
// sent and not yet taken in. A thread becomes busy (+1) before it takes in
// what its inbox holds (-k once taken in), and only a busy thread sends
// (+k). So work is 0 only when every thread is idle and no message is on
// its way, and then nothing can make it rise again: the search is over. A
// thread is idle when its inbox is empty and nothing it holds open has
// f below the incumbent's cost, shared by all of them.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <queue>
#include <vector>

#include "planner/search/owner_worker.h"

namespace pddl::planner {

// A successor on its way to its owner.
struct HdaMessage {
  core::State state;
  Parent from;
};

struct HdaInbox {
  std::mutex lock;
  std::vector<HdaMessage> messages;
  std::atomic<bool> has_mail{false};  // messages is not empty (set and cleared under the lock)
};

// What the threads share: inboxes, the termination count, the incumbent.
struct HdaShared {
  explicit HdaShared(int threads) : inbox(static_cast<std::size_t>(threads)), work(threads) {}
  std::vector<HdaInbox> inbox;
  std::atomic<std::int64_t> work;
  std::atomic<bool> abort{false};  // a limit or an error on some thread
  std::atomic<double> incumbent{std::numeric_limits<double>::infinity()};
  std::mutex goal_lock;  // guards the three below, written with incumbent
  std::int32_t goal_thread = -1;
  std::int32_t goal_id = -1;
  core::State goal_state;
};

class HdaWorker final : public OwnerWorker {
 public:
  HdaWorker(HdaShared& shared, int me, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
            Heuristic& heuristic, const SearchOptions& options);

 private:
  void initialize() override;
  Step step() override;
  void finish(bool stopped) override;

  double incumbent() const override { return shared_.incumbent.load(std::memory_order_relaxed); }
  void send_away(int owner, const core::State& s, const Parent& from) override;
  void offer_goal(StateId id, const core::State& s) override;
  void after_expand() override { flush(); }
  // Sends what the outboxes hold; takes in what the inbox holds.
  void flush();
  void take_inbox();
  bool idle_or_done();

  HdaShared& shared_;
  bool idle_ = false;
  int idle_spins_ = 0;
  std::vector<std::vector<HdaMessage>> outbox_;
  std::vector<HdaMessage> batch_;
};

}  // namespace pddl::planner
