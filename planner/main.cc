// planner DOMAIN PROBLEM: cost-optimal planning on the discretised PDDL+
// model, with the plan checked in continuous time before it is printed.
// Exit codes: core/load/exit_codes.h (documented in docs/exit-codes.md).
#include <iostream>
#include <string>

#include "core/load/cli_main.h"
#include "core/load/exit_codes.h"
#include "planner/cli_options.h"
#include "planner/run.h"

int main(int argc, char** argv) {
  pddl::planner::CommandLine c;
  CLI::App app{"Cost-optimal PDDL+ planner on a time-discretised model"};
  pddl::planner::add_options(app, c);
  return pddl::parse_and_run(app, argc, argv, "planner", c.limits, [&] {
    if (std::string why = pddl::planner::finish_options(app, c); !why.empty()) {
      std::cerr << "planner: " << why << '\n';
      return static_cast<int>(pddl::EXIT_USAGE);
    }
    return pddl::planner::run(c.opt, std::cout, std::cerr);
  });
}
