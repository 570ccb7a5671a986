// planner DOMAIN PROBLEM: cost-optimal planning on the discretised PDDL+
// model, with the plan checked in continuous time before it is printed.
// Exit codes: core/load/exit_codes.h (documented in the README).
#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/load/cli_main.h"
#include "core/load/exit_codes.h"
#include "core/load/load.h"
#include "planner/run.h"

int main(int argc, char** argv) {
  pddl::planner::RunOptions opt;
  CLI::App app{"Cost-optimal PDDL+ planner on a time-discretised model"};
  app.add_option("domain", opt.domain, "PDDL+ domain file")->required();
  app.add_option("problem", opt.problem, "PDDL+ problem file (may be omitted if the domain file holds it)");
  app.add_flag("--parse-only", opt.parse_only, "parse and type-check both files, print a summary");
  app.add_flag("--strict", opt.strict, "tolerated untidy input becomes an error");
  app.add_option("--delta", opt.search.dt, "planning time step dt in seconds")->check(CLI::PositiveNumber);
  app.add_option("--horizon", opt.search.horizon, "no plan may go past this time (s)")->check(CLI::PositiveNumber);
  app.add_option("--heuristic", opt.heuristic, "auto (default) | blind | trr | progress (admissible) | goal-count (inadmissible)");
  app.add_flag("--satisficing", opt.satisficing, "greedy best-first search only: fast, not optimal");
  app.add_flag("--optimal", opt.optimal, "A* only, no greedy first plan (default: anytime, A* with a greedy first plan "
                                         "when A* takes more than a second)");
  app.add_option("--precision", opt.search.precision,
                 "merge states whose fluents agree on this grid (approximate; 0 = exact)")->check(CLI::NonNegativeNumber);
  app.add_flag("--no-dominance", opt.no_dominance, "compare every fluent exactly in duplicate detection");
  app.add_flag("--hash-compaction", opt.search.hash_compaction,
               "store only a 64-bit signature of each state's key (less memory; the chance of a wrong prune is reported)");
  app.add_option("--time-limit", opt.search.time_limit, "seconds of search")->check(CLI::PositiveNumber);
  app.add_option("--memory-limit", opt.search.memory_limit_mb, "MB of resident memory");
  app.add_option("--plan-out", opt.plan_out, "write the plan to FILE as well as to stdout");
  app.add_option("--json", opt.json_out, "write statistics and the plan as JSON to FILE");
  app.add_option("--epsilon", opt.epsilon, "spacing of same-instant steps in the written plan (s)")->check(CLI::PositiveNumber);
  app.add_flag("--no-validate", opt.no_validate, "do not check the plan in continuous time");
  app.add_option("--refine", opt.refine, "if the plan fails the check, halve dt and search again, up to N times");
  app.add_option("--validate-step", opt.validate_scan,
                 "longest stretch between condition checks when validating (s)")->check(CLI::PositiveNumber);
  app.add_option("--external-path", opt.external_path, "directory to search for external-function libraries");
  bool goal_at_last_step = false;
  app.add_flag("--goal-at-last-step", goal_at_last_step,
               "the goal must hold at the plan's last happening, as VAL checks it (default: a goal that processes "
               "reach while the plan waits is a plan; it ends with '; t: @PlanEND')");
  bool wait_for_goal = false;
  app.add_flag("--wait-for-goal", wait_for_goal, "the default (kept for old scripts)");
  app.add_flag("--report", opt.report, "print a timeline of the plan and a summary (like the paper's Tables 2-3)");
  app.add_flag("--explain", opt.explain,
               "print what the planner proved about the task before searching (fluent roles, time shift, landmarks, chains)");
  app.add_flag("--quiet", opt.quiet, "no progress or statistics on stderr");

  // Universal plans (docs/universal.md): a table of the optimal decision from
  // every reachable state, and queries of one.
  pddl::planner::universal::UniversalOptions& u = opt.universal;
  app.add_option("--universal", u.table_out,
                 "explore every reachable state on the grid (--delta, --precision), solve each one's optimal "
                 "cost to go, and write the table to FILE");
  app.add_option("--universal-starts", u.starts,
                 "more starts for --universal: the initial state perturbed, e.g. 'd+s=+3,charge=-40;v=0.5'");
  app.add_option("--universal-samples", u.samples.out,
                 "with --universal: write perturbed starts drawn from the table's own states to FILE");
  app.add_option("--samples", u.samples.count, "with --universal-samples: how many")->capture_default_str();
  app.add_option("--sample-seed", u.samples.seed, "with --universal-samples: the seed")->capture_default_str();
  app.add_option("--sample-range", u.samples.ranges,
                 "with --universal-samples: how far from the nominal run (FLUENT=LO:HI[:STEP],...)")->capture_default_str();
  app.add_option("--policy", u.policy_in, "read the table FILE (checked against DOMAIN PROBLEM)");
  app.add_option("--state", u.state,
                 "with --policy: look up this state (a JSON object or a file holding one, over the initial state)");
  app.add_flag("--verify", u.verify, "with --policy --state: also run blind A* from the state and compare");
  app.add_option("--export", u.export_out, "with --policy: write the table as JSON lines to FILE");
  app.add_option("--export-limit", u.export_limit, "with --export: at most N entries (0 = all)");
  app.get_option("--universal")->excludes("--policy");
  return pddl::parse_and_run(app, argc, argv, "planner",
                             [&] {
                               opt.search.wait_for_goal = !goal_at_last_step;
                               // A table records its grid: one asked for here must be the table's.
                               if (app.count("--delta")) u.delta_given = opt.search.dt;
                               if (app.count("--precision")) u.precision_given = opt.search.precision;
                               return pddl::planner::run(opt, std::cout, std::cerr);
                             });
}
