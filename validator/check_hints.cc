#include "validator/check_hints.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/task/expression.h"
#include "core/task/tolerance.h"

namespace pddl::validator {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The first step of the happening that step `failed` belongs to, grouped the
// way core::replay groups steps (closer than the tolerance to the first).
std::size_t happening_start(const std::vector<core::ResolvedStep>& plan, std::size_t failed, double tolerance) {
  std::size_t i = 0;
  while (i < plan.size()) {
    const double t = plan[i].time;
    const std::size_t first = i;
    while (i < plan.size() && (plan[i].time - t <= 1e-12 || plan[i].time - t < tolerance - 1e-9)) ++i;
    if (failed < i) return first;
  }
  return failed;
}

// Watches time pass around the step's time t0 and notes where the failed
// condition holds: the last instant before t0, the first at or after it, and
// the event that made it hold there.
class Watcher : public core::TraceSink {
 public:
  Watcher(const core::Simulator& sim, const core::Condition& c, double duration, double t0, double tol)
      : sim_(sim), cond_(c), duration_(duration), t0_(t0), tol_(tol) {}

  void on_sample(double time, const core::State& s) override { look(time, s, core::Subject::NONE, -1); }
  void on_happening(core::Subject subject, std::int32_t index, double time, const core::State& s) override {
    look(time, s, subject, index);
  }

  double before = kNone;      // last time in [t0 - tol, t0) where it held
  double after = kNone;       // first time in [t0, t0 + tol] where it holds
  double not_yet = kNone;     // last time it did not, before `after`
  std::int32_t event = -1;    // the event whose firing made it hold at `after`
  core::State after_state;

 private:
  void look(double time, const core::State& s, core::Subject subject, std::int32_t index) {
    if (time < t0_ - tol_ - 1e-12 || time > t0_ + tol_ + 1e-12) return;
    const bool holds = sim_.holds(cond_, s, duration_);
    if (time < t0_ - 1e-12) {
      if (holds) before = time;
      return;
    }
    if (!std::isnan(after)) return;
    if (!holds) {
      not_yet = time;
      return;
    }
    after = time;
    after_state = s;
    if (subject == core::Subject::EVENT) event = index;
  }

  const core::Simulator& sim_;
  const core::Condition& cond_;
  double duration_;
  double t0_, tol_;
};

// The first multiple of the tolerance after t: a time for the step that is
// a happening of its own after whatever happens at t.
double next_slot(double t, double tol) { return (std::floor(t / tol + 1e-6) + 1.0) * tol; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", std::round(v * 1e9) / 1e9);
  return buf;
}

// "(ready) becomes true", "v = 0 holds", "the condition holds".
std::string what_holds(const core::Task& task, const core::Outcome& o, const core::State& s) {
  if (o.atom.valid()) {
    return "(" + task.atom_names[o.atom.index()] + ") becomes " + (s.atoms[o.atom.index()] ? "true" : "false");
  }
  if (o.has_comparison && o.comparison != nullptr) {
    const core::Outcome probe = o;
    std::string text = core::describe(task, probe);
    const std::size_t colon = text.find(": ", text.find(" at t="));
    const std::size_t is = text.find(" is ", colon);
    if (colon != std::string::npos && is != std::string::npos) return text.substr(colon + 2, is - colon - 2) + " holds";
  }
  return "the condition holds";
}

struct Replayed {
  core::State base;      // after the last step before the failing happening
  bool ok = false;
};

// Replays the steps before `first` (groups as replay does); time passes
// from t0 - tol with `watcher` attached and a fine trace step.
Replayed replay_prefix(const core::Task& task, const std::vector<core::ResolvedStep>& plan, std::size_t first,
                       core::SimOptions options, double t0, double tol, Watcher& watcher) {
  Replayed out;
  core::Simulator coarse(task, options);
  options.trace_step = tol / 64;
  core::Simulator fine(task, options);
  fine.set_trace(&watcher);
  core::State s = coarse.initial_state();
  if (!coarse.start(s).ok()) return out;
  std::size_t i = 0;
  std::vector<core::Snap> group;
  while (i < first) {
    const double t = plan[i].time;
    group.clear();
    while (i < first && (plan[i].time - t <= 1e-12 || plan[i].time - t < tol - 1e-9)) group.push_back(plan[i++].snap);
    core::Simulator& sim = t >= t0 - tol ? fine : coarse;
    if (&sim == &fine && s.time < t0 - tol && !coarse.advance(s, t0 - tol).ok()) return out;
    if (t > s.time && !sim.advance(s, t).ok()) return out;
    if (!sim.apply_happening(s, group).ok()) return out;
  }
  if (s.time < t0 - tol && !coarse.advance(s, t0 - tol).ok()) return out;
  out.base = s;
  out.ok = fine.advance(s, t0 + tol).ok() || !std::isnan(watcher.after);
  return out;
}

// Narrows [lo, hi] (not holding at lo, holding at hi) to the first instant it holds.
double first_holding(const core::Simulator& sim, const core::State& base, const core::Condition& c, double duration,
                     double lo, double hi) {
  core::Simulator probe(sim.task(), sim.options());
  for (int k = 0; k < 60 && hi - lo > 1e-9; ++k) {
    const double mid = 0.5 * (lo + hi);
    core::State s = base;
    if (mid > s.time && !probe.advance(s, mid).ok()) break;
    (sim.holds(c, s, duration) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

std::string ordering_hint(const core::Task& task, const std::vector<core::ResolvedStep>& plan, std::size_t failed,
                          const core::SimOptions& options, double tolerance, const core::Outcome& outcome) {
  if (outcome.violation != core::Violation::PRECONDITION || failed >= plan.size() || tolerance <= 0) return "";
  const core::Snap& snap = plan[failed].snap;
  const auto index = static_cast<std::size_t>(snap.index);
  const core::Condition& cond = snap.kind == core::Snap::Kind::ACTION ? task.actions[index].precondition
                                                                       : task.durative_actions[index].at_start;
  const std::size_t first = happening_start(plan, failed, tolerance);
  const double t0 = plan[first].time;
  core::SimOptions quiet = options;
  quiet.trace_step = 0.0;
  core::Simulator sim(task, quiet);
  Watcher w(sim, cond, snap.duration, t0, tolerance);
  Replayed r = replay_prefix(task, plan, first, quiet, t0, tolerance, w);
  if (!r.ok) return "";
  if (!std::isnan(w.after)) {
    double at = w.after;
    if (w.event < 0 && !std::isnan(w.not_yet)) at = first_holding(sim, r.base, cond, snap.duration, w.not_yet, w.after);
    const std::string what = what_holds(task, outcome, w.after_state);
    const std::string by = w.event >= 0 ? " by event " + task.events[static_cast<std::size_t>(w.event)].name : "";
    if (at - t0 <= core::tol::kSameInstant) {
      return what + " at t=" + number(t0) + by + ", which fires after the steps at t=" + number(t0) +
             "; schedule it at " + number(next_slot(t0, tolerance));
    }
    return what + " at t=" + number(at) + by + ", " + number(at - t0) + " s after the step at t=" + number(t0) +
           "; schedule it at " + number(next_slot(at, tolerance));
  }
  if (!std::isnan(w.before)) {
    return "the condition holds until t=" + number(w.before) + " at least, " + number(t0 - w.before) +
           " s before the step at t=" + number(t0) + "; schedule it at " + number(w.before);
  }
  return "";
}

}  // namespace pddl::validator
