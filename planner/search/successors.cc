#include "planner/search/successors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/sim_eval.h"
#include "core/task/expression.h"

namespace pddl::planner {

namespace {

bool reads_duration(const core::NumExpr& e) {
  return std::any_of(e.code.begin(), e.code.end(), [](const core::Instr& in) { return in.op == core::Op::DURATION; });
}

bool reads_duration(const core::Condition& c) {
  if (c.kind == core::Condition::Kind::COMPARE) return reads_duration(c.comparison.lhs) || reads_duration(c.comparison.rhs);
  return std::any_of(c.kids.begin(), c.kids.end(), [](const core::Condition& k) { return reads_duration(k); });
}

bool reads_duration(const std::vector<core::EffectSet>& effects) {
  for (const core::EffectSet& e : effects) {
    if (reads_duration(e.condition)) return true;
    for (const core::NumericEffect& n : e.numeric)
      if (reads_duration(n.value)) return true;
  }
  return false;
}

// A duration that can be decided at the end: a range (no `=` constraint),
// and nothing before the end reads ?duration.
bool openable(const core::DurativeAction& d) {
  bool exact = false;
  for (const core::DurationConstraint& c : d.duration) exact = exact || c.op == core::CmpOp::EQ;
  if (exact) return false;
  if (reads_duration(d.at_start) || reads_duration(d.over_all) || reads_duration(d.start_effects)) return false;
  return std::none_of(d.continuous.begin(), d.continuous.end(),
                      [](const core::ContinuousEffect& r) { return reads_duration(r.rate); });
}

bool any_condition_reads_time(const core::Task& task) {
  bool any = core::reads_time(task.goal);
  for (const auto& a : task.actions) any = any || core::reads_time(a.precondition);
  for (const auto& d : task.durative_actions) any = any || core::reads_time(d.at_start) || core::reads_time(d.at_end);
  for (const auto& d : task.durative_actions)
    for (const auto& c : d.duration) any = any || core::reads_time(c.bound);
  return any;
}

}  // namespace

void PruneCounter::count(const core::Task& task, const core::Outcome& o) {
  auto key = std::make_tuple(static_cast<int>(o.violation), static_cast<int>(o.subject), o.index);
  auto [it, fresh] = by_reason_.try_emplace(key, 0, std::string());
  if (fresh) it->second.second = core::describe(task, o);
  ++it->second.first;
}

std::vector<std::pair<std::int64_t, std::string>> PruneCounter::reasons() const {
  std::vector<std::pair<std::int64_t, std::string>> out;
  for (const auto& [key, entry] : by_reason_) out.push_back(entry);
  if (horizon_ > 0) out.emplace_back(horizon_, "the next step would pass the horizon");
  if (frozen_ > 0) out.emplace_back(frozen_, "waiting changes nothing any more and no action applies");
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return out;
}

SuccessorGenerator::SuccessorGenerator(const core::Task& task, core::Simulator& sim, const SuccessorOptions& options)
    : task_(task), sim_(sim), options_(options) {
  for (const core::DurativeAction& d : task.durative_actions) openable_.push_back(openable(d));
  conditions_read_time_ = any_condition_reads_time(task);
  if (!options_.is_goal) options_.is_goal = [this](const core::State& s) { return sim_.goal_holds(s); };
}

SuccessorGenerator::SuccessorGenerator(const core::Task& task, core::Simulator& sim, double dt, double horizon)
    : SuccessorGenerator(task, sim, SuccessorOptions{dt, horizon, 1, false, nullptr}) {}

std::int64_t SuccessorGenerator::tick_of(double time) const { return std::llround(time / options_.dt); }

bool SuccessorGenerator::instance_running(const core::State& s, std::size_t d, int& count) const {
  count = 0;
  for (const core::RunningAction& r : s.running) count += r.action.index() == d ? 1 : 0;
  return count > 0;
}

// The whole ticks of a duration range (an action ends on a tick if it
// starts on one), and its closed lower end if that is not a tick.
void SuccessorGenerator::enumerate_durations(const core::DurativeAction& da, const core::State& s,
                                             std::vector<double>& out) const {
  out.clear();
  core::EvalContext ctx{s.values, s.time, 0.0, &task_.externals};
  double lo = 0.0, hi = options_.horizon - s.time;
  bool lo_open = false, hi_open = false;
  for (const core::DurationConstraint& c : da.duration) {
    double b = core::evaluate(c.bound, ctx);
    switch (c.op) {
      case core::CmpOp::EQ: out.push_back(b); return;
      case core::CmpOp::GE: if (b >= lo) { lo = b; lo_open = false; } break;
      case core::CmpOp::GT: if (b >= lo) { lo = b; lo_open = true; } break;
      case core::CmpOp::LE: if (b <= hi) { hi = b; hi_open = false; } break;
      case core::CmpOp::LT: if (b <= hi) { hi = b; hi_open = true; } break;
      case core::CmpOp::NE: break;
    }
  }
  const double dt = options_.dt;
  if (!lo_open && lo > 0.0 && std::fmod(lo, dt) != 0.0) out.push_back(lo);
  for (std::int64_t k = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(lo / dt)));
       out.size() < kMaxDurationCandidates; ++k) {
    double d = static_cast<double>(k) * dt;
    if (d > hi || (hi_open && d >= hi)) break;
    if (lo_open && d <= lo) continue;
    out.push_back(d);
  }
}

void SuccessorGenerator::candidate_snaps(const core::State& s, std::vector<core::Snap>& out) {
  out.clear();
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    out.push_back(core::Snap::action(core::ActionId(static_cast<std::int32_t>(a))));
  }
  for (std::size_t d = 0; d < task_.durative_actions.size(); ++d) {
    const core::DurativeId id(static_cast<std::int32_t>(d));
    int running = 0;
    if (instance_running(s, d, running) && running >= options_.self_overlap) continue;  // [NoSelfOverlap]
    if (openable_[d]) {
      out.push_back(core::Snap::start_open(id));
      // A closed lower end that is no tick: the action may end exactly there.
      core::EvalContext ctx{s.values, s.time, 0.0, &task_.externals};
      for (const core::DurationConstraint& c : task_.durative_actions[d].duration) {
        if (c.op != core::CmpOp::GE) continue;
        const double lo = core::evaluate(c.bound, ctx);
        if (lo > 0.0 && std::fmod(lo, options_.dt) != 0.0) out.push_back(core::Snap::start(id, lo));
      }
      continue;
    }
    enumerate_durations(task_.durative_actions[d], s, durations_);
    for (double duration : durations_) out.push_back(core::Snap::start(id, duration));
  }
  for (const core::RunningAction& r : s.running) {
    if (!r.open) continue;
    const core::Snap end = core::Snap::end(r.action);
    if (std::find(out.begin(), out.end(), end) == out.end()) out.push_back(end);
  }
}

bool SuccessorGenerator::any_snap(const core::State& s, PruneCounter& prunes) {
  candidate_snaps(s, probe_snaps_);
  for (const core::Snap& snap : probe_snaps_) {
    if (!sim_.applicable(s, snap)) continue;
    probe_ = s;
    const core::Outcome o = sim_.apply_happening(probe_, std::span<const core::Snap>(&snap, 1));
    if (o.ok()) return true;
    (void)prunes;  // counted when the state itself is expanded
  }
  return false;
}

bool SuccessorGenerator::wait_from(const core::State& s, bool jump, PruneCounter& prunes) {
  wait_ = s;
  while (true) {
    // Ticks are counted, not accumulated, so a long plan does not drift.
    const double until = static_cast<double>(tick_of(wait_.time) + 1) * options_.dt;
    if (until > options_.horizon + 1e-9) {
      prunes.count_horizon();
      return false;
    }
    scratch_ = wait_;
    const core::Outcome o = sim_.advance(scratch_, until);
    if (!o.ok()) {
      prunes.count(task_, o);
      return false;
    }
    const bool frozen = !conditions_read_time_ && scratch_.running.empty() && wait_.running.empty() &&
                        scratch_.next_timed_effect >= task_.timed_effects.size() &&
                        scratch_.atoms == wait_.atoms && scratch_.values == wait_.values;
    std::swap(wait_, scratch_);
    if (!jump || options_.is_goal(wait_) || any_snap(wait_, prunes)) return true;
    if (frozen) {
      prunes.count_frozen();
      return false;
    }
    ++jumped_;
  }
}

void SuccessorGenerator::generate(const core::State& s, PruneCounter& prunes,
                                  const std::function<void(const Label&, const core::State&)>& emit) {
  Label label;
  label.kind = Label::Kind::SNAP;
  bool any = false;
  candidate_snaps(s, snaps_);
  for (const core::Snap& snap : snaps_) {
    if (!sim_.applicable(s, snap)) continue;
    scratch_ = s;
    const core::Outcome o = sim_.apply_happening(scratch_, std::span<const core::Snap>(&snap, 1));
    if (!o.ok()) {
      prunes.count(task_, o);
      continue;
    }
    label.snap = snap;
    label.at = s.time;
    // An open start's label keeps its longest duration, the end it gets
    // when no END snap comes first (the written plan needs it).
    if (snap.kind == core::Snap::Kind::START && snap.open) label.snap.duration = scratch_.running.back().duration;
    any = true;
    emit(label, scratch_);
  }
  // Jump only from a state with no other choice (found just now, at no
  // extra cost): where snaps apply, the wait goes one tick.
  if (!wait_from(s, options_.jump && !any && !options_.is_goal(s), prunes)) return;
  Label wait;
  wait.kind = Label::Kind::WAIT;
  emit(wait, wait_);
}

}  // namespace pddl::planner
