// `validate DOMAIN PROBLEM --policy TABLE [...]`: the closed-loop runs of
// policy_run.h as the command line asks for them, with a line per run, a
// summary, JSON (--json) and a plot of the first runs (--plot).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "validator/policy_run.h"
#include "validator/trace.h"

namespace pddl::validator {

struct PolicyArgs {
  std::string table;
  std::string perturb;      // --perturb "d+s=+3,charge=-40"
  std::string perturb_at = "0";  // --perturb-at T | random
  std::size_t random = 0;   // --random N
  std::uint64_t seed = 1;   // --seed S
  std::string ranges;       // --perturb-range "d+s=-3:3,v=-0.5:0.5,charge=-40:0"
  std::string starts;       // --starts FILE: whole start states (planner --universal-samples)
  double cost_tolerance = 1e-6;
  std::size_t plot_runs = 6;  // --plot-runs: how many runs the plot shows
  bool wanted() const { return !table.empty(); }
};

// `sim` holds the validator's simulation options (the ordering is set to VAL
// here). `fluents` are the plot's panels (default: every key fluent of the
// table). Returns the exit code: 0 when every run did what the table said,
// 7 when one did not, 3 for a bad table or bad arguments.
int run_policy(const core::Task& task, const PolicyArgs& args, core::SimOptions sim, const std::string& json_out,
               const std::string& plot_out, const std::vector<std::string>& fluents, std::ostream& out,
               std::ostream& err);

// One panel per fluent, every run a line of its own colour (the nominal run
// in black), the perturbation instants as markers.
void write_runs_svg(std::ostream& out, const core::Task& task, const std::vector<ClosedLoopRun>& runs,
                    const std::vector<std::string>& fluents, const std::string& title);

}  // namespace pddl::validator
