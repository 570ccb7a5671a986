// The layer loop of the time-relaxed reachability heuristic ("trr",
// time_relaxation.h): from a state, layer after layer until the goal can
// hold, several layers at a time where nothing discrete can change
// [LayerJumps].
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/heuristics/time_relaxation.h"

namespace pddl::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxEnclosureRounds = 4;
constexpr int kMaxJumpLayers = 1 << 20;

}  // namespace

void TimeRelaxationHeuristic::init(const core::State& s) {
  const std::size_t n = s.values.size();
  box_.resize(n);
  clock_origin_.assign(n, 0.0);
  for (std::size_t x = 0; x < n; ++x) {
    const double v = s.values[x];
    box_[x] = std::isnan(v) ? Interval::everything() : Interval::point(v);
    if (!std::isnan(clock_rate_[x])) clock_origin_[x] = v - clock_rate_[x] * s.time;
  }
  can_true_.assign(s.atoms.begin(), s.atoms.end());
  can_false_.resize(s.atoms.size());
  for (std::size_t i = 0; i < s.atoms.size(); ++i) can_false_[i] = !s.atoms[i];
  started_.assign(task_.durative_actions.size(), false);
  earliest_end_.assign(task_.durative_actions.size(), kInf);
  for (const auto& r : s.running) {
    started_[r.action.index()] = true;
    const double end = r.open ? r.start + r.min_duration : r.end();
    earliest_end_[r.action.index()] = std::min(earliest_end_[r.action.index()], end);
  }
  used_actions_.assign(task_.actions.size(), false);
  used_events_.assign(task_.events.size(), false);
  used_starts_.assign(task_.durative_actions.size(), false);
  next_timed_ = s.next_timed_effect;
  mark_all_dirty();
}

// Into `out`, whose buffers are reused (no allocation per layer jump).
void TimeRelaxationHeuristic::save_discrete(Discrete& out) const {
  out.can_true = can_true_;
  out.can_false = can_false_;
  out.started = started_;
  out.used_actions = used_actions_;
  out.used_events = used_events_;
  out.used_starts = used_starts_;
  out.earliest_end = earliest_end_;
  out.next_timed = next_timed_;
}

bool TimeRelaxationHeuristic::discrete_unchanged(const Discrete& d) const {
  return d.can_true == can_true_ && d.can_false == can_false_ && d.started == started_ &&
         d.used_actions == used_actions_ && d.used_events == used_events_ && d.used_starts == used_starts_ &&
         d.earliest_end == earliest_end_ && d.next_timed == next_timed_;
}

void TimeRelaxationHeuristic::restore(const Discrete& d) {
  can_true_ = d.can_true;
  can_false_ = d.can_false;
  started_ = d.started;
  used_actions_ = d.used_actions;
  used_events_ = d.used_events;
  used_starts_ = d.used_starts;
  earliest_end_ = d.earliest_end;
  next_timed_ = d.next_timed;
}

double TimeRelaxationHeuristic::next_due(double t) const {
  double due = kInf;
  if (next_timed_ < task_.timed_effects.size()) due = task_.timed_effects[next_timed_].time;
  for (std::size_t d = 0; d < earliest_end_.size(); ++d) {
    if (started_[d] && earliest_end_[d] > t + 1e-9) due = std::min(due, earliest_end_[d]);
  }
  return due;
}

double TimeRelaxationHeuristic::layer(double t, double width) {
  const std::size_t n = box_.size();
  // The box that holds every state during [t, t + width].
  std::vector<Interval>& start = layer_start_;
  start = box_;
  for (int round = 0; round < kMaxEnclosureRounds; ++round) {
    rates(rate_);
    enclosure_ = start;
    for (std::size_t x = 0; x < n; ++x) {
      Interval moved = {start[x].lo + width * std::min(0.0, rate_[x].lo),
                        start[x].hi + width * std::max(0.0, rate_[x].hi)};
      if (std::isnan(moved.lo)) moved.lo = -kInf;
      if (std::isnan(moved.hi)) moved.hi = kInf;
      enclosure_[x] = intersect(hull(start[x], moved), constraint_box_[x]);
    }
    const bool stable = enclosure_ == box_;
    box_ = enclosure_;
    set_clocks(t, width);
    if (stable) break;
    if (round == kMaxEnclosureRounds - 1) {
      for (std::size_t x = 0; x < n; ++x) {
        if (std::isnan(clock_rate_[x]) && !(box_[x] == start[x])) box_[x] = constraint_box_[x];
      }
    }
  }
  // Events (and anything else) whose conditions can hold somewhere in the
  // layer may switch modes in the middle of it (the shuttle's cooling ends
  // half-way through a step): let them apply before bounding the rate, so
  // that every mode the layer can be in counts.
  closure(t + width);
  const double cost = width * metric_rate_lower_bound();
  set_clocks(t + width, 0.0);
  closure(t + width);
  return cost;
}

double TimeRelaxationHeuristic::estimate(const core::State& s) {
  init(s);
  double progress = progress_ ? progress_->estimate(s) : 0.0;
  if (kinematic_) progress = std::max(progress, kinematic_->estimate(s));
  if (progress == kDeadEnd || !layers_) return progress;
  closure(s.time);
  if (possible(task_.goal)) return progress;
  const double dt = options_.dt;
  double h = 0.0;
  double t = s.time;
  int jump = 2;  // layers the next jump tries
  while (true) {
    if (t + dt > options_.horizon + 1e-9) return kDeadEnd;
    // [LayerJumps] Up to the next timed effect or durative end, and within
    // the horizon; kept only if nothing discrete became possible.
    const double due = next_due(t);
    int k = std::min(jump, static_cast<int>(std::floor((options_.horizon - t) / dt + 1e-9)));
    if (std::isfinite(due)) k = std::min(k, static_cast<int>(std::floor((due - t) / dt + 1e-9)));
    if (k >= 2 && options_.layer_jumps) {
      save_discrete(jump_discrete_);
      jump_box_ = box_;
      const double cost = layer(t, k * dt);
      if (discrete_unchanged(jump_discrete_) && !possible(task_.goal)) {
        h += cost;
        t += k * dt;
        jump = std::min(2 * jump, kMaxJumpLayers);
        continue;
      }
      restore(jump_discrete_);
      box_ = jump_box_;
      mark_all_dirty();
      jump = 2;
    }
    h += layer(t, dt);
    t += dt;
    if (possible(task_.goal)) return std::max({0.0, h, progress});
  }
}

}  // namespace pddl::planner
