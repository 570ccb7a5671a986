#include "planner/search/successors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/task/expression.h"

namespace pddl::planner {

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
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  return out;
}

SuccessorGenerator::SuccessorGenerator(const core::Task& task, core::Simulator& sim, double dt,
                                       double horizon)
    : task_(task), sim_(sim), dt_(dt), horizon_(horizon) {}

std::int64_t SuccessorGenerator::tick_of(double time) const {
  return std::llround(time / dt_);
}

void SuccessorGenerator::duration_candidates(const core::DurativeAction& da,
                                             const core::State& s,
                                             std::vector<double>& out) const {
  out.clear();
  core::EvalContext ctx{s.values, s.time, 0.0, &task_.externals};
  double lo = 0.0, hi = horizon_ - s.time;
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
  // A range: every whole number of steps in it (an action ends on a tick if
  // it starts on one), and its closed lower end if that is not a tick.
  constexpr std::size_t kMaxCandidates = 256;
  if (!lo_open && lo > 0.0 && std::fmod(lo, dt_) != 0.0) out.push_back(lo);
  for (std::int64_t k = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(lo / dt_)));
       out.size() < kMaxCandidates; ++k) {
    double d = static_cast<double>(k) * dt_;
    if (d > hi || (hi_open && d >= hi)) break;
    if (lo_open && d <= lo) continue;
    out.push_back(d);
  }
}

void SuccessorGenerator::generate(
    const core::State& s, PruneCounter& prunes,
    const std::function<void(const Label&, const core::State&)>& emit) {
  Label label;
  label.kind = Label::Kind::SNAP;
  auto try_snap = [&](const core::Snap& snap) {
    if (!sim_.applicable(s, snap)) return;
    scratch_ = s;
    core::Outcome o = sim_.apply_happening(scratch_, std::span<const core::Snap>(&snap, 1));
    if (!o.ok()) {
      prunes.count(task_, o);
      return;
    }
    label.snap = snap;
    emit(label, scratch_);
  };
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    try_snap(core::Snap::action(core::ActionId(static_cast<std::int32_t>(a))));
  }
  for (std::size_t d = 0; d < task_.durative_actions.size(); ++d) {
    duration_candidates(task_.durative_actions[d], s, durations_);
    for (double duration : durations_) {
      try_snap(core::Snap::start(core::DurativeId(static_cast<std::int32_t>(d)), duration));
    }
  }
  // Time passes to the next tick. Ticks are counted, not accumulated, so a
  // long plan does not drift.
  double until = static_cast<double>(tick_of(s.time) + 1) * dt_;
  if (until > horizon_ + 1e-9) {
    prunes.count_horizon();
    return;
  }
  scratch_ = s;
  core::Outcome o = sim_.advance(scratch_, until);
  if (!o.ok()) {
    prunes.count(task_, o);
    return;
  }
  Label wait;
  wait.kind = Label::Kind::WAIT;
  emit(wait, scratch_);
}

}  // namespace pddl::planner
