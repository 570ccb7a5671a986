// The states a search has seen: the packed state registry (state_registry.h)
// plus the bookkeeping beside each record (path cost, parent, the step that
// led to it), duplicate detection with dominance, and the plan read back
// from a goal record.
//
// Of two states with the same key, one is at least as good as the other if
// it has no higher path cost and is at least as good on every dominance
// fluent, or past the level where that fluent no longer matters at its time
// (safe levels); with time-shift dominance it must also be no later
// (analysis/time_shift.h). A new state that a stored one dominates is not
// kept; stored states that the new one dominates are marked dead and are
// never expanded (again).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"
#include "planner/search/search.h"
#include "planner/search/state_registry.h"
#include "planner/search/successors.h"

namespace pddl::planner {

// Bookkeeping beside each stored state (same index as the registry).
struct NodeInfo {
  double g = 0.0;
  double h = 0.0;
  double time = 0.0;  // of the state: plans are read off these, not the registry
  std::int32_t parent = -1;
  Label label;
  bool closed = false;
  bool dead = false;       // superseded by a state that dominates it
  bool fired_now = false;  // events fired at this instant before the state
  bool ends_now = false;   // the step into it ended a durative action exactly now
};

class SearchSpace {
 public:
  SearchSpace(const core::Task& task, const TaskFacts& facts, const SearchOptions& options);

  // Packs s; true when a stored live state with the same key is at least as
  // good as (s, g). The next add() stores this packed state.
  bool dominated(const core::State& s, double g);
  // The same for the state key_hash() packed last.
  bool dominated_packed(double g);
  // Stores the state packed by the last dominated() call and marks the
  // stored states it dominates dead.
  StateId add(const core::State& s, const NodeInfo& info);

  NodeInfo& node(StateId id) { return nodes_[id.index()]; }
  const NodeInfo& node(StateId id) const { return nodes_[id.index()]; }
  // The whole state of a record not yet expanded; with hash compaction the
  // copy is dropped afterwards (release()).
  void state(StateId id, core::State& out) const;
  void release(StateId id);
  // A record just popped from an open list: false (and ++stale) when it was
  // closed or superseded since it was queued; else it is closed now and its
  // state loaded into `out`.
  bool close(StateId id, core::State& out, std::int64_t& stale);

  // The plan from the root to `goal`, whose state is `goal_state`.
  void extract(StateId goal, const core::State& goal_state, double metric, SearchResult& result) const;

  // The hash of s's key (what duplicate detection compares): equal for
  // states that may be duplicates, the same in every SearchSpace of a task
  // (HDA* shares the states out by it, hda.h). Overwrites the packed state.
  std::uint64_t key_hash(const core::State& s);

  std::size_t size() const { return registry_.size(); }
  std::size_t memory_bytes() const;
  std::size_t pending_growth_bytes() const { return registry_.pending_growth_bytes(); }
  double omission_probability() const { return registry_.omission_probability(); }

 private:
  // `value(x)` gives the candidate's fluent x; only dominance fluents are read.
  template <class Value>
  bool dominates(StateId stored, double g, double time, const Value& value) const;

  const TaskFacts& facts_;
  StateRegistry registry_;
  const core::State* packed_ = nullptr;  // the state packed last (dominated_packed())
  std::vector<NodeInfo> nodes_;
  // With hash compaction: the whole packed state of every node not yet
  // expanded (the registry keeps only signatures).
  std::unordered_map<std::int32_t, std::pair<std::vector<std::uint64_t>, std::uint32_t>> full_;
};

// The plan along `path` (root first, goal last; the records' bookkeeping),
// whose goal state is `goal_state`.
void plan_from_path(const std::vector<NodeInfo>& path, const core::State& goal_state, double metric,
                    SearchResult& result);

}  // namespace pddl::planner
