// Exit codes shared by every executable of the project (planner, validate,
// pddl_parse). Documented in docs/exit-codes.md and the README; scripts and
// tests rely on them, so a code never changes its meaning.
#pragma once

namespace pddl {

enum ExitCode : int {
  EXIT_SOLVED = 0,        // planner: plan found (and validated); validate: plan valid
  EXIT_INTERNAL = 1,      // a bug: an exception reached main
  EXIT_USAGE = 2,         // bad command line (option values, output paths)
  EXIT_INPUT = 3,         // bad input: syntax, types, missing external library, bad plan text
  EXIT_UNSOLVABLE = 4,    // planner: no plan within the horizon (search space exhausted)
  EXIT_TIME_LIMIT = 5,    // --time-limit reached (whole run, wall clock)
  EXIT_MEMORY_LIMIT = 6,  // --memory-limit reached (resident memory of the whole run)
  EXIT_PLAN_INVALID = 7,  // validate: plan invalid; planner: plan found but fails validation
  EXIT_INTERRUPTED = 8,   // SIGINT or SIGTERM
  EXIT_WRITE_FAILED = 9,  // an output the user asked for (a file, stdout) could not be written
};

}  // namespace pddl
