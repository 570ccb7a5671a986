// What one worker of hash-distributed A* does with the states it owns, the
// same whether its peers are threads (hda_worker.h) or MPI ranks
// (mpi/mpi_worker.h): a state goes to the worker its key hash names; the
// owner checks it against its records (dominance), evaluates it, cuts it by
// the incumbent and queues it; popping, it closes, offers goals and expands.
// How states travel, where the incumbent lives and how the search ends are
// the subclass's.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "planner/search/astar_open.h"
#include "planner/search/search_engine.h"

namespace pddl::planner {

// How a successor was reached: its path cost and its parent, a record of
// the worker (thread or rank) that generated it.
struct Parent {
  double g = 0.0;
  std::int32_t parent = -1;
  std::int32_t parent_thread = -1;  // the worker holding `parent`
  Label label;
  bool ends_now = false;
};

class OwnerWorker : public SearchEngine {
 public:
  // The owner of a state, from its key hash (the high bits: the registry's
  // own table uses the low ones).
  static int owner_of(std::uint64_t hash, int workers) {
    return static_cast<int>((hash >> 40) % static_cast<std::uint64_t>(workers));
  }
  const NodeInfo& record(std::int32_t id) const { return space_.node(StateId(id)); }
  // The least f on the open list (stale entries included, so never above
  // the least live one); infinity when it is empty.
  double least_open_f() const { return open_.empty() ? std::numeric_limits<double>::infinity() : open_.top().f; }
  // The worker that holds record id's parent.
  std::int32_t parent_worker(std::int32_t id) const { return parent_worker_[static_cast<std::size_t>(id)]; }

 protected:
  OwnerWorker(int me, int workers, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
              Heuristic& heuristic, const SearchOptions& options)
      : SearchEngine(task, sim, facts, heuristic, options), me_(me), workers_(workers) {}

  // Every worker simulates the start (the same on each, so the same
  // metric0); only worker 0 routes the root. False: it is invalid (on all).
  bool start_root();
  // To its owner: this worker (consider() now) or another (send_away()).
  void route(const core::State& s, const Parent& from);
  // `packed`: s is the state SearchSpace packed last (key_hash()).
  void consider(const core::State& s, const Parent& from, bool packed);
  // Pops open states until one below the incumbent is live, and offers it
  // as a goal or expands it. False when none is left below the incumbent.
  bool work_once();
  // Is an open state left below the incumbent (stale ones included)?
  bool has_work() const { return !open_.empty() && open_.top().f < incumbent() - 1e-9; }
  std::size_t open_size() const override { return open_.size(); }

  virtual double incumbent() const = 0;
  virtual void send_away(int owner, const core::State& s, const Parent& from) = 0;
  virtual void offer_goal(StateId id, const core::State& s) = 0;
  virtual void after_expand() {}

  const int me_;
  const int workers_;

 private:
  void expand(StateId id, const core::State& s);

  double metric0_ = 0.0;
  AStarOpen open_;
  std::uint64_t seq_ = 0;
  std::vector<std::int32_t> parent_worker_;  // by record
  core::State current_;
};

}  // namespace pddl::planner
