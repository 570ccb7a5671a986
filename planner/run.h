// The planner's main flow, apart from command-line parsing so that tests can
// call it: load, search, write the plan for VAL, check it in continuous
// time, refine dt if asked, report.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "planner/search/search.h"
#include "planner/universal/universal.h"

namespace pddl::planner {

struct RunOptions {
  std::string domain, problem;
  bool parse_only = false;
  bool strict = false;
  SearchOptions search;
  std::string heuristic;  // "" or "auto" (every mode): progress where its bound applies, else trr (both admissible)
  bool satisficing = false;
  bool optimal = false;  // A* only, no greedy first plan
  bool no_dominance = false;
  std::string plan_out, json_out;
  double epsilon = 0.001;
  bool no_validate = false;
  int refine = 0;
  double validate_scan = 0.01;
  std::vector<std::string> external_path;
  // Fire events enabled in the initial state (ENHSP) instead of rejecting
  // the problem, as VAL does [NoEventEnabledInitially]; search and check alike.
  bool allow_initial_events = false;
  bool no_external = false;  // refuse to load external-function libraries
  bool report = false;
  bool explain = false;  // print what the analysis proved about the task (analysis/task_facts.h)
  bool quiet = false;
  universal::UniversalOptions universal;  // --universal, --policy (docs/universal.md)
};

// Returns the process exit code (core/load/exit_codes.h). Stops between
// phases, and the search at its next expansion, once the run's limits say
// so (core/load/run_limits.h).
int run(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pddl::planner
