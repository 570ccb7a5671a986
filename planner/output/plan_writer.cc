#include "planner/output/plan_writer.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace pddl::planner {

std::vector<WrittenStep> schedule_for_val(const core::Task& task, const std::vector<PlanStep>& plan,
                                          double epsilon) {
  std::vector<WrittenStep> out;
  double instant = -1.0;
  int k = 0;
  // Times are kept exactly as they will be printed, so that the plan the
  // planner checks is the plan a reader of its output gets.
  const double scale = std::pow(10.0, time_decimals(epsilon));
  for (const PlanStep& p : plan) {
    if (p.time != instant) {
      instant = p.time;
      k = p.after_events ? 1 : 0;
    }
    WrittenStep w;
    w.time = std::round((instant + k * epsilon) * scale) / scale;
    w.instant = instant;
    w.snap = p.snap;
    w.name = core::snap_name(task, p.snap);
    if (p.snap.kind == core::Snap::Kind::START) w.duration = p.snap.duration;
    out.push_back(std::move(w));
    ++k;
  }
  return out;
}

int time_decimals(double epsilon) {
  int d = 3;
  while (d < 9 && std::fabs(epsilon * std::pow(10.0, d) - std::round(epsilon * std::pow(10.0, d))) > 1e-6) ++d;
  return d;
}

core::ReplayResult fit_to_val(const core::Task& task, std::vector<WrittenStep>& steps,
                              const core::SimOptions& options, double epsilon, int max_moves,
                              double end_time) {
  const double scale = std::pow(10.0, time_decimals(epsilon));
  core::ReplayResult r = core::replay(task, to_resolved(steps), options, epsilon, nullptr, end_time);
  for (int move = 0; move < max_moves && !r.valid(); ++move) {
    if (r.outcome.violation != core::Violation::PRECONDITION || r.failed_step < 0) break;
    // replay() sorts steps by time stably, and so are ours: indices agree.
    auto i = static_cast<std::size_t>(r.failed_step);
    const double instant = steps[i].instant;
    for (std::size_t j = i; j < steps.size() && steps[j].instant == instant; ++j) {
      steps[j].time = std::round((steps[j].time + epsilon) * scale) / scale;
    }
    r = core::replay(task, to_resolved(steps), options, epsilon, nullptr, end_time);
  }
  return r;
}

void write_plan(std::ostream& out, const std::vector<WrittenStep>& steps, int decimals) {
  char buf[64];
  for (const WrittenStep& w : steps) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, w.time);
    out << buf << ": (" << w.name << ")";
    if (w.duration) {
      std::snprintf(buf, sizeof buf, "%.*f", decimals, *w.duration);
      out << " [" << buf << "]";
    }
    out << '\n';
  }
}

std::vector<core::ResolvedStep> to_resolved(const std::vector<WrittenStep>& steps) {
  std::vector<core::ResolvedStep> out;
  for (const WrittenStep& w : steps) out.push_back({w.time, w.snap});
  return out;
}

}  // namespace pddl::planner
