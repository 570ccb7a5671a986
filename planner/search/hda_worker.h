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

#include "planner/search/astar_open.h"
#include "planner/search/search_engine.h"

namespace pddl::planner {

// How a successor was reached: its path cost and its parent, a record of
// the thread that generated it.
struct Parent {
  double g = 0.0;
  std::int32_t parent = -1;
  std::int32_t parent_thread = -1;
  Label label;
  bool ends_now = false;
};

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

class HdaWorker final : public SearchEngine {
 public:
  HdaWorker(HdaShared& shared, int me, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
            Heuristic& heuristic, const SearchOptions& options);

  // The owner of a state, from its key hash (the high bits: the registry's
  // own table uses the low ones).
  static int owner_of(std::uint64_t hash, int threads) {
    return static_cast<int>((hash >> 40) % static_cast<std::uint64_t>(threads));
  }
  const NodeInfo& record(std::int32_t id) const { return space_.node(StateId(id)); }
  std::int32_t parent_thread(std::int32_t id) const { return parent_thread_[static_cast<std::size_t>(id)]; }

 private:

  void initialize() override;
  Step step() override;
  void finish(bool stopped) override;
  std::size_t open_size() const override { return open_.size(); }

  // To its owner: this thread (consider() now) or another (the outbox).
  void route(const core::State& s, const Parent& from);
  // `packed`: s is the state SearchSpace packed last (key_hash()).
  void consider(const core::State& s, const Parent& from, bool packed);
  void expand(StateId id, const core::State& s);
  void offer_goal(StateId id, const core::State& s);
  // Sends what the outboxes hold; takes in what the inbox holds.
  void flush();
  void take_inbox();
  bool idle_or_done();

  HdaShared& shared_;
  const int me_;
  const int threads_;
  double metric0_ = 0.0;
  bool idle_ = false;
  int idle_spins_ = 0;
  AStarOpen open_;
  std::uint64_t seq_ = 0;
  std::vector<std::int16_t> parent_thread_;  // by record (at most 256 threads)
  std::vector<std::vector<HdaMessage>> outbox_;
  std::vector<HdaMessage> batch_;
  core::State current_;
};

}  // namespace pddl::planner
