#include "planner/analysis/dwell_landmark.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/effect_blocks.h"

namespace pddl::planner {

namespace {

using core::AtomId;
using core::Condition;
using core::EffectSet;
using core::NumVarId;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Step 1: is y a companion of x? Fills the smallest reset value.
bool companion(const core::Task& task, NumVarId x, NumVarId y, const std::vector<Block>& blocks,
               double& reset_value) {
  bool moves = false;
  for (const auto& p : task.processes) {
    const core::NumExpr *rx = nullptr, *ry = nullptr;
    if (!rate_of(p, x, rx) || !rate_of(p, y, ry)) return false;
    if ((rx == nullptr) != (ry == nullptr)) return false;
    if (rx && !(*rx == *ry)) return false;
    moves = moves || rx != nullptr;
  }
  if (!moves || durative_changes(task, x) || durative_changes(task, y)) return false;
  reset_value = kInf;
  for (const Block& b : blocks) {
    if (effect_on(*b.effect, x)) return false;
    if (const auto* n = effect_on(*b.effect, y)) {
      if (b.timed || !is_constant_assign(*n)) return false;
      reset_value = std::min(reset_value, n->value.code[0].value);
    }
  }
  return std::isfinite(reset_value);
}

// Step 2: the least K such that an event with precondition (m and y >= K)
// deletes m.
double cap_in_mode(const core::Task& task, NumVarId y, AtomId m) {
  double cap = kInf;
  const std::size_t n = task.numvar_names.size();
  for (const auto& ev : task.events) {
    if (!contains(required_atoms(ev.precondition), m)) continue;
    bool deletes = std::any_of(ev.effects.begin(), ev.effects.end(), [&](const EffectSet& e) {
      return e.condition.kind == Condition::Kind::TRUE && contains(e.dels, m);
    });
    if (!deletes) continue;
    for (const core::Comparison* c : top_level_comparisons(ev.precondition)) {
      auto b = bound_on(*c, y.value(), n);
      if (b && b->lower) cap = std::min(cap, b->root);
    }
  }
  return cap;
}

// Step 3 for the resets of y: fills m2, z, T, c0, r.
bool dwell_of_resets(const core::Task& task, NumVarId x, NumVarId y, const std::vector<Block>& blocks,
                     const AtomGroup& modes, DwellLandmark& out) {
  const std::size_t n = task.numvar_names.size();
  bool first = true;
  out.one_dwell_per_reset = true;
  for (const Block& b : blocks) {
    if (!effect_on(*b.effect, y)) continue;
    // The reset's owner must require a mode and a timer threshold.
    std::optional<AtomId> m2;
    for (AtomId a : required_atoms(*b.pre))
      if (contains(modes, a)) m2 = a;
    if (!m2) return false;
    std::optional<std::pair<NumVarId, double>> timer;
    for (const core::Comparison* c : top_level_comparisons(*b.pre)) {
      for (std::size_t z = 0; z < n && !timer; ++z) {
        if (static_cast<std::int32_t>(z) == y.value() || static_cast<std::int32_t>(z) == x.value()) continue;
        auto bd = bound_on(*c, static_cast<std::int32_t>(z), n);
        if (bd && bd->lower) timer = {NumVarId(static_cast<std::int32_t>(z)), bd->root};
      }
    }
    if (!timer) return false;
    if (first) {
      out.dwell_mode = *m2;
      out.timer = timer->first;
      out.threshold = timer->second;
      first = false;
    } else if (out.dwell_mode != *m2 || out.timer != timer->first) {
      return false;
    }
    out.threshold = std::min(out.threshold, timer->second);
    if (b.effect->condition.kind != Condition::Kind::TRUE || !contains(b.effect->dels, *m2))
      out.one_dwell_per_reset = false;
  }
  if (first) return false;
  const AtomId m2 = out.dwell_mode;
  const NumVarId z = out.timer;
  // The timer runs at a constant rate, only where m2 is required.
  out.rate = 0.0;
  for (const auto& p : task.processes) {
    const core::NumExpr* rz = nullptr;
    if (!rate_of(p, z, rz)) return false;
    if (!rz) continue;
    if (!rz->is_constant() || rz->code[0].value <= 0) return false;
    if (!contains(required_atoms(p.precondition), m2)) return false;
    out.rate = std::max(out.rate, rz->code[0].value);
  }
  if (!(out.rate > 0) || durative_changes(task, z)) return false;
  // Entering m2 sets the timer; nothing else changes it discretely.
  out.entry = -kInf;
  for (const Block& b : blocks) {
    const auto* nz = effect_on(*b.effect, z);
    bool adds = contains(b.effect->adds, m2);
    if (!nz && !adds) continue;
    if (b.timed || !nz || !adds || !is_constant_assign(*nz)) return false;
    out.entry = std::max(out.entry, nz->value.code[0].value);
  }
  // An initial state outside m2 must enter it through such an effect; in m2
  // now, the state's own timer counts (dwell_needed).
  if (!std::isfinite(out.entry)) return false;
  // No progress while in m2.
  for (const auto& p : task.processes) {
    const core::NumExpr* rx = nullptr;
    if (!rate_of(p, x, rx)) return false;
    if (rx && could_hold_in_mode(p.precondition, modes, m2)) return false;
  }
  return true;
}

}  // namespace

bool could_hold_in_mode(const Condition& c, const AtomGroup& group, AtomId m) {
  switch (c.kind) {
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return !contains(group, c.atom) || c.atom == m;
    case Condition::Kind::NOT_ATOM: return !contains(group, c.atom) || c.atom != m;
    case Condition::Kind::AND:
      return std::all_of(c.kids.begin(), c.kids.end(), [&](const Condition& k) { return could_hold_in_mode(k, group, m); });
    case Condition::Kind::OR:
      return std::any_of(c.kids.begin(), c.kids.end(), [&](const Condition& k) { return could_hold_in_mode(k, group, m); });
    default: return true;
  }
}

double DwellLandmark::resets_needed(const core::State& s, NumVarId x, double theta) const {
  // A located crossing may leave y a hair above K: allow for it.
  const double slack = 1e-6 * (1.0 + std::fabs(cap));
  const double gap = theta - (cap + slack) - (s.values[x.index()] - s.values[companion.index()]);
  if (!(gap > 0.0)) return 0.0;
  return std::isfinite(gain) ? std::max(1.0, std::ceil(gap / gain - 1e-9)) : 1.0;
}

double DwellLandmark::dwell_needed(const core::State& s, NumVarId x, double theta) const {
  const double resets = resets_needed(s, x, theta);
  if (resets <= 0.0) return 0.0;
  const double first = dwell_left(s);
  return one_dwell_per_reset ? first + (resets - 1.0) * per_reset() : first;
}

double DwellLandmark::dwell_left(const core::State& s) const {
  return s.atoms[dwell_mode.index()] ? std::max(0.0, (threshold - s.values[timer.index()]) / rate) : per_reset();
}

std::optional<DwellLandmark> find_dwell_landmark(const core::Task& task, NumVarId x, std::size_t action,
                                                 const AtomGroup& modes,
                                                 const std::vector<Interval>& constraint_box) {
  std::optional<AtomId> m;
  for (AtomId a : required_atoms(task.actions[action].precondition))
    if (contains(modes, a)) m = a;
  if (!m) return std::nullopt;
  const std::vector<Block> blocks = all_blocks(task);
  const std::size_t n = task.numvar_names.size();
  for (std::size_t yi = 0; yi < n; ++yi) {
    NumVarId y(static_cast<std::int32_t>(yi));
    if (y == x) continue;
    double reset_value = 0;
    if (!companion(task, x, y, blocks, reset_value)) continue;
    double cap = cap_in_mode(task, y, *m);
    if (!std::isfinite(cap)) continue;
    DwellLandmark lm;
    lm.companion = y;
    lm.cap = cap;
    double ycap = constraint_box[yi].hi;
    lm.gain = std::isfinite(ycap) ? ycap - reset_value : kInf;
    if (!(lm.gain > 0)) continue;  // resets could not help: leave it to the search
    if (!dwell_of_resets(task, x, y, blocks, modes, lm)) continue;
    return lm;
  }
  return std::nullopt;
}

}  // namespace pddl::planner
