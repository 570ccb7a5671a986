#include "planner/output/plan_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace pddl::planner {

namespace {

// The time each step is written at (see schedule_for_val).
std::vector<double> written_times(const std::vector<PlanStep>& plan, double epsilon, bool one_happening) {
  // Times are kept exactly as they will be printed, so that the plan the
  // planner checks is the plan a reader of its output gets.
  auto printed = [epsilon](double t) { return core::printed_time(t, epsilon); };
  std::vector<double> at(plan.size());
  // What the search did after a fixed-duration action's end (at the end's
  // instant or later) is written after the end: VAL reads an end and a step
  // at one time as one happening. An action written an epsilon late ends an
  // epsilon late, so in a chain (each start needing the end before it) the
  // lag adds up.
  struct Lagged {
    double search_end, written_end;
  };
  std::vector<Lagged> ends;
  // An open (two-decision) start's END keeps the duration the search gave
  // it: written at least that long after the written start, so a start an
  // epsilon late ends an epsilon late instead of an epsilon short of its
  // least duration [OpenEndKeepsDuration]. By durative index: the written
  // start and the search's start instant of the running open instance.
  struct OpenStart {
    int index;
    double written, instant;
  };
  std::vector<OpenStart> open_starts;
  double instant = -1.0;
  int k = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const bool new_instant = plan[i].time != instant;
    if (new_instant) {
      instant = plan[i].time;
      k = plan[i].after_events ? 1 : 0;
    }
    double t = instant + k * epsilon;
    for (const Lagged& e : ends)
      if (e.search_end <= instant + 1e-9 && e.written_end + epsilon > t) t = e.written_end + epsilon;
    const core::Snap& sn = plan[i].snap;
    if (sn.kind == core::Snap::Kind::END) {
      for (auto o = open_starts.begin(); o != open_starts.end(); ++o) {
        if (o->index != sn.index) continue;
        t = std::max(t, o->written + (instant - o->instant));
        open_starts.erase(o);
        break;
      }
    }
    // Never before an earlier step; after it unless both are one happening.
    if (i > 0) t = std::max(t, at[i - 1] + (one_happening && !new_instant ? 0.0 : epsilon));
    at[i] = printed(std::max(t, instant + k * epsilon));
    if (!one_happening) ++k;  // an END takes its place in the order too: steps after it follow it
    if (sn.kind == core::Snap::Kind::START && !sn.open) {
      ends.push_back({instant + sn.duration, at[i] + sn.duration});
    }
    if (sn.kind == core::Snap::Kind::START && sn.open) open_starts.push_back({sn.index, at[i], instant});
  }
  return at;
}

}  // namespace

std::vector<WrittenStep> schedule_for_val(const core::Task& task, const std::vector<PlanStep>& plan,
                                          double epsilon, bool one_happening) {
  auto printed = [epsilon](double t) { return core::printed_time(t, epsilon); };
  const std::vector<double> at = written_times(plan, epsilon, one_happening);
  std::vector<WrittenStep> out;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& p = plan[i];
    if (p.snap.kind == core::Snap::Kind::END) continue;  // written as the start's duration
    WrittenStep w;
    w.time = at[i];
    w.instant = p.time;
    w.snap = p.snap;
    w.name = core::snap_name(task, p.snap);
    if (p.snap.kind == core::Snap::Kind::START) {
      // An open start lasts until its END (the first of its action after
      // it), or its longest duration when none came [TwoDecisionDurations].
      double duration = p.snap.duration;
      if (p.snap.open) {
        for (std::size_t j = i + 1; j < plan.size(); ++j) {
          if (plan[j].snap.kind == core::Snap::Kind::END && plan[j].snap.index == p.snap.index) {
            duration = printed(at[j] - at[i]);
            break;
          }
        }
        w.snap = core::Snap::start(core::DurativeId(p.snap.index), duration);
      }
      w.duration = duration;
    }
    out.push_back(std::move(w));
  }
  return out;
}

int time_decimals(double epsilon) { return core::plan_time_decimals(epsilon); }

core::ReplayResult fit_to_val(const core::Task& task, std::vector<WrittenStep>& steps,
                              const core::SimOptions& options, double epsilon, int max_moves,
                              double end_time) {
  core::ReplayResult r = core::replay(task, to_resolved(steps), options, epsilon, nullptr, end_time);
  for (int move = 0; move < max_moves && !r.valid(); ++move) {
    if (r.outcome.violation != core::Violation::PRECONDITION || r.failed_step < 0) break;
    // replay() sorts steps by time stably, and so are ours: indices agree.
    auto i = static_cast<std::size_t>(r.failed_step);
    const double instant = steps[i].instant;
    for (std::size_t j = i; j < steps.size() && steps[j].instant == instant; ++j) {
      steps[j].time = core::printed_time(steps[j].time + epsilon, epsilon);
    }
    r = core::replay(task, to_resolved(steps), options, epsilon, nullptr, end_time);
  }
  return r;
}

std::optional<double> plan_end_after_waiting(const std::vector<WrittenStep>& steps, double goal_time, double epsilon) {
  double last = 0.0;
  for (const WrittenStep& w : steps) last = std::max(last, w.time + (w.duration ? *w.duration : 0.0));
  if (goal_time <= last + epsilon / 2) return std::nullopt;
  return core::printed_time(goal_time, epsilon);
}

void write_plan(std::ostream& out, const std::vector<WrittenStep>& steps, int decimals, std::optional<double> end) {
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
  if (end) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, *end);
    out << "; " << buf << ": @PlanEND\n";
  }
}

std::vector<core::ResolvedStep> to_resolved(const std::vector<WrittenStep>& steps) {
  std::vector<core::ResolvedStep> out;
  for (const WrittenStep& w : steps) out.push_back({w.time, w.snap});
  return out;
}

}  // namespace pddl::planner
