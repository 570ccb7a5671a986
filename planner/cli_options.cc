#include "planner/cli_options.h"

#include <cmath>

#include "core/load/cli_checks.h"
#include "core/load/output_file.h"

namespace pddl::planner {

namespace {

// Beyond these the run could not end: the search counts time in int64
// ticks of dt, and the plan check scans the horizon in validate-steps.
constexpr double kMaxTicks = 1e10;
constexpr double kMaxValidateSteps = 1e9;

// The checks that involve more than one option, and the output paths; ""
// when the command line is fine.
std::string usage_error(const RunOptions& o) {
  using cli::readable;
  if (o.search.horizon / o.search.dt > kMaxTicks) {
    return "--delta " + readable(o.search.dt) + " over --horizon " + readable(o.search.horizon) +
           " is " + readable(o.search.horizon / o.search.dt) + " ticks, more than " +
           readable(kMaxTicks) + "; give a larger --delta or a shorter --horizon";
  }
  if (o.search.bound >= 0 && o.satisficing) return "--bound needs an optimal search; it cannot go with --satisficing";
  if (o.search.threads > 1 && o.satisficing) return "--threads runs A* (HDA*); it cannot go with --satisficing";
  if (o.search.threads > 2 && o.search.bound >= 0) {
    return "--bound runs on at most 2 threads (one finds plans, one proves the bound); give --threads 2";
  }
  if (o.epsilon >= o.search.dt) {
    return "--epsilon " + readable(o.epsilon) + " must be smaller than --delta " +
           readable(o.search.dt) + " (same-instant steps are spaced by epsilon within a tick)";
  }
  if (!o.no_validate && o.search.horizon / o.validate_scan > kMaxValidateSteps) {
    return "--validate-step " + readable(o.validate_scan) + " over --horizon " +
           readable(o.search.horizon) + " is " + readable(o.search.horizon / o.validate_scan) +
           " checks, more than " + readable(kMaxValidateSteps) + "; give a larger --validate-step";
  }
  return core::check_output_paths({{"domain", o.domain}, {"problem", o.problem}},
                                        {{"--plan-out", o.plan_out}, {"--json", o.json_out}});
}

// Universal plans (docs/universal.md): a table of the optimal decision from
// every reachable state, and queries of one.
void add_universal_options(CLI::App& app, universal::UniversalOptions& u) {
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
}


}  // namespace

void add_options(CLI::App& app, CommandLine& c) {
  RunOptions& opt = c.opt;
  core::RunLimits& limits = c.limits;
  app.add_option("domain", opt.domain, "PDDL+ domain file")->required();
  app.add_option("problem", opt.problem, "PDDL+ problem file (may be omitted if the domain file holds it)");
  app.add_flag("--parse-only", opt.parse_only, "parse and type-check both files, print a summary");
  app.add_flag("--strict", opt.strict, "tolerated untidy input becomes an error");
  app.add_option("--delta", opt.search.dt, "planning time step dt in seconds")->check(cli::positive());
  app.add_option("--horizon", opt.search.horizon, "no plan may go past this time (s)")->check(cli::positive());
  app.add_option("--heuristic", opt.heuristic, "auto (default) | blind | trr | progress (admissible) | goal-count (inadmissible)");
  app.add_flag("--satisficing", opt.satisficing, "greedy best-first search only: fast, not optimal");
  app.add_flag("--optimal", opt.optimal, "A* only, no greedy first plan (default: anytime, A* with a greedy first plan "
                                         "when A* takes more than a second)");
  app.add_option("--bound", opt.search.bound,
                 "bounded-suboptimal search: a plan of cost at most (1 + W) times the optimum, with the proven gap; "
                 "with --optimal it stops there, else it goes on to improve the plan and the bound")
      ->check(cli::non_negative());
  app.add_option("--threads", opt.search.threads,
                 "hash-distributed A* (HDA*) on N threads: the same optimal cost, the work shared by state hash; "
                 "with --bound, 2: one thread finds plans, one proves the bound")
      ->check(cli::count_in(1, 256));
  app.add_option("--precision", opt.search.precision,
                 "merge states whose fluents agree on this grid (approximate; 0 = exact)")->check(cli::non_negative());
  app.add_flag("--no-dominance", opt.no_dominance, "compare every fluent exactly in duplicate detection");
  app.add_flag("--hash-compaction", opt.search.hash_compaction,
               "store only a 64-bit signature of each state's key (less memory; the chance of a wrong prune is reported)");
  app.add_option("--time-limit", limits.time_limit_s,
                 "seconds of wall-clock time for the whole run (parsing to the plan check)")->check(cli::time_limit());
  app.add_option("--memory-limit", limits.memory_limit_mb,
                 "MB of resident memory for the whole run")->check(cli::memory_limit());
  app.add_option("--plan-out", opt.plan_out, "write the plan to FILE as well as to stdout");
  app.add_option("--json", opt.json_out, "write statistics and the plan as JSON to FILE");
  app.add_option("--epsilon", opt.epsilon, "spacing of same-instant steps in the written plan (s)")
      ->check(cli::number_in(1e-9, 1e9));
  app.add_flag("--no-validate", opt.no_validate, "do not check the plan in continuous time");
  app.add_option("--refine", opt.refine, "if the plan fails the check, halve dt and search again, up to N times")
      ->check(cli::count_in(0, 30));
  app.add_option("--validate-step", opt.validate_scan,
                 "longest stretch between condition checks when validating (s)")->check(cli::positive());
  app.add_option("--external-path", opt.external_path, "directory to search for external-function libraries");
  app.add_flag("--allow-initial-events", opt.allow_initial_events,
               "fire events enabled in the initial state first (ENHSP, Nyx, DiNo) instead of rejecting the problem (VAL)");
  app.add_flag("--no-external", opt.no_external, "refuse to load external-function libraries (no code is run)");
  app.add_flag("--goal-at-last-step", c.goal_at_last_step,
               "the goal must hold at the plan's last happening, as VAL checks it (default: a goal that processes "
               "reach while the plan waits is a plan; it ends with '; t: @PlanEND')");
  app.add_flag("--wait-for-goal", c.wait_for_goal, "the default (kept for old scripts)");
  app.add_flag("--report", opt.report, "print a timeline of the plan and a summary (like the paper's Tables 2-3)");
  app.add_flag("--no-jumps", c.no_jumps, "let time pass one tick at a time even where nothing can be decided (for comparison)");
  app.add_flag("--explain", opt.explain,
               "print what the planner proved about the task before searching (fluent roles, time shift, landmarks, chains)");
  app.add_flag("--quiet", opt.quiet, "no progress or statistics on stderr");

  add_universal_options(app, opt.universal);
}

std::string finish_options(const CLI::App& app, CommandLine& c) {
  RunOptions& opt = c.opt;
  if (std::string why = usage_error(opt); !why.empty()) return why;
  // The search's own check also counts the registry's next doubling.
  opt.search.memory_limit_mb = static_cast<std::size_t>(std::ceil(c.limits.memory_limit_mb));
  opt.search.wait_for_goal = !c.goal_at_last_step;
  opt.search.jump = !c.no_jumps;
  // A table records its grid: one asked for here must be the table's.
  if (app.count("--delta")) opt.universal.delta_given = opt.search.dt;
  if (app.count("--precision")) opt.universal.precision_given = opt.search.precision;
  return "";
}

}  // namespace pddl::planner
