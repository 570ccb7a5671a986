#include "planner/universal/cost_to_go.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace pddl::planner::universal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One relaxation of state s; true if its cost went down.
bool relax(const ExploredGraph& g, CostToGo& j, std::uint32_t s) {
  const auto [first, count] = g.edge_span(s);
  double best = j.cost[s];
  std::uint32_t choice = j.decision[s];
  for (std::uint64_t e = first; e < first + count; ++e) {
    const Edge& edge = g.edges[e];
    const double c = edge.weight + j.cost[edge.to];
    // A relative hair keeps the first of equal candidates (and stops the
    // tick's iteration from chasing rounding).
    if (c < best - 1e-12 * std::max(1.0, std::fabs(c))) {
      best = c;
      choice = edge.label;
    }
  }
  if (best == j.cost[s]) return false;
  j.cost[s] = best;
  j.decision[s] = choice;
  return true;
}

}  // namespace

CostToGo solve_cost_to_go(const ExploredGraph& g) {
  const auto start = std::chrono::steady_clock::now();
  CostToGo j;
  const std::size_t n = g.keys.size();
  j.cost.assign(n, kInf);
  j.decision.assign(n, kNoDecision);
  for (std::size_t s = 0; s < n; ++s) {
    if (g.kind[s] == StateKind::GOAL) j.cost[s] = 0.0;
  }
  for (std::size_t t = g.tick_begin.size() - 1; t-- > 0;) {
    const std::size_t begin = g.tick_begin[t], end = g.tick_begin[t + 1];
    // Snap successors are mostly expanded after their parents: a pass from
    // the back settles them first. More passes only for edges that point
    // back within the instant.
    bool changed = true;
    for (std::size_t pass = 0; changed; ++pass) {
      if (pass > end - begin + 1) {
        j.negative_cycle = true;
        return j;
      }
      changed = false;
      for (std::size_t i = end; i-- > begin;) {
        const std::uint32_t s = g.order[i];
        if (g.kind[s] == StateKind::EXPANDED) changed = relax(g, j, s) || changed;
      }
    }
  }
  j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return j;
}

std::vector<std::uint32_t> follow_decisions(const ExploredGraph& g, const CostToGo& j, std::uint32_t from,
                                            std::vector<std::uint32_t>* states) {
  std::vector<std::uint32_t> labels;
  if (!std::isfinite(j.cost[from])) return labels;
  std::uint32_t s = from;
  if (states) states->push_back(s);
  while (g.kind[s] != StateKind::GOAL && labels.size() <= g.keys.size()) {
    const auto [first, count] = g.edge_span(s);
    // A state has one edge per label (one wait, each snap once).
    const std::uint32_t label = j.decision[s];
    bool found = false;
    for (std::uint64_t e = first; e < first + count && !found; ++e) {
      if (g.edges[e].label == label) {
        found = true;
        s = g.edges[e].to;
      }
    }
    if (!found) break;
    labels.push_back(label);
    if (states) states->push_back(s);
  }
  return labels;
}

}  // namespace pddl::planner::universal
