// The backward half of a universal plan: the optimal cost to go of every
// explored state and the decision that achieves it.
//
// The cost to go J(s) is 0 where the goal is reached, +inf where no goal is
// reachable, and otherwise the least w(e) + J(e.to) over s's edges, whose
// label is s's decision. Since waiting moves one tick on and a snap keeps
// the tick (explore.h), the ticks are solved from the last to the first:
// within a tick the edges to later ticks are final, and those inside the
// tick are relaxed until nothing changes (Bellman-Ford restricted to the
// tick, so a zero-cost cycle of snaps at one instant is fine). This is the
// backward Dijkstra from the goal states, in the order the layers give for
// free, without reversed edges in memory. A negative increment is allowed
// between ticks; a cycle of negative increments within one would make the
// optimum unbounded, and is reported instead.
//
// Ties go to the first edge in generation order (snaps in task order, then
// waiting), so the table is deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/universal/explore.h"

namespace pddl::planner::universal {

inline constexpr std::uint32_t kNoDecision = 0xffffffffU;

struct CostToGo {
  std::vector<double> cost;            // by state; +inf: no goal reachable
  std::vector<std::uint32_t> decision; // by state: a label index, or kNoDecision (goal or dead end)
  bool negative_cycle = false;
  double seconds = 0.0;
};

CostToGo solve_cost_to_go(const ExploredGraph& graph);

// The labels along the table's decisions from state `from` to a goal (empty
// if none is reachable), and the states passed.
std::vector<std::uint32_t> follow_decisions(const ExploredGraph& graph, const CostToGo& j, std::uint32_t from,
                                            std::vector<std::uint32_t>* states = nullptr);

}  // namespace pddl::planner::universal
