#include "planner/analysis/task_facts.h"

#include <cmath>
#include <sstream>

#include "planner/analysis/analysis_counts.h"
#include "planner/analysis/effect_blocks.h"

namespace pddl::planner {

AnalysisCounts& analysis_counts() {
  static AnalysisCounts counts;
  return counts;
}

namespace {

MetricKind metric_kind(const core::Task& task, core::NumVarId& accumulator) {
  if (!task.metric) return MetricKind::TIME;  // the search minimises total time then
  if (!task.metric->minimize) return MetricKind::OTHER;
  const auto& code = task.metric->expr.code;
  if (code.size() == 1 && code[0].op == core::Op::TIME) return MetricKind::TIME;
  if (auto x = single_fluent(task.metric->expr)) {
    accumulator = *x;
    return MetricKind::ACCUMULATOR;
  }
  return MetricKind::OTHER;
}

std::string names(const core::Task& task, const std::vector<bool>& pick) {
  std::string out;
  for (std::size_t x = 0; x < pick.size(); ++x) {
    if (!pick[x]) continue;
    if (!out.empty()) out += ", ";
    out += task.numvar_names[x];
  }
  return out.empty() ? "none" : out;
}

void explain_progress(const core::Task& task, const TaskFacts& f, std::vector<std::string>& out) {
  if (!f.progress) {
    out.push_back("progress bound: none (the metric is not a minimised accumulator)");
    return;
  }
  const ProgressFacts& p = *f.progress;
  if (p.fluents.empty()) out.push_back("progress bound: no fluent that only processes move is needed by a goal achiever");
  for (const ProgressFluent& c : p.fluents) {
    for (std::size_t g = 0; g < p.goal_atoms.size(); ++g) {
      for (std::size_t k = 0; k < p.achievers[g].size(); ++k) {
        std::ostringstream line;
        line << "progress: " << task.numvar_names[c.x.index()] << " towards '"
             << task.actions[p.achievers[g][k]].name << "' (goal " << task.atom_names[p.goal_atoms[g].index()]
             << "), " << c.initial_need[g][k] << " from the initial state";
        if (const auto& lm = c.landmark[g][k]) {
          line << "; dwell landmark: " << lm->per_reset() << " s in " << task.atom_names[lm->dwell_mode.index()]
               << " per reset of " << task.numvar_names[lm->companion.index()];
        }
        if (const auto& ch = c.chain[g][k]) {
          line << "; kinematic chain: " << task.numvar_names[c.x.index()] << "' = "
               << task.numvar_names[ch->speed.index()] << ", " << task.numvar_names[ch->speed.index()]
               << "' = " << task.numvar_names[ch->accel.index()] << ", steps +" << ch->step_up << "/-"
               << ch->step_down << (ch->has_token ? ", token-gated" : "");
        }
        out.push_back(line.str());
      }
    }
  }
}

}  // namespace

TaskFacts analyse_task(const core::Task& task, const AnalysisOptions& options) {
  ++analysis_counts().task_facts;
  TaskFacts f;
  f.options = options;
  f.bounds = find_task_bounds(task, options.horizon);
  f.groups = find_exactly_one_groups(task);
  f.one_shot = find_one_shot(task);
  f.roles = analyse_variables(task, options.dominance);
  f.safe = SafeLevels(task, f.roles, f.bounds);
  if (options.dominance) {
    f.shift = find_time_shift(task, f.roles, f.bounds);
  } else {
    f.shift.why_not = "--no-dominance";
    f.shift.rate.assign(task.numvar_names.size(), 0.0);
  }
  f.metric_nonnegative = metric_increments_nonnegative(task, f.bounds);
  f.metric_kind = metric_kind(task, f.accumulator);
  if (f.metric_kind == MetricKind::TIME) f.motions = find_motions(task, f.bounds, f.groups);
  if (f.metric_kind == MetricKind::ACCUMULATOR) {
    f.progress = find_progress_facts(task, f.bounds, f.groups, f.accumulator);
  }
  return f;
}

std::vector<std::string> explain(const core::Task& task, const TaskFacts& f) {
  std::vector<std::string> out;
  const std::size_t n = task.numvar_names.size();
  std::vector<bool> pick(n);
  auto role_line = [&](const char* what, VarRole role) {
    for (std::size_t x = 0; x < n; ++x) pick[x] = f.roles.role[x] == role;
    out.push_back(std::string(what) + ": " + names(task, pick));
  };
  role_line("metric-only fluents (carried as g)", VarRole::METRIC_ONLY);
  role_line("dominance fluents, more is better", VarRole::HIGHER_BETTER);
  role_line("dominance fluents, less is better", VarRole::LOWER_BETTER);
  role_line("irrelevant fluents", VarRole::IRRELEVANT);
  for (std::size_t x = 0; x < n; ++x) pick[x] = !std::isnan(f.bounds.clock_rate[x]);
  out.push_back("clock-like fluents: " + names(task, pick));
  std::ostringstream deadline;
  deadline << "goal deadline: " << f.bounds.deadline << " s (horizon " << f.bounds.horizon << " s)";
  out.push_back(deadline.str());
  out.push_back("exactly-one groups: " + std::to_string(f.groups.size()));
  std::string once;
  auto list = [&](const std::vector<bool>& pick, auto&& name) {
    for (std::size_t i = 0; i < pick.size(); ++i) {
      if (!pick[i]) continue;
      if (!once.empty()) once += ", ";
      once += name(i);
    }
  };
  list(f.one_shot.actions, [&](std::size_t i) { return task.actions[i].name; });
  list(f.one_shot.events, [&](std::size_t i) { return task.events[i].name; });
  list(f.one_shot.starts, [&](std::size_t i) { return task.durative_actions[i].name; });
  out.push_back("at most once on any path: " + (once.empty() ? std::string("none") : once));
  for (std::size_t x = 0; x < n; ++x) pick[x] = f.safe.level_known(x);
  out.push_back("safe levels: " + names(task, pick));
  for (std::size_t x = 0; x < n; ++x) pick[x] = f.shift.enabled && f.shift.rate[x] != 0.0;
  out.push_back(f.shift.enabled ? "time-shift dominance: on (shifted: " + names(task, pick) + ")"
                                : "time-shift dominance: off (" + f.shift.why_not + ")");
  out.push_back(std::string("metric increments: ") +
                (f.metric_nonnegative ? "proven non-negative" : "not proven non-negative (checked on every transition)"));
  explain_progress(task, f, out);
  for (const Motion& m : f.motions) {
    std::ostringstream line;
    line << "motion: " << task.numvar_names[m.x.index()] << "' = " << m.k << " " << task.numvar_names[m.v.index()]
         << ", " << task.numvar_names[m.v.index()] << "' in [" << m.a_lo << ", " << m.a_hi << "], "
         << m.targets.size() << " target band(s)";
    out.push_back(line.str());
  }
  return out;
}

}  // namespace pddl::planner
