// Exit codes shared by every executable of the project (planner, validate,
// pddl_parse). Documented in the README; scripts and tests rely on them.
#pragma once

namespace pddl {

enum ExitCode : int {
  EXIT_SOLVED = 0,        // planner: plan found (and validated); validate: plan valid
  EXIT_INTERNAL = 1,      // a bug: an exception reached main
  EXIT_USAGE = 2,         // bad command line
  EXIT_INPUT = 3,         // bad input: syntax, types, missing external library, bad plan text
  EXIT_UNSOLVABLE = 4,    // planner: no plan within the horizon (search space exhausted)
  EXIT_TIME_LIMIT = 5,    // planner: --time-limit reached
  EXIT_MEMORY_LIMIT = 6,  // planner: --memory-limit reached
  EXIT_PLAN_INVALID = 7,  // validate: plan invalid; planner: plan found but fails validation
};

}  // namespace pddl
