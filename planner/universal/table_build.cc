#include "planner/universal/table_build.h"

#include <cmath>

#include "core/sim/replay.h"

namespace pddl::planner::universal {

std::uint32_t table_decision(const ExploredGraph& g, const CostToGo& j, std::uint32_t s) {
  if (g.kind[s] == StateKind::GOAL) return core::policy::kDecisionGoal;
  if (!std::isfinite(j.cost[s]) || j.decision[s] == kNoDecision) return core::policy::kDecisionNone;
  return j.decision[s];
}

core::policy::PolicyTable make_table(const core::Task& task, ExploredGraph& g, const CostToGo& j,
                                     const std::string& build_json) {
  core::policy::PolicyTable t;
  t.domain_name = task.domain_name;
  t.problem_name = task.problem_name;
  t.digest = core::policy::task_digest(task);
  t.spec = g.spec;
  t.build_json = build_json;
  for (const Label& l : g.labels) {
    core::policy::DecisionLabel d;
    if (l.kind == Label::Kind::SNAP) {
      d.wait = false;
      d.kind = l.snap.kind;
      d.name = core::snap_name(task, l.snap);
      d.duration = l.snap.duration;
      d.open = l.snap.open;
    }
    t.labels.push_back(d);
  }
  std::vector<std::uint32_t> decision(g.keys.size());
  for (std::uint32_t s = 0; s < decision.size(); ++s) decision[s] = table_decision(g, j, s);
  // The edges are not needed any more: free them before the table doubles the keys.
  std::vector<Edge>().swap(g.edges);
  std::vector<std::uint64_t>().swap(g.edge_range);
  g.keys.drop_index();
  t.set_packed_entries(g.keys.packer(), g.keys.words(), j.cost, decision);
  return t;
}

}  // namespace pddl::planner::universal
