#include "planner/analysis/kinematics/kinematic_chain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/effect_blocks.h"

namespace pddl::planner {

namespace {

using core::AtomId;
using core::Condition;
using core::NumVarId;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Does a top-level comparison of `pre` give v <= c (or v = c) with c <= 0?
bool needs_rest(const Condition* pre, NumVarId v, std::size_t n) {
  if (!pre) return false;
  for (const core::Comparison* cmp : top_level_comparisons(*pre)) {
    if (cmp->op == core::CmpOp::EQ) {
      double k = 0, c = 0;
      if (affine_in(*cmp, v.value(), n, k, c) && -c / k <= 0.0) return true;
      continue;
    }
    auto b = bound_on(*cmp, v.value(), n);
    if (b && !b->lower && b->root <= 0.0) return true;
  }
  return false;
}

bool unconditional(const core::EffectSet& e) { return e.condition.kind == Condition::Kind::TRUE; }

// `lhs >= rhs` (or `rhs <= lhs`) between two single fluents: fills them.
bool fluent_at_least(const core::Comparison& cmp, NumVarId& big, NumVarId& small) {
  const auto l = single_fluent(cmp.lhs), r = single_fluent(cmp.rhs);
  if (!l || !r) return false;
  if (cmp.op == core::CmpOp::GE || cmp.op == core::CmpOp::GT) {
    big = *l, small = *r;
    return true;
  }
  if (cmp.op == core::CmpOp::LE || cmp.op == core::CmpOp::LT) {
    big = *r, small = *l;
    return true;
  }
  return false;
}

// Step 3: the token's adders. Fills tick, clock, period on success.
bool token_is_periodic(const core::Task& task, AtomId token, const std::vector<Block>& blocks,
                       const std::vector<double>& clock_rate, KinematicChain& out) {
  int adders = 0;
  for (const Block& b : blocks) {
    if (!contains(b.effect->adds, token)) continue;
    if (b.timed || b.action || !b.pre) return false;
    ++adders;
    bool found = false;
    for (const core::Comparison* cmp : top_level_comparisons(*b.pre)) {
      NumVarId big, small;
      if (!fluent_at_least(*cmp, big, small)) continue;
      const double r = clock_rate[big.index()];
      if (std::isnan(r) || r <= 0) continue;
      const core::NumericEffect* inc = effect_on(*b.effect, small);
      if (!inc || inc->op != core::AssignOp::INCREASE || !inc->value.is_constant()) continue;
      if (!(inc->value.code[0].value > 0)) continue;
      out.tick = small, out.clock = big, out.clock_rate = r, out.period = inc->value.code[0].value;
      found = true;
    }
    if (!found) return false;
  }
  // One adder (at most one token per instant), and the tick changes only there.
  if (adders != 1) return false;
  for (const Block& b : blocks) {
    if (effect_on(*b.effect, out.tick) && !contains(b.effect->adds, token)) return false;
  }
  for (const auto& p : task.processes) {
    const core::NumExpr* r = nullptr;
    if (!rate_of(p, out.tick, r) || r) return false;
  }
  return !durative_changes(task, out.tick);
}

}  // namespace

namespace {

// The chain as it is being read off, step by step (header comment).
struct ChainReader {
  ChainReader(const core::Task& t, const AtomGroup* m, const std::vector<Interval>& b, const std::vector<double>& c)
      : task(t), modes(m), box(b), clock_rate(c) {}
  const core::Task& task;
  const AtomGroup* modes;
  const std::vector<Interval>& box;
  const std::vector<double>& clock_rate;
  std::size_t n = task.numvar_names.size();
  std::vector<Block> blocks = all_blocks(task);
  KinematicChain out;
  std::vector<AtomId> jerk_modes;  // modes that the lowering processes require
  std::vector<const Block*> gated;  // blocks with token-gated commands
  bool exclusive = modes != nullptr;
  bool jerk_exact = true;

  // The one fluent every process that changes `y` changes it at (y' = f).
  std::optional<NumVarId> sole_rate_fluent(NumVarId y) const {
    std::optional<NumVarId> f;
    for (const auto& p : task.processes) {
      const core::NumExpr* r = nullptr;
      if (!rate_of(p, y, r)) return std::nullopt;
      if (!r) continue;
      const auto g = single_fluent(*r);
      if (!g || (f && *f != *g)) return std::nullopt;
      f = *g;
    }
    return f;
  }

  // Step 1: x' = v in every process that moves x; v only stops.
  bool speed(NumVarId x) {
    const std::optional<NumVarId> v = sole_rate_fluent(x);
    if (!v || durative_changes(task, x) || durative_changes(task, *v)) return false;
    out.speed = *v;
    out.v_max = box[v->index()].hi;
    if (!std::isfinite(out.v_max) || out.v_max <= 0) return false;
    for (const Block& b : blocks) {
      if (effect_on(*b.effect, x)) return false;
      const core::NumericEffect* e = effect_on(*b.effect, *v);
      if (!e) continue;
      if (b.timed || !is_constant_assign(*e) || e->value.code[0].value > 0) return false;
      if (!needs_rest(b.pre, *v, n)) out.instant_stop = true;
      if (e->value.code[0].value != 0.0) out.stops_at_zero = false;
    }
    return true;
  }

  // Step 2: v' = a, bounded, and processes only lower a (the jerk).
  bool acceleration() {
    const std::optional<NumVarId> a = sole_rate_fluent(out.speed);
    if (!a || durative_changes(task, *a)) return false;
    out.accel = *a;
    out.a_lo = box[a->index()].lo;
    out.a_hi = box[a->index()].hi;
    if (!std::isfinite(out.a_lo) || !std::isfinite(out.a_hi)) return false;
    IntervalScratch scratch;
    IntervalContext ctx{box, Interval::everything(), Interval::everything(), &task.externals};
    for (const auto& p : task.processes) {
      const core::NumExpr* r = nullptr;
      if (!rate_of(p, *a, r)) return false;
      if (!r) continue;
      Interval rate = evaluate_interval(*r, ctx, scratch);
      if (!(rate.hi <= 0.0) || !std::isfinite(rate.lo)) return false;  // processes only lower a
      if (out.jerk > 0 && out.jerk != -rate.lo) jerk_exact = false;
      if (rate.lo != rate.hi) jerk_exact = false;
      out.jerk = std::max(out.jerk, -rate.lo);
      std::optional<AtomId> m;
      if (modes)
        for (AtomId at : required_atoms(p.precondition))
          if (contains(*modes, at)) m = at;
      if (m) jerk_modes.push_back(*m);
      else exclusive = false;
    }
    return true;
  }

  // Step 2, commands: constant steps of a that need and consume one token
  // atom; step 3: the token comes periodically. Ungated directions become
  // unlimited.
  bool commands() {
    std::optional<AtomId> token;
    for (const Block& b : blocks) {
      const core::NumericEffect* e = effect_on(*b.effect, out.accel);
      if (!e) continue;
      if (b.timed) return false;
      const bool constant = e->value.is_constant();
      const double c = constant ? e->value.code[0].value : kInf;
      if (e->op == core::AssignOp::ASSIGN && constant) {
        if (c > 0) out.step_up = kInf;  // a jump up that no token limits
        continue;
      }
      const bool up = e->op == core::AssignOp::INCREASE, down = e->op == core::AssignOp::DECREASE;
      if (!constant || !(up || down) || !(c > 0)) {
        out.step_up = out.step_down = kInf;
        continue;
      }
      std::optional<AtomId> t;
      if (b.action)
        for (AtomId at : required_atoms(*b.pre))
          if (contains(b.effect->dels, at) && !(modes && contains(*modes, at))) t = at;
      if (!t || (token && *token != *t)) {
        (up ? out.step_up : out.step_down) = kInf;
        continue;
      }
      token = t;
      gated.push_back(&b);
      double& step = up ? out.step_up : out.step_down;
      step = std::max(step, c);
    }
    if (token && token_is_periodic(task, *token, blocks, clock_rate, out)) {
      out.token = *token;
      out.has_token = true;
    } else if (token) {
      out.step_up = std::isfinite(out.step_up) && out.step_up > 0 ? kInf : out.step_up;
      out.step_down = std::isfinite(out.step_down) && out.step_down > 0 ? kInf : out.step_down;
    }
    return true;
  }

  // Jerk and commands never shape one deceleration together: no command
  // applies in a mode where a process lowers a, and entering or leaving such
  // a mode sets a := 0, so every stretch with a < 0 lies in one kind of mode.
  void exclusivity() {
    const NumVarId a = out.accel, v = out.speed;
    for (AtomId m : jerk_modes) {
      if (!exclusive) break;
      for (const Block* g : gated)
        if (could_hold_in_mode(*g->pre, *modes, m)) exclusive = false;
      for (const Block& b : blocks) {
        bool enters = contains(b.effect->adds, m);
        bool leaves = b.pre && could_hold_in_mode(*b.pre, *modes, m) &&
                      (contains(b.effect->dels, m) ||
                       std::any_of(b.effect->adds.begin(), b.effect->adds.end(),
                                   [&](AtomId at) { return at != m && contains(*modes, at); }));
        if (!enters && !leaves) continue;
        const core::NumericEffect* e = effect_on(*b.effect, a);
        if (!e || !is_constant_assign(*e) || e->value.code[0].value != 0.0) exclusive = false;
      }
      // In the mode, nothing else touches a before the rover is at rest.
      for (const Block& b : blocks) {
        if (!effect_on(*b.effect, a) || !b.pre || !could_hold_in_mode(*b.pre, *modes, m)) continue;
        if (!needs_rest(b.pre, v, n)) jerk_exact = false;
      }
    }
    out.exclusive = exclusive && !jerk_modes.empty();
    // The lattice needs a to change only by commands while moving outside the
    // braking modes: an assignment must need rest or switch into such a mode.
    for (const Block& b : blocks) {
      const core::NumericEffect* e = effect_on(*b.effect, a);
      if (!e || e->op != core::AssignOp::ASSIGN) continue;
      const bool to_braking = std::any_of(jerk_modes.begin(), jerk_modes.end(),
                                          [&](AtomId m) { return contains(b.effect->adds, m); });
      if (!needs_rest(b.pre, v, n) && !to_braking) out.lattice_safe = false;
    }
    out.jerk_exact = out.exclusive && jerk_exact;
    out.jerk_modes = jerk_modes;
  }

  // Step 4: the seams are at rest: the achiever needs v <= 0, and with a
  // landmark every entry into its dwell mode needs rest and sets a <= 0,
  // and nothing in that mode raises v or a.
  bool seams_at_rest(std::size_t action, const DwellLandmark* landmark) {
    const NumVarId a = out.accel, v = out.speed;
    if (!needs_rest(&task.actions[action].precondition, v, n)) return false;
    if (!landmark) return true;
    if (!modes) return false;
    const AtomId m2 = landmark->dwell_mode;
    for (const Block& b : blocks) {
      if (!contains(b.effect->adds, m2)) continue;
      if (!unconditional(*b.effect) || !needs_rest(b.pre, v, n)) return false;
      const core::NumericEffect* e = effect_on(*b.effect, a);
      if (!e || !is_constant_assign(*e) || e->value.code[0].value > 0) return false;
      if (e->value.code[0].value != 0.0) out.lattice_safe = false;  // stretches would not start at a = 0
    }
    for (const auto& p : task.processes) {
      const core::NumExpr* r = nullptr;
      rate_of(p, v, r);
      if (r && could_hold_in_mode(p.precondition, *modes, m2)) return false;
    }
    for (const Block& b : blocks) {
      const core::NumericEffect* e = effect_on(*b.effect, a);
      if (!e || (e->op == core::AssignOp::ASSIGN && e->value.is_constant() && e->value.code[0].value <= 0) ||
          e->op == core::AssignOp::DECREASE)
        continue;
      if (!b.pre || could_hold_in_mode(*b.pre, *modes, m2)) return false;
    }
    return true;
  }
};

}  // namespace

std::optional<KinematicChain> find_kinematic_chain(const core::Task& task, NumVarId x, std::size_t action,
                                                   const DwellLandmark* landmark, const AtomGroup* modes,
                                                   const std::vector<Interval>& constraint_box,
                                                   const std::vector<double>& clock_rate) {
  ChainReader r(task, modes, constraint_box, clock_rate);
  if (!r.speed(x) || !r.acceleration() || !r.commands()) return std::nullopt;
  r.exclusivity();
  if (!r.seams_at_rest(action, landmark)) return std::nullopt;
  return r.out;
}

}  // namespace pddl::planner
