// The planner's command line, declared once for `planner` (main.cc) and
// `planner-mpi` (mpi_main.cc): its options, the checks that involve more
// than one of them, and what follows from them once they are parsed.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "core/load/run_limits.h"
#include "planner/run.h"

namespace pddl::planner {

struct CommandLine {
  RunOptions opt;
  core::RunLimits limits;
  bool goal_at_last_step = false;
  bool wait_for_goal = false;
  bool no_jumps = false;
};

void add_options(CLI::App& app, CommandLine& c);
// After parsing: "" with the derived options set, or what is wrong with
// the command line (the caller exits with EXIT_USAGE).
std::string finish_options(const CLI::App& app, CommandLine& c);

}  // namespace pddl::planner
