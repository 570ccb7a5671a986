// validate DOMAIN PROBLEM PLAN: is this plan valid in continuous time, and
// if not, what goes wrong first, when and by how much. Also writes the full
// report as JSON, the fluents over time as CSV, and a plot.
// Exit codes: core/load/exit_codes.h (documented in docs/exit-codes.md).
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/load/cli_checks.h"
#include "core/load/cli_main.h"
#include "core/load/exit_codes.h"
#include "core/load/load.h"
#include "core/load/output_file.h"
#include "core/load/run_limits.h"
#include "core/task/tolerance.h"
#include "validator/check.h"
#include "validator/plan_reader.h"
#include "validator/plot_plan.h"
#include "validator/step_limits.h"
#include "validator/policy_report.h"
#include "validator/trace.h"

namespace {


struct Args {
  std::string domain, problem, plan;
  pddl::validator::CheckOptions check;
  std::string integrator = "auto";
  std::string ordering = "val";
  bool val_slack = false;
  std::string json_out, trace_out, plot_out;
  std::vector<std::string> fluents;
  bool verbose = false;
  bool strict = false;
  std::vector<std::string> external_path;
  bool no_external = false;
  pddl::validator::PolicyArgs policy;  // --policy: run a universal plan in closed loop
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool report_write(const std::string& why) {
  if (!why.empty()) std::cerr << "validate: " << why << '\n';
  return why.empty();
}

// The plot: an SVG, or a PNG that rsvg-convert makes from an SVG. Both
// intermediate files are private temporaries, so no user file is touched
// but the one named by --plot.
bool write_plot(const Args& a, const pddl::core::Task& task, const pddl::validator::CheckResult& result) {
  using namespace pddl::validator;
  std::vector<std::string> unknown;
  std::vector<Series> series = plot_series(task, result, a.fluents, unknown);
  for (const std::string& u : unknown) std::cerr << "validate: --fluents: no fluent named '" << u << "'\n";
  if (series.empty()) std::cerr << "validate: nothing to plot (no fluent changes)\n";
  auto svg = [&](std::ostream& f) {
    write_svg_plot(f, series,
                   plot_options(result, std::string(result.report.valid ? "valid: " : "INVALID: ") + a.plan));
  };
  if (!ends_with(a.plot_out, ".png")) return report_write(pddl::core::write_output_file(a.plot_out, svg));
  pddl::core::TemporaryFile svg_file("plot", ".svg"), png_file("plot", ".png");
  if (svg_file.path().empty() || png_file.path().empty()) {
    return report_write("cannot make a temporary file for the plot");
  }
  if (!report_write(pddl::core::write_output_file(svg_file.path(), svg))) return false;
  std::string error;
  if (!convert_svg_to_png(svg_file.path(), png_file.path(), error)) return report_write(error);
  return report_write(pddl::core::copy_to_output_file(png_file.path(), a.plot_out));
}

nlohmann::json report_json(const Args& a, const pddl::validator::Plan& plan,
                           const pddl::validator::CheckResult& result) {
  nlohmann::json j = pddl::validator::to_json(result.report);
  j["exit_code"] = result.exit_code;
  j["domain"] = a.domain;
  j["problem"] = a.problem;
  nlohmann::json steps = nlohmann::json::array();
  for (const pddl::validator::PlanStep& st : plan.steps) {
    nlohmann::json s = {{"time", st.time}, {"action", st.action}, {"line", st.loc.line}};
    if (st.duration) s["duration"] = *st.duration;
    steps.push_back(std::move(s));
  }
  j["steps"] = std::move(steps);
  j["plan_end"] = plan.end_time ? nlohmann::json(*plan.end_time) : nlohmann::json(nullptr);
  j["goal_at_plan_end"] = result.goal_at_plan_end ? nlohmann::json(*result.goal_at_plan_end)
                                                  : nlohmann::json(nullptr);
  return j;
}

// --json, --trace and --plot; false (with a message) if one was not written.
bool write_outputs(const Args& a, const pddl::core::Task& task, const pddl::validator::Plan& plan,
                   const pddl::validator::CheckResult& result) {
  using pddl::core::write_output_file;
  pddl::core::set_phase("writing outputs");
  bool ok = true;
  if (!a.json_out.empty()) {
    nlohmann::json j = report_json(a, plan, result);
    ok = report_write(write_output_file(a.json_out, [&](std::ostream& f) { f << j.dump(2) << '\n'; })) && ok;
  }
  if (!a.trace_out.empty()) {
    auto csv = [&](std::ostream& f) { pddl::validator::write_trace_csv(f, task, result); };
    ok = report_write(write_output_file(a.trace_out, csv)) && ok;
  }
  if (!a.plot_out.empty()) ok = write_plot(a, task, result) && ok;
  return ok;
}

int stop_code(const char* where) {
  pddl::core::StopReason why = pddl::core::stop_requested();
  std::cerr << "validate: " << pddl::core::describe_stop(why) << " " << where << '\n';
  return pddl::core::exit_code(why);
}

bool stopped() { return pddl::core::stop_requested() != pddl::core::StopReason::NONE; }

pddl::core::IntegratorKind integrator_kind(const std::string& name) {
  using pddl::core::IntegratorKind;
  static const std::map<std::string, IntegratorKind> kinds = {
      {"auto", IntegratorKind::AUTO},   {"exact", IntegratorKind::EXACT},
      {"dp", IntegratorKind::DORMAND_PRINCE}, {"rk4", IntegratorKind::RK4},
      {"euler", IntegratorKind::EULER}};
  return kinds.at(name);
}

pddl::validator::CheckOptions check_options(const Args& a) {
  using namespace pddl;
  validator::CheckOptions opt = a.check;
  opt.integrator = integrator_kind(a.integrator);
  opt.ordering = a.ordering == "val" ? core::Ordering::VAL : core::Ordering::SEQUENTIAL;
  if (a.val_slack) opt.slack = core::tol::kValSlack;
  opt.record_trace = !a.trace_out.empty() || !a.plot_out.empty();
  return opt;
}

// A universal plan as a controller instead of a plan file.
int run_policy(const Args& a, const pddl::core::Task& task, pddl::DiagnosticSink& sink) {
  using namespace pddl;
  sink.print(std::cerr);
  core::SimOptions so;
  so.scan_step = a.check.step;
  so.slack = a.val_slack ? core::tol::kValSlack : a.check.slack;
  so.integrator = integrator_kind(a.integrator);
  return validator::run_policy(task, a.policy, so, a.json_out, a.plot_out, a.fluents, std::cout, std::cerr);
}

int run(Args& a) {
  using namespace pddl;
  std::string clash = core::check_output_paths(
      {{"domain", a.domain}, {"problem", a.problem}, {"plan", a.plan}},
      {{"--json", a.json_out}, {"--trace", a.trace_out}, {"--plot", a.plot_out}});
  if (!clash.empty()) {
    std::cerr << "validate: " << clash << '\n';
    return EXIT_USAGE;
  }
  a.check = check_options(a);
  DiagnosticSink sink(a.strict);
  core::LoadOptions lo;
  lo.strict = a.strict;
  lo.external_path = a.external_path;
  lo.allow_external = !a.no_external;
  std::optional<core::Task> task = core::load_task(a.domain, a.problem, lo, sink);
  if (stopped()) return stop_code("while loading");
  if (!task) {
    sink.print(std::cerr);
    return EXIT_INPUT;
  }
  if (a.policy.wanted()) return run_policy(a, *task, sink);
  if (a.plan.empty()) {
    std::cerr << "validate: a PLAN file (or --policy TABLE) is needed\n";
    return EXIT_USAGE;
  }
  core::set_phase("reading the plan");
  DiagnosticSink plan_sink(a.strict);
  std::optional<validator::Plan> plan = validator::read_plan_file(a.plan, plan_sink);
  if (!plan) {
    sink.print(std::cerr);
    plan_sink.print(std::cerr);
    return EXIT_INPUT;
  }
  if (std::string why = validator::step_size_error(*plan, a.check); !why.empty()) {
    std::cerr << "validate: " << why << '\n';
    return EXIT_USAGE;
  }
  core::set_phase("replaying the plan");
  validator::CheckResult result = validator::check_plan(*task, *plan, a.check, plan_sink);
  if (stopped()) return stop_code("while replaying the plan");
  result.report.plan_file = a.plan;
  sink.print(std::cerr);
  plan_sink.print(std::cerr);
  std::cout << validator::render_text(result.report, a.verbose);
  bool written = write_outputs(a, *task, *plan, result);
  if (stopped()) return stop_code("while writing outputs");
  return written ? result.exit_code : EXIT_WRITE_FAILED;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = pddl::cli;
  Args a;
  pddl::core::RunLimits limits;
  CLI::App app{"Check a PDDL+ plan in continuous time (VAL's reading of plans)"};
  app.add_option("domain", a.domain, "PDDL+ domain file")->required();
  app.add_option("problem", a.problem, "PDDL+ problem file")->required();
  app.add_option("plan", a.plan, "plan file (VAL, ENHSP, UPMurphi/DiNo, Nyx or sequential); not with --policy");
  app.add_option("--step", a.check.step,
                 "longest stretch between checks of events, invariants, constraints (s)")
      ->check(cli::positive())->capture_default_str();
  app.add_option("--tolerance,-t", a.check.tolerance,
                 "steps closer than this are one happening (VAL's -t, s)")
      ->check(cli::non_negative())->capture_default_str();
  app.add_option("--slack", a.check.slack, "comparison slack (0 = exact)")
      ->check(cli::non_negative())->capture_default_str();
  app.add_flag("--val-slack", a.val_slack, "compare with VAL's fixed slack of 1e-4");
  app.add_option("--integrator", a.integrator, "auto (exact where polynomial, else Dormand-Prince) | exact | dp | rk4 | euler")
      ->check(CLI::IsMember({"auto", "exact", "dp", "rk4", "euler"}))->capture_default_str();
  app.add_option("--ordering", a.ordering,
                 "val: same-time steps are one happening, before the events at that instant; "
                 "sequential: events first, then the steps in order (ENHSP, Nyx, DiNo)")
      ->check(CLI::IsMember({"val", "sequential"}))->capture_default_str();
  app.add_option("--horizon", a.check.horizon,
                 "no step may happen (or durative action end) after this time (s); 0 = none")
      ->check(cli::non_negative())->capture_default_str();
  app.add_option("--wait", a.check.wait,
                 "let this much time pass after the last step before checking the goal (s)")
      ->check(cli::non_negative())->capture_default_str();
  app.add_option("--discretise", a.check.discretise,
                 "compare with a discretised planner: events and conditions only at multiples of this "
                 "step (s), which is also the rk4/euler step (0 = continuous time)")
      ->check(cli::non_negative())->capture_default_str();
  app.add_flag("!--allow-initial-events", a.check.check_initial_events,
               "fire events enabled in the initial state (ENHSP) instead of rejecting the plan (VAL)");
  app.add_flag("--end-time", a.check.use_end_time,
               "let time pass to the plan's end (ENHSP @PlanEND) before checking the goal");
  app.add_option("--json", a.json_out, "write the full report as JSON to FILE");
  app.add_option("--trace", a.trace_out, "write every fluent over time as CSV to FILE");
  app.add_option("--trace-step", a.check.trace_step, "sampling interval of --trace and --plot (s)")
      ->check(cli::positive())->capture_default_str();
  app.add_option("--plot", a.plot_out, "draw fluents against time to FILE (.svg, or .png via rsvg-convert)");
  app.add_option("--fluents", a.fluents, "fluents to plot, comma separated (default: all that change)")
      ->delimiter(',');
  app.add_flag("--verbose,-v", a.verbose, "list every happening");
  app.add_flag("--strict", a.strict, "tolerated untidy PDDL becomes an error");
  app.add_option("--external-path", a.external_path, "directory to search for external-function libraries");
  app.add_flag("--no-external", a.no_external, "refuse to load external-function libraries (no code is run)");
  app.add_option("--time-limit", limits.time_limit_s, "seconds of wall-clock time for the whole run")
      ->check(cli::time_limit());
  app.add_option("--memory-limit", limits.memory_limit_mb, "MB of resident memory for the whole run")
      ->check(cli::memory_limit());

  // Closed loop over a universal plan (planner --universal; docs/universal.md).
  pddl::validator::PolicyArgs& p = a.policy;
  app.add_option("--policy", p.table, "run the universal-plan TABLE as a controller instead of checking a plan");
  app.add_option("--perturb", p.perturb, "with --policy: perturb the start, e.g. 'd+s=+3,charge=-40,v=5' (sign: change)");
  app.add_option("--perturb-at", p.perturb_at,
                 "with --policy: the decision instant of the perturbation, in s, or 'random' (default 0: the initial state)");
  app.add_option("--random", p.random, "with --policy: N more runs, perturbed at random within --perturb-range");
  app.add_option("--seed", p.seed, "with --random: the seed of the draws")->capture_default_str();
  app.add_option("--perturb-range", p.ranges, "with --random: 'd+s=-3:3,v=-0.5:0.5:0.25,charge=-40:0' (LO:HI[:STEP])");
  app.add_option("--starts", p.starts, "with --policy: more runs, from the states of FILE (planner --universal-samples)");
  app.add_option("--cost-tolerance", p.cost_tolerance,
                 "with --policy: the paid cost agrees with the table within this, relative")->capture_default_str();
  app.add_option("--plot-runs", p.plot_runs, "with --policy --plot: how many runs to draw")->capture_default_str();
  app.get_option("--policy")->excludes("plan");
  return pddl::parse_and_run(app, argc, argv, "validate", limits, [&] { return run(a); });
}
