// The forward half of a universal plan: every state reachable from the start
// states on the planner's grid, within the horizon, the goal deadline and
// the global constraints, with the transitions between them.
//
// States are explored one decision instant (tick) at a time: a snap keeps
// the tick, waiting moves to the next one, so the graph is layered by tick
// and the backward pass (cost_to_go.h) can go from the last tick to the
// first. Two states in one cell of the grid are one state: the first one
// reached is the cell's representative and is the one simulated on. No
// dominance prunes anything (a universal plan needs every state); what the
// key leaves out (grid.h: metric-only fluents, safe levels) changes no cost
// to go.
//
// A state is not expanded when the goal is reached there (a plan ends) or
// when it lies past the goal deadline (nothing later reaches the goal). A
// successor that violates a dead bound of the goal (grid.h) is not stored:
// no goal is reachable from it, and the table's header says so for it.
// Per state the explorer keeps its packed key, its edge range, the state it
// was first reached from, and a 32-bit check of its values on a 1024 times
// finer grid (to count cells that merged distinct states); per edge the
// successor, the label and the metric increment. Whole states are kept only
// for the ticks being expanded and for the starts; any other state can be
// rebuilt exactly by simulating again along its first path (reconstruct()).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/policy/grid.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "planner/search/successors.h"
#include "planner/universal/key_store.h"

namespace pddl::planner::universal {

struct Edge {
  std::uint32_t to = 0;
  std::uint32_t label = 0;  // index into ExploredGraph::labels
  double weight = 0.0;      // the metric increment (negated when maximising)
};
static_assert(sizeof(Edge) == 16);

enum class StateKind : std::uint8_t {
  EXPANDED,       // successors generated (possibly none)
  GOAL,           // the goal is reached here: a plan ends
  PAST_DEADLINE,  // later than the goal deadline: no goal is reachable
  DEAD_END,       // ExploreOptions::dead_end proved that no goal is reachable
  UNEXPANDED,     // the exploration stopped (a budget) before reaching it
};

struct ExploreOptions {
  double horizon = 3600.0;
  double time_limit = std::numeric_limits<double>::infinity();
  std::size_t memory_limit_mb = 0;
  double progress_interval = 5.0;
  std::function<void(const std::string&)> progress;  // nullptr = quiet
  // A proof that no goal is reachable from a state (an admissible
  // heuristic's infinity), or nullptr. Such a state is kept, marked, and not
  // expanded: its successors are dead too and stay out of the table.
  std::function<bool(const core::State&)> dead_end;
};

struct ExploreStats {
  std::size_t states = 0, edges = 0, goal_states = 0, past_deadline = 0, dead_ends = 0;
  std::size_t merged = 0;  // successors that fell on a cell held by a different state
  std::size_t ruled_dead = 0;  // successors dead by a bound of the goal (not stored: the header covers them)
  std::int64_t generated = 0;
  std::int64_t ticks = 0;
  double seconds = 0.0;
  std::size_t graph_bytes = 0;
  bool stopped = false;  // a budget ran out
  std::string stop_reason;
  bool negative_increment = false;
};

struct ExploredGraph {
  core::policy::GridSpec spec;
  KeyStore keys{0};
  std::vector<std::uint64_t> edge_range;  // by state: first edge << 16 | count
  std::vector<Edge> edges;
  std::vector<StateKind> kind;            // by state
  std::vector<std::uint32_t> order;       // the states in expansion order
  std::vector<std::size_t> tick_begin;    // into order: the first state of each tick, then the end
  std::vector<std::int64_t> tick_of;      // tick of each block of tick_begin
  std::vector<Label> labels;              // label 0 is waiting
  std::vector<std::uint32_t> roots;       // the start states' ids, in the order given
  std::vector<core::State> root_states;   // the start states, whole
  std::vector<std::uint32_t> parent;      // by state: the state it was first reached from (roots: itself)
  ExploreStats stats;

  std::pair<std::uint64_t, std::uint32_t> edge_span(std::uint32_t s) const {
    return {edge_range[s] >> 16, static_cast<std::uint32_t>(edge_range[s] & 0xffffU)};
  }
};

// Explores from `starts` (each at a whole tick; the first is normally the
// initial state after Simulator::start). `sim` must use the SEQUENTIAL reading.
ExploredGraph explore(const core::Task& task, core::Simulator& sim, const core::policy::GridSpec& spec,
                      const std::vector<core::State>& starts, const ExploreOptions& options);

// The exact state of `id` (its cell's representative), by simulating again
// from its start along the path that first reached it. `sim` must be set up
// as for explore().
core::State reconstruct(const core::Task& task, core::Simulator& sim, const ExploredGraph& graph, std::uint32_t id,
                        double horizon);

// The label's name ("wait", "accelerate", "heat [6]", "heat [open]", "end heat").
std::string label_name(const core::Task& task, const Label& label);

}  // namespace pddl::planner::universal
