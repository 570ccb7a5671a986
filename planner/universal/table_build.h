// From an explored graph and its cost to go to the table file's contents
// (core/policy/policy_table.h): one entry per explored state, its decision
// as a label the validator can resolve by name.
#pragma once

#include <string>

#include "core/policy/policy_table.h"
#include "core/task/task.h"
#include "planner/universal/cost_to_go.h"
#include "planner/universal/explore.h"

namespace pddl::planner::universal {

// The decision of state s as the table stores it: the goal, none (no goal
// reachable, or never expanded), or the label index.
std::uint32_t table_decision(const ExploredGraph& graph, const CostToGo& j, std::uint32_t s);

// Consumes the graph's edges (freed first, to keep the peak low).
core::policy::PolicyTable make_table(const core::Task& task, ExploredGraph& graph, const CostToGo& j,
                                     const std::string& build_json);

}  // namespace pddl::planner::universal
