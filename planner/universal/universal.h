// The planner's universal-plan commands (docs/universal.md):
//
//   planner DOMAIN PROBLEM --universal TABLE [--universal-starts P1;P2...]
//       explore every state reachable from the initial state (and from the
//       initial state perturbed by each Pi, as extra starts) on the grid,
//       solve the cost to go of each, write the table, report.
//   planner DOMAIN PROBLEM --policy TABLE [--state FILE|JSON [--verify]] [--export FILE]
//       check the table against the task, then look a state up (and, with
//       --verify, compare with blind A* from that state), or export the
//       table as JSON lines.
//
// run.cc calls run_universal() when either is asked for.
#pragma once

#include <iosfwd>
#include <string>

#include "core/task/task.h"
#include "planner/analysis/task_facts.h"
#include <nlohmann/json_fwd.hpp>

#include "planner/search/search.h"
#include "planner/universal/samples.h"

namespace pddl::planner::universal {

struct UniversalOptions {
  std::string table_out;         // --universal TABLE
  std::string starts;            // --universal-starts "d=+3,charge=-40;d=-2"
  SampleOptions samples;         // --universal-samples FILE and its --samples, --sample-seed, --sample-range
  std::string policy_in;         // --policy TABLE
  std::string state;             // --state: a JSON object, or a file holding one
  bool verify = false;           // --verify: blind A* from --state too
  std::string export_out;        // --export FILE (JSON lines)
  std::size_t export_limit = 0;  // --export-limit N (0 = all)
  // The grid the user asked for on the command line, to be checked against
  // a table's (0 = not given).
  double delta_given = 0.0;
  double precision_given = 0.0;

  bool wanted() const { return !table_out.empty() || !policy_in.empty(); }
};

// `search` gives dt, the horizon, --precision, the goal reading and the
// budgets; `json` (may be null) receives the statistics. Returns the exit
// code (core/load/exit_codes.h).
int run_universal(const core::Task& task, const TaskFacts& facts, const SearchOptions& search,
                  const UniversalOptions& options, bool quiet, nlohmann::json* json, std::ostream& out,
                  std::ostream& err);

}  // namespace pddl::planner::universal
