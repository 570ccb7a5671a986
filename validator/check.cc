#include "validator/check.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include "core/load/exit_codes.h"
#include "core/task/expression.h"
#include "core/task/tolerance.h"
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

CheckResult check_plan(const core::Task& task, const Plan& plan, const CheckOptions& options,
                       DiagnosticSink& sink) {
  CheckResult result;
  Report& report = result.report;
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

  // Steps that name a process or an event are not plan steps (ENHSP logs
  // list what it saw happen). Matched on the ground name, or on the schema
  // name when the instance was pruned by the grounder.
  std::unordered_set<std::string> happenings_by_nature;
  auto head = [](const std::string& n) { return n.substr(0, n.find(' ')); };
  for (const core::Process& p : task.processes) {
    happenings_by_nature.insert(p.name);
    happenings_by_nature.insert(head(p.name));
  }
  for (const core::Event& e : task.events) {
    happenings_by_nature.insert(e.name);
    happenings_by_nature.insert(head(e.name));
  }
  std::unordered_set<std::string> operator_heads;
  for (const core::Action& a : task.actions) operator_heads.insert(head(a.name));
  for (const core::DurativeAction& d : task.durative_actions) operator_heads.insert(head(d.name));

  std::vector<std::size_t> origin;  // kept step -> index into plan.steps
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& st = plan.steps[i];
    if (happenings_by_nature.count(st.action) ||
        (happenings_by_nature.count(head(st.action)) && !operator_heads.count(head(st.action)))) {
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
  std::vector<core::NamedStep> named;
  for (std::size_t i : origin) {
    const PlanStep& st = plan.steps[i];
    named.push_back({st.time, st.action, st.duration});
  }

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

  std::string error;
  std::size_t failed_index = 0;
  std::optional<std::vector<core::ResolvedStep>> resolved =
      core::resolve_plan(task, named, error, failed_index);
  if (!resolved) {
    const PlanStep& st = plan.steps[origin[failed_index]];
    sink.error(st.loc, error);
    result.failed_step = static_cast<int>(origin[failed_index]);
    Violation v;
    v.what = "step " + std::to_string(origin[failed_index] + 1) + " of the plan: " + error;
    v.kind = "unknown-action";
    v.subject = st.action;
    v.time = st.time;
    if (st.loc.line > 0) {
      v.detail = st.loc.file + ":" + std::to_string(st.loc.line) + ":" + std::to_string(st.loc.column);
    }
    report.first_violation = std::move(v);
    report.valid = false;
    result.exit_code = EXIT_PLAN_INVALID;
    return result;
  }

  if (options.horizon > 0) {
    for (std::size_t k = 0; k < origin.size(); ++k) {
      const PlanStep& st = plan.steps[origin[k]];
      const double until = st.time + st.duration.value_or(0.0);
      if (until <= options.horizon + core::tol::kSameInstant) continue;
      result.failed_step = static_cast<int>(origin[k]);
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
      report.first_violation = std::move(v);
      report.valid = false;
      result.exit_code = EXIT_PLAN_INVALID;
      return result;
    }
  }
  double end_time =
      options.use_end_time && plan.end_time ? *plan.end_time : std::numeric_limits<double>::quiet_NaN();
  // The plan end our planner declares (`; t: @PlanEND`) counts without a flag.
  if (std::isnan(end_time) && plan.declared_end) end_time = *plan.declared_end;
  if (options.wait > 0) {
    double last = resolved->empty() ? 0.0 : resolved->back().time;
    end_time = std::isnan(end_time) ? last + options.wait : std::max(end_time, last + options.wait);
  }
  Recorder recorder(task, options.record_trace, result);
  core::ReplayResult r = core::replay(task, *resolved, so, options.tolerance, &recorder, end_time);
  if (!options.use_end_time && plan.declared_end) {
    report.warnings.push_back("the plan declares its end at " + format_number(*plan.declared_end) +
                              " ('; t: @PlanEND'): time passes to it before the goal is checked; "
                              "VAL ignores the comment and checks the goal after the last step");
  }

  // The trace ends with the state where the replay stopped: at the
  // violation, or at the goal check.
  if (options.record_trace && (result.trace.times.empty() || result.trace.times.back() < r.final_state.time ||
                               !r.outcome.ok())) {
    result.trace.times.push_back(r.final_state.time);
    result.trace.values.push_back(r.final_state.values);
    result.trace.labels.push_back(r.outcome.ok() ? "end" : std::string("violation: ") + violation_kind(r.outcome.violation));
  }
  result.outcome = r.outcome;
  result.goal_reached = r.goal_reached;
  result.final_state = r.final_state;
  if (r.failed_step >= 0) result.failed_step = static_cast<int>(origin[static_cast<std::size_t>(r.failed_step)]);
  report.valid = r.valid();
  report.end_time = r.end_time;
  if (task.metric && r.outcome.ok()) report.metric = r.metric;
  for (const HappeningRecord& h : result.happenings) {
    report.happenings.push_back(format_number(h.time) + ": " + h.label);
  }

  if (!r.outcome.ok()) {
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
    report.first_violation = std::move(v);
  } else if (!r.goal_reached) {
    Violation v;
    v.what = "goal";
    v.kind = "goal";
    v.time = r.end_time;
    v.detail = "the goal does not hold after the last happening: " +
               goal_failure(task, task.goal, r.final_state, options.slack);
    v.state = state_listing(task, r.final_state);
    report.first_violation = std::move(v);
    // ENHSP's plans end later than their last action (@PlanEND); VAL checks
    // the goal right after it. Say whether waiting would have helped.
    if (!options.use_end_time && plan.end_time && *plan.end_time > r.end_time) {
      core::ReplayResult later = core::replay(task, *resolved, so, options.tolerance, nullptr,
                                              *plan.end_time);
      result.goal_at_plan_end = later.valid();
      report.warnings.push_back(
          std::string("the plan ends at ") + format_number(*plan.end_time) + " (@PlanEND); " +
          (later.valid() ? "letting time pass to it, the goal would hold (use --end-time)"
                         : "the goal would not hold there either"));
    }
  }
  result.exit_code = report.valid ? EXIT_SOLVED : EXIT_PLAN_INVALID;
  return result;
}

}  // namespace pddl::validator
