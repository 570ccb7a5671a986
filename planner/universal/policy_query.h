// `planner --policy TABLE`: read a table, check it against the task and the
// grid asked for, then look a state up (--state), compare the table with
// blind A* from that state (--verify), or export the table (--export).
#pragma once

#include <iosfwd>

#include <nlohmann/json_fwd.hpp>

#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"
#include "planner/search/search.h"
#include "planner/universal/universal.h"

namespace pddl::planner::universal {

int query_policy(const core::Task& task, const TaskFacts& facts, const SearchOptions& search,
                 const UniversalOptions& options, nlohmann::json* json, std::ostream& out, std::ostream& err);

// Blind A* from `state` (which must be at a decision instant with no
// durative action running), on a copy of the task whose initial state it
// is. Sound only when nothing in the task reads the absolute time (the time
// shift analysis proves that; else, or with timed effects, `why_not` is set
// and nothing is searched).
SearchResult blind_search_from(const core::Task& task, const TaskFacts& facts, const core::State& state,
                               const SearchOptions& search, std::string& why_not);

}  // namespace pddl::planner::universal
