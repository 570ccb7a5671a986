#include "core/sim/replay.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace pddl::core {

std::optional<std::vector<ResolvedStep>> resolve_plan(const Task& task,
                                                      const std::vector<NamedStep>& steps,
                                                      std::string& error,
                                                      std::size_t& failed_index) {
  std::unordered_map<std::string, Snap> by_name;
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    by_name.emplace(task.actions[a].name, Snap::action(ActionId(static_cast<std::int32_t>(a))));
  }
  for (std::size_t d = 0; d < task.durative_actions.size(); ++d) {
    by_name.emplace(task.durative_actions[d].name,
                    Snap::start(DurativeId(static_cast<std::int32_t>(d)), 0.0));
  }
  std::vector<ResolvedStep> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const NamedStep& st = steps[i];
    failed_index = i;
    auto it = by_name.find(st.name);
    if (it == by_name.end()) {
      error = "unknown action '" + st.name + "' (not an action of the grounded task; "
              "wrong name or arguments, or pruned as unreachable)";
      return std::nullopt;
    }
    Snap snap = it->second;
    if (snap.kind == Snap::Kind::START) {
      if (!st.duration) {
        error = "durative action '" + st.name + "' has no [duration]";
        return std::nullopt;
      }
      snap.duration = *st.duration;
    }
    out.push_back({st.time, snap});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ResolvedStep& a, const ResolvedStep& b) { return a.time < b.time; });
  return out;
}

int plan_time_decimals(double epsilon) {
  int d = 3;
  while (d < 9 && std::fabs(epsilon * std::pow(10.0, d) - std::round(epsilon * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

double printed_time(double t, double epsilon) {
  const double scale = std::pow(10.0, plan_time_decimals(epsilon));
  return std::round(t * scale) / scale;
}

const std::string& snap_name(const Task& task, const Snap& snap) {
  if (snap.kind != Snap::Kind::ACTION) return task.durative_actions[static_cast<std::size_t>(snap.index)].name;
  return task.actions[static_cast<std::size_t>(snap.index)].name;
}

ReplayResult replay(const Task& task, const std::vector<ResolvedStep>& plan,
                    const SimOptions& options, double same_instant, TraceSink* trace,
                    double end_time) {
  Simulator sim(task, options);
  sim.set_trace(trace);
  ReplayResult r;
  State s = sim.initial_state();
  r.outcome = sim.start(s);
  std::size_t i = 0;
  std::vector<Snap> happening;
  while (r.outcome.ok() && i < plan.size()) {
    double t = plan[i].time;
    std::size_t first = i;
    happening.clear();
    // "Closer than same_instant" (VAL's -t): 1.001 - 1.000 is a hair under
    // 0.001 in binary, so the comparison keeps a margin.
    while (i < plan.size() &&
           (plan[i].time - t <= 1e-12 || plan[i].time - t < same_instant - 1e-9)) {
      happening.push_back(plan[i++].snap);
    }
    if (t > s.time) {
      r.outcome = sim.advance(s, t);
      if (!r.outcome.ok()) break;
    }
    r.outcome = sim.apply_happening(s, happening);
    if (!r.outcome.ok()) {
      // MUTEX names the second snap; otherwise the first one of the happening
      // is the best guess unless the outcome names an action.
      r.failed_step = static_cast<int>(first);
      if (r.outcome.subject == Subject::ACTION || r.outcome.subject == Subject::DURATIVE_START) {
        for (std::size_t k = first; k < i; ++k) {
          if (plan[k].snap.index == r.outcome.index) r.failed_step = static_cast<int>(k);
        }
      }
    }
  }
  if (r.outcome.ok()) {
    double last_end = s.time;
    for (const RunningAction& ra : s.running) last_end = std::max(last_end, ra.end());
    if (end_time > last_end) last_end = end_time;  // false for NaN
    if (last_end > s.time) r.outcome = sim.advance(s, last_end);
    if (r.outcome.ok()) r.outcome = sim.settle(s);
  }
  r.end_time = s.time;
  r.goal_reached = r.outcome.ok() && sim.goal_holds(s);
  r.metric = sim.metric_value(s);
  r.final_state = std::move(s);
  return r;
}

}  // namespace pddl::core
