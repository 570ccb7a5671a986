#include "validator/policy_run.h"

#include <cmath>
#include <sstream>

#include "core/task/tolerance.h"

namespace pddl::validator {

namespace {

using core::policy::Arrival;

std::string at_text(const std::string& what, double t) {
  std::ostringstream o;
  o << what << " at t=" << t;
  return o.str();
}

}  // namespace

const char* to_string(RunOutcome o) {
  switch (o) {
    case RunOutcome::GOAL: return "goal";
    case RunOutcome::NO_PLAN: return "no-plan";
    case RunOutcome::OUTSIDE: return "outside-table";
    case RunOutcome::VIOLATION: return "violation";
    case RunOutcome::LIMIT: return "snap-limit";
  }
  return "?";
}

bool ClosedLoopRun::agrees(double tolerance) const {
  if (!start_in_table) return true;
  if (!std::isfinite(table_cost)) return outcome == RunOutcome::NO_PLAN;
  return outcome == RunOutcome::GOAL && std::fabs(cost - table_cost) <= tolerance * std::max(1.0, std::fabs(table_cost));
}

namespace {

core::SimOptions with_trace(core::SimOptions o, const ClosedLoopOptions& c) {
  if (c.record) o.trace_step = c.record_step;
  return o;
}

}  // namespace

void ClosedLoop::Recorder::on_sample(double time, const core::State& state) {
  if (!run) return;
  run->times.push_back(time);
  run->values.push_back(state.values);
}

void ClosedLoop::Recorder::on_happening(core::Subject, std::int32_t, double time, const core::State& state) {
  on_sample(time, state);
}

ClosedLoop::ClosedLoop(const core::Task& task, const core::policy::PolicyLookup& lookup,
                       const ClosedLoopOptions& options)
    : task_(task), lookup_(lookup), options_(options), sim_(task, with_trace(options.sim, options)) {
  if (options_.record) sim_.set_trace(&recorder_);
}

double ClosedLoop::path_metric(const core::State& s) const {
  if (!task_.metric) return s.time;
  const double m = sim_.metric_value(s);
  return task_.metric->minimize ? m : -m;
}

void ClosedLoop::sample(const core::State& s, ClosedLoopRun& run) const {
  if (!options_.record) return;
  run.times.push_back(s.time);
  run.values.push_back(s.values);
}

// One decision at the current instant; false when the run has ended.
bool ClosedLoop::decide(core::State& s, Arrival& arrival, std::size_t& snaps_here, ClosedLoopRun& run) {
  const core::policy::GridSpec& spec = lookup_.table().spec;
  const bool goal = core::policy::goal_reached(sim_, s, spec.goal_reading, arrival);
  const core::policy::LookupResult r = lookup_.look_up(s, goal);
  run.max_offset_cells = std::max(run.max_offset_cells, r.max_offset_cells);
  if (r.neighbour) ++run.neighbour_lookups;
  if (!r.found()) {
    run.outcome = RunOutcome::OUTSIDE;
    run.message = at_text("the state is outside the table", s.time) + ": " + core::policy::describe(lookup_, r);
    return false;
  }
  if (r.goal() || r.dead()) {
    run.outcome = r.goal() ? RunOutcome::GOAL : RunOutcome::NO_PLAN;
    if (r.goal() && !goal) {
      run.outcome = RunOutcome::VIOLATION;
      run.message = at_text("the table says the goal is reached, but it does not hold", s.time);
    }
    return false;
  }
  ++run.decisions;
  core::Outcome o;
  if (lookup_.is_wait(r.entry.decision)) {
    const double until = static_cast<double>(std::llround(s.time / spec.dt) + 1) * spec.dt;
    o = sim_.advance(s, until);
    arrival = Arrival::WAIT;
    snaps_here = 0;
  } else {
    const core::Snap snap = lookup_.snap_of(r.entry.decision);
    o = sim_.apply_happening(s, std::span<const core::Snap>(&snap, 1));
    arrival = Arrival::SNAP;
    if (++snaps_here > options_.max_snaps_per_instant) {
      run.outcome = RunOutcome::LIMIT;
      run.message = at_text("more than the limit of snaps at one instant", s.time);
      return false;
    }
  }
  if (!o.ok()) {
    run.outcome = RunOutcome::VIOLATION;
    run.message = "after '" + lookup_.decision_name(r.entry.decision) + "' at t=" + std::to_string(s.time) + ": " +
                  core::describe(task_, o);
    run.boundary = o.has_comparison && std::fabs(o.lhs - o.rhs) <= 1e-9 * std::max(1.0, std::fabs(o.rhs));
    return false;
  }
  return true;
}

bool ClosedLoop::drive(core::State& s, Arrival& arrival, double pause_at, ClosedLoopRun& run) {
  std::size_t snaps_here = 0;
  while (true) {
    // What is due at this instant happens first: the controller acts just
    // after the events it may rely on (see the header).
    bool ending = false;
    for (const core::RunningAction& a : s.running) ending = ending || std::fabs(a.end() - s.time) <= core::tol::kSameInstant;
    const core::Outcome o = sim_.settle(s);
    if (!o.ok()) {
      run.outcome = RunOutcome::VIOLATION;
      run.message = core::describe(task_, o);
      return true;
    }
    if (ending && arrival == Arrival::WAIT) arrival = Arrival::WAIT_ENDING_ACTION;
    if (pause_at >= 0.0 && arrival != Arrival::SNAP && s.time >= pause_at - core::tol::kSameInstant) return false;
    sample(s, run);
    if (!decide(s, arrival, snaps_here, run)) {
      sample(s, run);
      return true;
    }
  }
}

ClosedLoopRun ClosedLoop::run(const std::vector<core::policy::Perturbation>& p, double at) {
  ClosedLoopRun run;
  recorder_.run = nullptr;  // the nominal prefix is not this run's
  core::State s = sim_.initial_state();
  Arrival arrival = Arrival::START;
  const core::Outcome o = sim_.start(s);
  if (!o.ok()) {
    run.outcome = RunOutcome::VIOLATION;
    run.message = "the initial state is invalid: " + core::describe(task_, o);
    return run;
  }
  if (!p.empty() && at > 0.0 && drive(s, arrival, at, run)) {
    run.message = at_text("the nominal run ended before the perturbation", s.time) + " (" + to_string(run.outcome) + ")";
    run.outcome = RunOutcome::OUTSIDE;
    return run;
  }
  run.times.clear();
  run.values.clear();
  recorder_.run = &run;
  if (!p.empty()) {
    core::policy::apply_perturbation(p, s);
    run.perturbation = core::policy::to_string(p);
    run.start = at_text(run.perturbation, s.time);
  }
  finish(s, arrival, run);
  return run;
}

void ClosedLoop::finish(core::State& s, Arrival arrival, ClosedLoopRun& run) {
  run.start_time = s.time;
  run.start_state = s;
  for (std::size_t c = 0; c < task_.global_constraints.size(); ++c) {
    if (sim_.holds(task_.global_constraints[c], s)) continue;
    // A perturbation can leave the task's states (a negative speed): the
    // table claims nothing about such a start.
    run.start_invalid = true;
    run.outcome = RunOutcome::VIOLATION;
    run.message = at_text("the start violates global constraint '" + task_.global_constraint_names[c] + "'", s.time);
    return;
  }
  const bool goal = core::policy::goal_reached(sim_, s, lookup_.table().spec.goal_reading, arrival);
  const core::policy::LookupResult r = lookup_.look_up(s, goal);
  run.start_in_table = r.found();
  if (r.found()) run.table_cost = r.entry.cost;
  const double metric0 = path_metric(s);
  recorder_.run = &run;
  drive(s, arrival, -1.0, run);
  recorder_.run = nullptr;
  run.end_time = s.time;
  run.cost = path_metric(s) - metric0;
}

ClosedLoopRun ClosedLoop::run_from(const core::State& start, const std::string& label) {
  ClosedLoopRun run;
  run.start = label;
  core::State s = start;
  finish(s, Arrival::START, run);
  return run;
}

std::vector<ClosedLoopRun> ClosedLoop::run_all() {
  std::vector<ClosedLoopRun> runs{run({}, 0.0)};
  const double nominal_end = runs[0].end_time;
  if (!options_.perturb.empty()) runs.push_back(run(options_.perturb, std::max(0.0, options_.perturb_at)));
  const double dt = lookup_.table().spec.dt;
  for (std::size_t i = 0; i < options_.random; ++i) {
    double at = options_.perturb_at;
    if (at < 0.0) {
      // A decision instant of the nominal run, uniformly (its last one too).
      const auto ticks = static_cast<std::int64_t>(std::llround(nominal_end / dt)) + 1;
      const double u = core::policy::seeded_uniform(options_.seed, i, 0);
      at = static_cast<double>(std::min<std::int64_t>(ticks - 1, static_cast<std::int64_t>(u * static_cast<double>(ticks)))) * dt;
    }
    runs.push_back(run(core::policy::random_perturbation(options_.ranges, options_.seed, i), at));
  }
  for (std::size_t i = 0; i < options_.starts.size(); ++i) {
    std::ostringstream label;
    label << "start " << i << " of the file at t=" << options_.starts[i].time;
    runs.push_back(run_from(options_.starts[i], label.str()));
    if (i < options_.start_labels.size()) runs.back().perturbation = options_.start_labels[i];
  }
  return runs;
}

}  // namespace pddl::validator
