#include "planner/universal/grid_spec.h"

#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner::universal {

namespace {

using core::policy::FluentGrid;

// The least value (greatest, for a lower-better fluent) that SafeLevels
// calls safe at time t, found by bisection on its public test: the table
// header must hold the level as numbers the validator can apply without the
// planner's analysis.
double threshold(const SafeLevels& safe, std::size_t x, bool higher, double t) {
  auto ok = [&](double v) { return safe.safe(x, v, t); };
  double in = higher ? 1.0 : -1.0, out = -in;  // safe at `in`, not at `out`
  while (!ok(in) && std::fabs(in) < 1e300) in *= 2;
  while (ok(out) && std::fabs(out) < 1e300) out *= 2;
  for (int i = 0; i < 2000 && in != out; ++i) {
    const double mid = out + (in - out) / 2;
    if (mid == in || mid == out) break;
    (ok(mid) ? in : out) = mid;
  }
  return in;
}

// Reads (bound, rate) of fluent x's safe level and checks them against the
// analysis at a few instants; false (no level) if they do not agree.
bool read_safe_level(const SafeLevels& safe, std::size_t x, bool higher, FluentGrid& g) {
  const double deadline = safe.deadline();
  if (!safe.level_known(x) || !std::isfinite(deadline) || deadline <= 0.0) return false;
  const double at_end = threshold(safe, x, higher, deadline);
  const double at_start = threshold(safe, x, higher, 0.0);
  const double rate = (higher ? at_start - at_end : at_end - at_start) / deadline;
  // A hair towards "not safe", so that rounding never calls safe what the
  // analysis would not.
  const double hair = 1e-12 * std::max(1.0, std::fabs(at_end));
  g.has_safe_level = true;
  g.higher_better = higher;
  g.safe_bound = higher ? at_end + hair : at_end - hair;
  g.safe_rate = rate * (1 + 1e-12);
  for (double t : {0.0, deadline / 3, deadline / 2, deadline}) {
    const double margin = g.safe_rate * std::max(0.0, deadline - t);
    const double level = higher ? g.safe_bound + margin : g.safe_bound - margin;
    if (!safe.safe(x, level, t)) return g.has_safe_level = false;
  }
  return true;
}

// The fastest x can fall (lo) and rise (hi): every process and durative
// effect on x at its worst, over the constraint box up to the deadline.
Interval rate_range(const core::Task& task, const TaskFacts& facts, std::size_t x) {
  IntervalScratch scratch;
  const IntervalContext ctx{facts.bounds.clock_box, Interval{0.0, facts.bounds.deadline}, Interval::everything(),
                            &task.externals};
  Interval total{0.0, 0.0};
  auto add = [&](const core::ContinuousEffect& r) {
    if (r.var.index() != x) return;
    const Interval v = evaluate_interval(r.rate, ctx, scratch);
    total.lo += std::min(0.0, v.lo);  // a contribution may also be switched off: 0
    total.hi += std::max(0.0, v.hi);
  };
  for (const auto& p : task.processes)
    for (const auto& r : p.rates) add(r);
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous) add(r);
  return total;
}

// For each goal atom that only actions add: the bounds that every one of
// its achievers puts on a fluent no discrete effect changes.
std::vector<core::policy::DeadBound> goal_bounds(const core::Task& task, const TaskFacts& facts) {
  std::vector<core::policy::DeadBound> out;
  const std::size_t n = task.numvar_names.size();
  const std::vector<bool> discrete = discretely_changed(task);
  for (core::AtomId goal : required_atoms(task.goal)) {
    const std::vector<std::size_t> achievers = sole_action_achievers(task, goal);
    if (achievers.empty() || task.initial_atoms[goal.index()]) continue;
    for (std::size_t x = 0; x < n; ++x) {
      // A clock's bound is the goal deadline itself, which the key has already.
      if (discrete[x] || std::isfinite(facts.bounds.clock_rate[x])) continue;
      for (const bool upper : {true, false}) {
        double loosest = upper ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        for (std::size_t a : achievers) {
          double tightest = upper ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
          for (const core::Comparison* cmp : top_level_comparisons(task.actions[a].precondition)) {
            const auto b = bound_on(*cmp, static_cast<std::int32_t>(x), n);
            if (b && b->lower != upper) tightest = upper ? std::min(tightest, b->root) : std::max(tightest, b->root);
          }
          loosest = upper ? std::max(loosest, tightest) : std::min(loosest, tightest);
        }
        if (!std::isfinite(loosest)) continue;
        const Interval r = rate_range(task, facts, x);
        const double towards = upper ? -r.lo : r.hi;  // how fast x can come back within the bound
        if (!std::isfinite(towards)) continue;
        out.push_back({task.numvar_names[x], core::NumVarId(static_cast<std::int32_t>(x)), upper, loosest, towards});
      }
    }
  }
  return out;
}

}  // namespace

core::policy::GridSpec make_grid_spec(const core::Task& task, const TaskFacts& facts, double dt, double precision,
                                      core::policy::GoalReading reading) {
  core::policy::GridSpec spec;
  spec.dt = dt;
  spec.deadline = facts.bounds.deadline;
  spec.goal_reading = reading;
  for (std::size_t a = 0; a < task.atom_names.size(); ++a) {
    if (a < task.atom_is_derived.size() && task.atom_is_derived[a]) continue;
    spec.atoms.emplace_back(static_cast<std::int32_t>(a));
    spec.atom_names.push_back(task.atom_names[a]);
  }
  for (const core::Event& e : task.events) spec.event_names.push_back(e.name);
  for (const core::DurativeAction& d : task.durative_actions) spec.durative_names.push_back(d.name);
  // Each ground durative action runs at most once at a time in the plans the
  // search makes (a state with more is an error, not a wrong key).
  spec.running_slots = static_cast<std::uint32_t>(task.durative_actions.size());
  spec.duration_precision = dt / 1048576.0;  // 2^-20 of a step: durations on or off the ticks
  if (std::isfinite(spec.deadline)) spec.dead_bounds = goal_bounds(task, facts);
  const double p = precision > 0.0 ? precision : kDefaultPrecision;
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x) {
    const VarRole role = facts.roles.role[x];
    if (role == VarRole::METRIC_ONLY || role == VarRole::IRRELEVANT) continue;
    const double clock_rate = facts.bounds.clock_rate[x];
    if (std::isfinite(clock_rate)) {
      spec.clocks.push_back({task.numvar_names[x], core::NumVarId(static_cast<std::int32_t>(x)),
                             task.initial_values[x], clock_rate});
      continue;
    }
    FluentGrid g;
    g.name = task.numvar_names[x];
    g.var = core::NumVarId(static_cast<std::int32_t>(x));
    g.precision = p;
    if (role == VarRole::HIGHER_BETTER || role == VarRole::LOWER_BETTER) {
      read_safe_level(facts.safe, x, role == VarRole::HIGHER_BETTER, g);
    }
    spec.fluents.push_back(g);
  }
  return spec;
}

}  // namespace pddl::planner::universal
