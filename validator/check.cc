#include "validator/check.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include "core/load/exit_codes.h"
#include "core/task/expression.h"
#include "core/task/tolerance.h"
#include "validator/check_hints.h"
#include "validator/trace.h"

namespace pddl::validator {
namespace {

std::string paren(const std::string& name) { return "(" + name + ")"; }

const std::string& subject_name(const core::Task& task, core::Subject s, std::int32_t index) {
  static const std::string none;
  const auto i = static_cast<std::size_t>(index);
  if (index < 0) return none;
  switch (s) {
    case core::Subject::ACTION:
      if (i < task.actions.size()) return task.actions[i].name;
      break;
    case core::Subject::DURATIVE_START:
    case core::Subject::DURATIVE_END:
    case core::Subject::DURATIVE_OVER_ALL:
      if (i < task.durative_actions.size()) return task.durative_actions[i].name;
      break;
    case core::Subject::EVENT:
      if (i < task.events.size()) return task.events[i].name;
      break;
    case core::Subject::PROCESS:
      if (i < task.processes.size()) return task.processes[i].name;
      break;
    default: break;
  }
  return none;
}

core::EvalContext context(const core::Task& task, const core::State& s) {
  return {s.values, s.time, 0.0, &task.externals};
}

// Watches the replay: every discrete change (always, for the report) and,
// when asked, samples of time passing (for the CSV and the plot).
class Recorder : public core::TraceSink {
 public:
  Recorder(const core::Task& task, bool samples, CheckResult& out)
      : task_(task), samples_(samples), out_(out) {}

  void on_sample(double time, const core::State& state) override {
    if (samples_) add_row(time, state, "");
  }

  void on_happening(core::Subject subject, std::int32_t index, double time,
                    const core::State& state) override {
    HappeningRecord h;
    h.time = time;
    h.subject = subject;
    h.index = index;
    h.label = label(subject, index, state);
    h.values = state.values;
    if (samples_) add_row(time, state, h.label);
    out_.happenings.push_back(std::move(h));
  }

 private:
  std::string label(core::Subject subject, std::int32_t index, const core::State& state) const {
    const std::string name = paren(subject_name(task_, subject, index));
    switch (subject) {
      case core::Subject::ACTION: return name;
      case core::Subject::DURATIVE_START: return "start " + name;
      case core::Subject::DURATIVE_END: return "end " + name;
      case core::Subject::EVENT: return "event " + name;
      case core::Subject::PROCESS: {
        const auto& p = task_.processes[static_cast<std::size_t>(index)];
        bool on = core::holds(p.precondition, state.atoms, context(task_, state));
        return "process " + name + (on ? " starts" : " stops");
      }
      case core::Subject::TIMED_EFFECT: {
        const auto i = static_cast<std::size_t>(index);
        return "timed effect at " +
               format_number(i < task_.timed_effects.size() ? task_.timed_effects[i].time : 0.0);
      }
      default: return name;
    }
  }

  void add_row(double time, const core::State& state, const std::string& label) {
    out_.trace.times.push_back(time);
    out_.trace.values.push_back(state.values);
    out_.trace.labels.push_back(label);
  }

  const core::Task& task_;
  bool samples_;
  CheckResult& out_;
};

// Fluents (as "(name)") and true atoms (as 1) of a state.
std::vector<std::pair<std::string, double>> state_listing(const core::Task& task,
                                                          const core::State& s) {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t v = 0; v < task.numvar_names.size() && v < s.values.size(); ++v) {
    out.emplace_back(paren(task.numvar_names[v]), s.values[v]);
  }
  for (std::size_t a = 0; a < task.atom_names.size() && a < s.atoms.size(); ++a) {
    if (s.atoms[a]) out.emplace_back(paren(task.atom_names[a]), 1.0);
  }
  return out;
}

// The part of describe() after "... at t=<time>: ", i.e. the comparison.
std::string comparison_text(const core::Task& task, const core::Outcome& o) {
  std::string text = core::describe(task, o);
  std::size_t at = text.find(" at t=");
  if (at == std::string::npos) return text;
  std::size_t colon = text.find(": ", at);
  return colon == std::string::npos ? "" : text.substr(colon + 2);
}

// The first leaf of the goal that fails in `s`, rendered with its values.
std::string goal_failure(const core::Task& task, const core::Condition& c, const core::State& s,
                         double slack) {
  using K = core::Condition::Kind;
  switch (c.kind) {
    case K::AND:
      for (const core::Condition& k : c.kids) {
        std::string why = goal_failure(task, k, s, slack);
        if (!why.empty()) return why;
      }
      return "";
    case K::OR: {
      for (const core::Condition& k : c.kids) {
        if (goal_failure(task, k, s, slack).empty()) return "";
      }
      return "no alternative of a disjunction holds" +
             (c.kids.empty() ? std::string() : " (first: " + goal_failure(task, c.kids[0], s, slack) + ")");
    }
    case K::ATOM:
      if (s.atoms[c.atom.index()]) return "";
      return paren(task.atom_names[c.atom.index()]) + " is false";
    case K::NOT_ATOM:
      if (!s.atoms[c.atom.index()]) return "";
      return paren(task.atom_names[c.atom.index()]) + " is true";
    case K::COMPARE: {
      core::EvalContext ctx = context(task, s);
      double lhs = core::evaluate(c.comparison.lhs, ctx);
      double rhs = core::evaluate(c.comparison.rhs, ctx);
      if (core::compare_with_slack(lhs, c.comparison.op, rhs, slack)) return "";
      core::Outcome o;
      o.violation = core::Violation::GLOBAL_CONSTRAINT;
      o.time = s.time;
      o.has_comparison = true;
      o.lhs = lhs;
      o.op = c.comparison.op;
      o.rhs = rhs;
      o.comparison = &c.comparison;
      return comparison_text(task, o);
    }
    case K::TRUE: return "";
    case K::FALSE: return "the goal is false";
  }
  return "";
}

std::string what_of(const core::Task& task, const core::Outcome& o) {
  const std::string name = paren(subject_name(task, o.subject, o.index));
  switch (o.violation) {
    case core::Violation::PRECONDITION:
      if (o.subject == core::Subject::DURATIVE_START) return "at-start condition of " + name;
      if (o.subject == core::Subject::DURATIVE_END) return "at-end condition of " + name;
      return "precondition of " + name;
    case core::Violation::DURATION: return "duration constraint of " + name;
    case core::Violation::MUTEX: {
      std::string r = "mutex: " + name;
      if (o.other_subject != core::Subject::NONE) {
        r += " and " + paren(subject_name(task, o.other_subject, o.other));
      }
      return r + " interfere in one happening";
    }
    case core::Violation::INVARIANT: return "invariant (over all) of " + name;
    case core::Violation::GLOBAL_CONSTRAINT: return "global constraint #" + std::to_string(o.index);
    default: {
      std::string r = core::to_string(o.violation);
      if (o.subject != core::Subject::NONE) r += std::string(": ") + core::to_string(o.subject) + " " + name;
      return r;
    }
  }
}

}  // namespace

const char* violation_kind(core::Violation v) {
  switch (v) {
    case core::Violation::NONE: return "none";
    case core::Violation::PRECONDITION: return "precondition";
    case core::Violation::DURATION: return "duration";
    case core::Violation::MUTEX: return "mutex";
    case core::Violation::EVENT_TWICE: return "event-twice";
    case core::Violation::EVENT_NOT_FALSIFIED: return "event-not-falsified";
    case core::Violation::EVENT_IN_INITIAL: return "event-in-initial";
    case core::Violation::CASCADE_LIMIT: return "cascade-limit";
    case core::Violation::INVARIANT: return "invariant";
    case core::Violation::GLOBAL_CONSTRAINT: return "global-constraint";
    case core::Violation::INTEGRATION: return "integration";
    case core::Violation::BAD_REQUEST: return "bad-request";
    case core::Violation::ZENO: return "zeno";
  }
  return "?";
}

std::string expression_text(const core::Task& task, const core::NumExpr& expr) {
  // describe() is the one renderer of expressions; borrow it through a
  // comparison "expr = expr" and keep the left side.
  core::Comparison c{expr, core::CmpOp::EQ, expr};
  core::Outcome o;
  o.violation = core::Violation::GLOBAL_CONSTRAINT;
  o.has_comparison = true;
  o.comparison = &c;
  std::string text = comparison_text(task, o);
  std::size_t eq = text.find(" = ");
  return eq == std::string::npos ? text : text.substr(0, eq);
}

namespace {

void start_report(const core::Task& task, const Plan& plan, const CheckOptions& options, Report& report) {
  report.plan_dialect = plan.dialect;
  if (!plan.steps.empty()) report.plan_file = plan.steps.front().loc.file;
  if (task.metric) {
    report.metric_expression = std::string(task.metric->minimize ? "minimize " : "maximize ") +
                               expression_text(task, task.metric->expr);
  }
  report.settings = {{"step", format_number(options.step)},
                     {"tolerance", format_number(options.tolerance)},
                     {"slack", format_number(options.slack)},
                     {"integrator", core::to_string(options.integrator)},
                     {"ordering", options.ordering == core::Ordering::VAL ? "val" : "sequential"},
                     {"end_time_used", options.use_end_time ? "true" : "false"},
                     {"wait", format_number(options.wait)},
                     {"horizon", format_number(options.horizon)},
                     {"discretise", format_number(options.discretise)},
                     {"initial_events_checked", options.check_initial_events ? "true" : "false"}};
}

std::string head(const std::string& n) { return n.substr(0, n.find(' ')); }

// The steps to replay, as indices into plan.steps in time order. Steps that
// name a process or an event are not plan steps (ENHSP logs list what it saw
// happen): matched on the ground name, or on the schema name when the
// instance was pruned by the grounder; they are dropped with a note.
std::vector<std::size_t> kept_steps(const core::Task& task, const Plan& plan, Report& report,
                                    DiagnosticSink& sink) {
  std::unordered_set<std::string> by_nature, operator_heads;
  for (const core::Process& p : task.processes) by_nature.insert({p.name, head(p.name)});
  for (const core::Event& e : task.events) by_nature.insert({e.name, head(e.name)});
  for (const core::Action& a : task.actions) operator_heads.insert(head(a.name));
  for (const core::DurativeAction& d : task.durative_actions) operator_heads.insert(head(d.name));
  std::vector<std::size_t> origin;
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const std::string& a = plan.steps[i].action;
    if (by_nature.count(a) || (by_nature.count(head(a)) && !operator_heads.count(head(a)))) {
      ++dropped;
      continue;
    }
    origin.push_back(i);
  }
  if (dropped > 0) {
    std::string note = std::to_string(dropped) + " step(s) name a process or an event of the domain "
                       "and were dropped (they are not actions)";
    report.warnings.push_back(note);
    sink.note(plan.steps.front().loc, note);
  }
  std::stable_sort(origin.begin(), origin.end(), [&](std::size_t a, std::size_t b) {
    return plan.steps[a].time < plan.steps[b].time;
  });
  return origin;
}

core::SimOptions sim_options(const CheckOptions& options) {
  core::SimOptions so;
  so.ordering = options.ordering;
  so.integrator = options.integrator;
  so.slack = options.slack;
  so.scan_step = options.step;
  so.trace_step = options.record_trace ? options.trace_step : 0.0;
  so.check_initial_events = options.check_initial_events;
  if (options.discretise > 0) {
    // Fixed-step integrators step by dt too (Euler at dt is ENHSP's and
    // DiNo's reading); AUTO keeps exact values at the step ends.
    so.integration.fixed_step = options.discretise;
    so.scan_step = options.discretise;
    so.locate_crossings = false;
  }
  return so;
}

void fail(CheckResult& result, Violation v, int step) {
  result.failed_step = step;
  result.report.first_violation = std::move(v);
  result.report.valid = false;
  result.exit_code = EXIT_PLAN_INVALID;
}

std::string location_text(const ast::SourceLocation& loc) {
  return loc.line > 0 ? loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) : "";
}

// A well-formed step that names no action of the task: the plan is invalid.
void unknown_action(const Plan& plan, std::size_t index, const std::string& error, CheckResult& result,
                    DiagnosticSink& sink) {
  const PlanStep& st = plan.steps[index];
  sink.error(st.loc, error);
  Violation v;
  v.what = "step " + std::to_string(index + 1) + " of the plan: " + error;
  v.kind = "unknown-action";
  v.subject = st.action;
  v.time = st.time;
  v.detail = location_text(st.loc);
  fail(result, std::move(v), static_cast<int>(index));
}

// VAL ignores a `[d]` after an instantaneous action, and so do we, with a
// located warning (an error under --strict: exit 3). Returns false then.
bool durations_on_instant_steps(const Plan& plan, const std::vector<std::size_t>& origin,
                                const std::vector<core::ResolvedStep>& resolved, CheckResult& result,
                                DiagnosticSink& sink) {
  for (std::size_t k = 0; k < origin.size(); ++k) {
    const PlanStep& st = plan.steps[origin[k]];
    if (!st.duration || resolved[k].snap.kind != core::Snap::Kind::ACTION) continue;
    const std::string text = "(" + st.action + ") is not a durative action: its duration [" +
                             format_number(*st.duration) + "] is ignored, as VAL ignores it";
    sink.tolerated(st.loc, text);
    if (sink.strict()) {
      Violation v;
      v.what = "step " + std::to_string(origin[k] + 1) + " of the plan: " + text;
      v.kind = "bad-input";
      v.subject = st.action;
      v.time = st.time;
      v.detail = location_text(st.loc);
      fail(result, std::move(v), static_cast<int>(origin[k]));
      result.exit_code = EXIT_INPUT;
      return false;
    }
    result.report.warnings.push_back(location_text(st.loc) + ": " + text);
  }
  return true;
}

// No step may happen, and no durative action end, after the horizon.
bool horizon_holds(const Plan& plan, const std::vector<std::size_t>& origin, const CheckOptions& options,
                   CheckResult& result) {
  if (options.horizon <= 0) return true;
  for (std::size_t k = 0; k < origin.size(); ++k) {
    const PlanStep& st = plan.steps[origin[k]];
    const double until = st.time + st.duration.value_or(0.0);
    if (until <= options.horizon + core::tol::kSameInstant) continue;
    Violation v;
    v.what = "horizon: step " + std::to_string(origin[k] + 1) + " of the plan (" + paren(st.action) +
             (st.duration ? ") ends" : ") happens") + " after the horizon";
    v.kind = "horizon";
    v.subject = st.action;
    v.time = until;
    v.detail = format_number(until) + " > horizon " + format_number(options.horizon);
    v.lhs = until;
    v.op = ">";
    v.rhs = options.horizon;
    fail(result, std::move(v), static_cast<int>(origin[k]));
    return false;
  }
  return true;
}

// When the goal is checked: after the last happening (VAL), or later with
// --end-time (ENHSP's @PlanEND) and --wait. NaN = right after.
double goal_time(const Plan& plan, const std::vector<core::ResolvedStep>& resolved, const CheckOptions& options) {
  double end_time =
      options.use_end_time && plan.end_time ? *plan.end_time : std::numeric_limits<double>::quiet_NaN();
  // The plan end our planner declares (`; t: @PlanEND`) counts without a flag.
  if (std::isnan(end_time) && plan.declared_end) end_time = *plan.declared_end;
  if (options.wait > 0) {
    double last = resolved.empty() ? 0.0 : resolved.back().time;
    end_time = std::isnan(end_time) ? last + options.wait : std::max(end_time, last + options.wait);
  }
  return end_time;
}

Violation simulator_violation(const core::Task& task, const core::ReplayResult& r) {
  Violation v;
  v.what = what_of(task, r.outcome);
  v.kind = violation_kind(r.outcome.violation);
  v.subject = subject_name(task, r.outcome.subject, r.outcome.index);
  if (r.outcome.subject == core::Subject::GLOBAL_CONSTRAINT) v.subject = "#" + std::to_string(r.outcome.index);
  v.time = r.outcome.time;
  v.detail = core::describe(task, r.outcome);
  if (r.outcome.has_comparison) {
    v.lhs = r.outcome.lhs;
    v.op = core::to_string(r.outcome.op);
    v.rhs = r.outcome.rhs;
  }
  v.state = state_listing(task, r.final_state);
  return v;
}

// The goal failed after the last happening. ENHSP's plans end later than
// their last action (@PlanEND); VAL checks the goal right after it: say
// whether waiting would have helped.
void goal_violation(const core::Task& task, const Plan& plan, const std::vector<core::ResolvedStep>& resolved,
                    const CheckOptions& options, const core::SimOptions& so, const core::ReplayResult& r,
                    CheckResult& result) {
  Violation v;
  v.what = "goal";
  v.kind = "goal";
  v.time = r.end_time;
  v.detail = "the goal does not hold after the last happening: " +
             goal_failure(task, task.goal, r.final_state, options.slack);
  v.state = state_listing(task, r.final_state);
  result.report.first_violation = std::move(v);
  if (options.use_end_time || !plan.end_time || *plan.end_time <= r.end_time) return;
  core::ReplayResult later = core::replay(task, resolved, so, options.tolerance, nullptr, *plan.end_time);
  result.goal_at_plan_end = later.valid();
  result.report.warnings.push_back(
      std::string("the plan ends at ") + format_number(*plan.end_time) + " (@PlanEND); " +
      (later.valid() ? "letting time pass to it, the goal would hold (use --end-time)"
                     : "the goal would not hold there either"));
}

// Replays the resolved plan and fills the result from the replay.
void replay_and_judge(const core::Task& task, const Plan& plan, const std::vector<std::size_t>& origin,
                      const std::vector<core::ResolvedStep>& resolved, const CheckOptions& options,
                      CheckResult& result) {
  const core::SimOptions so = sim_options(options);
  Recorder recorder(task, options.record_trace, result);
  core::ReplayResult r = core::replay(task, resolved, so, options.tolerance, &recorder,
                                      goal_time(plan, resolved, options));
  if (!options.use_end_time && plan.declared_end) {
    result.report.warnings.push_back("the plan declares its end at " + format_number(*plan.declared_end) +
                                     " ('; t: @PlanEND'): time passes to it before the goal is checked; "
                                     "VAL ignores the comment and checks the goal after the last step");
  }
  // The trace ends with the state where the replay stopped: at the
  // violation, or at the goal check.
  TraceRecord& trace = result.trace;
  if (options.record_trace && (trace.times.empty() || trace.times.back() < r.final_state.time || !r.outcome.ok())) {
    trace.times.push_back(r.final_state.time);
    trace.values.push_back(r.final_state.values);
    trace.labels.push_back(r.outcome.ok() ? "end" : std::string("violation: ") + violation_kind(r.outcome.violation));
  }
  Report& report = result.report;
  result.outcome = r.outcome;
  result.goal_reached = r.goal_reached;
  result.final_state = r.final_state;
  if (r.failed_step >= 0) result.failed_step = static_cast<int>(origin[static_cast<std::size_t>(r.failed_step)]);
  report.valid = r.valid();
  report.end_time = r.end_time;
  if (task.metric && r.outcome.ok()) report.metric = r.metric;
  if (task.metric && r.outcome.ok() && std::isnan(r.metric)) {
    report.warnings.push_back("the metric is undefined at the end of the plan: it reads a fluent that has no "
                              "value there [UnassignedFluent] (VAL stops: 'Attempt to access undefined expression')");
  }
  for (const HappeningRecord& h : result.happenings) report.happenings.push_back(format_number(h.time) + ": " + h.label);
  if (!r.outcome.ok()) {
    report.first_violation = simulator_violation(task, r);
    if (r.failed_step >= 0) {
      report.first_violation->hint = ordering_hint(task, resolved, static_cast<std::size_t>(r.failed_step), so,
                                                   options.tolerance, r.outcome);
    }
  } else if (!r.goal_reached) {
    goal_violation(task, plan, resolved, options, so, r, result);
  }
  result.exit_code = report.valid ? EXIT_SOLVED : EXIT_PLAN_INVALID;
}

}  // namespace

CheckResult check_plan(const core::Task& task, const Plan& plan, const CheckOptions& options,
                       DiagnosticSink& sink) {
  CheckResult result;
  start_report(task, plan, options, result.report);
  const std::vector<std::size_t> origin = kept_steps(task, plan, result.report, sink);
  std::vector<core::NamedStep> named;
  for (std::size_t i : origin) named.push_back({plan.steps[i].time, plan.steps[i].action, plan.steps[i].duration});
  std::string error;
  std::size_t failed_index = 0;
  std::optional<std::vector<core::ResolvedStep>> resolved = core::resolve_plan(task, named, error, failed_index);
  if (!resolved) {
    unknown_action(plan, origin[failed_index], error, result, sink);
    return result;
  }
  if (!durations_on_instant_steps(plan, origin, *resolved, result, sink)) return result;
  if (!horizon_holds(plan, origin, options, result)) return result;
  replay_and_judge(task, plan, origin, *resolved, options, result);
  return result;
}

}  // namespace pddl::validator
