// Checking a plan against a grounded task: the heart of `validate`.
//
// check_plan() turns a Plan as read from a file (plan.h) into a verdict: it
// drops steps that name processes or events (ENHSP logs list them), resolves
// the names with core::resolve_plan, replays the steps with core::replay in
// VAL's reading (one happening per group of steps closer than the
// tolerance, plan actions before the events triggered at their instant) and
// fills a Report: valid or not, the metric's final value, and the first
// violation with what, when, both sides of the comparison and the state.
// While replaying it can record a trace (every fluent at a fixed resolution
// and every discrete change) for CSV output and plots (plot_plan.h).
//
// An unknown action (a name that is not a ground action of the task) in
// otherwise well-formed plan text is a plan error, not an input error: the
// plan is invalid (exit 7), as VAL calls it a bad plan; the violation kind is
// "unknown-action" and the message is located at the step (plan.txt:L:C).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/replay.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "parser/diagnostics.h"
#include "validator/plan.h"
#include "validator/report.h"

namespace pddl::validator {

struct CheckOptions {
  core::IntegratorKind integrator = core::IntegratorKind::AUTO;
  // Longest stretch between two checks of the watched conditions (the
  // simulator's scan_step): a condition that turns and turns back within
  // less than this can be missed; crossings found are located to 1e-9 s.
  double step = 0.01;
  // VAL's -t: steps closer than this form one happening.
  double tolerance = 0.001;
  // Comparison slack: 0 = exact, core::tol::kValSlack = VAL.
  double slack = 0.0;
  // VAL (default): same-time steps are one happening, before the events
  // triggered at that instant. SEQUENTIAL: the discretised planners' reading
  // (ENHSP, Nyx, DiNo): triggered events first, then the steps one by one.
  core::Ordering ordering = core::Ordering::VAL;
  // For comparison with the discretised planners (ENHSP, DiNo, UPMurphi):
  // > 0 = events and conditions are checked only at multiples of this step
  // (no crossing location), and RK4/Euler integrate with it as their fixed
  // step (with EULER: ENHSP's reading). 0 = continuous time.
  double discretise = 0.0;
  // VAL's rule that no event may be enabled in the initial state; ENHSP
  // fires such events instead (false).
  bool check_initial_events = true;
  // ENHSP's @PlanEND: let time pass to the plan's end_time before the goal
  // is checked. VAL does not read it, so it is off by default.
  bool use_end_time = false;
  // Let this much time pass after the last step before the goal is checked
  // (for plans of planners that wait for the goal without saying so, like
  // Nyx). 0 = none; with use_end_time the later of the two ends counts.
  double wait = 0.0;
  // No step may happen, and no durative action end, after this time
  // (the planner's --horizon). 0 = no horizon.
  double horizon = 0.0;
  // Record a trace (samples every trace_step seconds plus every discrete
  // change) for --trace and --plot.
  bool record_trace = false;
  double trace_step = 0.1;
};

// One discrete change seen during the replay.
struct HappeningRecord {
  double time = 0.0;
  core::Subject subject = core::Subject::NONE;
  std::int32_t index = -1;
  std::string label;  // "action (accelerate)", "event (max-distance)", ...
  std::vector<double> values;  // the fluents after the change, by NumVarId
};

// The fluents over time: one row per sample and per happening, in time order.
struct TraceRecord {
  std::vector<double> times;
  std::vector<std::vector<double>> values;  // [row][NumVarId]
  std::vector<std::string> labels;          // per row: empty for samples
};

struct CheckResult {
  Report report;
  int exit_code = 0;  // pddl::EXIT_SOLVED, EXIT_PLAN_INVALID
  // The machine-readable cause (also in report.first_violation->kind).
  core::Outcome outcome;  // ok unless the simulator found a violation
  bool goal_reached = false;
  int failed_step = -1;   // index into Plan::steps of the step at fault
  // With use_end_time off and a plan end_time later than the last step: does
  // the goal hold there? (nullopt when not computed.)
  std::optional<bool> goal_at_plan_end;
  core::State final_state;
  std::vector<HappeningRecord> happenings;
  TraceRecord trace;  // filled when options.record_trace
};

// `sink` gets the located message of an unknown action or a missing
// duration (as an error) and a note per dropped process/event step.
CheckResult check_plan(const core::Task& task, const Plan& plan, const CheckOptions& options,
                       DiagnosticSink& sink);

// The infix text of an expression, e.g. "(cost + 1)", with task names.
std::string expression_text(const core::Task& task, const core::NumExpr& expr);

// "precondition", "invariant", "global-constraint", ...: the kind names the
// report and the JSON use.
const char* violation_kind(core::Violation v);

}  // namespace pddl::validator
