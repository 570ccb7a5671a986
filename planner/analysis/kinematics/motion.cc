#include "planner/analysis/kinematics/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/analysis/affine.h"
#include "planner/analysis/effect_blocks.h"

namespace pddl::planner {

namespace {

using core::Condition;
using core::NumVarId;
using core::Op;

constexpr double kInf = std::numeric_limits<double>::infinity();

// e == k * v for one fluent v and a constant k.
std::optional<std::pair<NumVarId, double>> scaled_fluent(const core::NumExpr& e) {
  if (auto v = single_fluent(e)) return std::pair{*v, 1.0};
  const auto& c = e.code;
  if (c.size() != 3 || c[2].op != Op::MUL) return std::nullopt;
  if (c[0].op == Op::CONST && c[1].op == Op::VAR) return std::pair{NumVarId(c[1].index), c[0].value};
  if (c[0].op == Op::VAR && c[1].op == Op::CONST) return std::pair{NumVarId(c[0].index), c[1].value};
  return std::nullopt;
}

// The cap a condition puts on y from the side `upper`: y < U / y <= U
// (upper) or y > L / y >= L; strict tells which. nullopt: none.
std::optional<std::pair<double, bool>> cap(const Condition* pre, NumVarId y, std::size_t n, bool upper) {
  if (!pre) return std::nullopt;
  std::optional<std::pair<double, bool>> best;
  for (const core::Comparison* cmp : top_level_comparisons(*pre)) {
    double k = 0.0, c = 0.0;
    if (!affine_in(*cmp, y.value(), n, k, c)) continue;
    // k y + c op 0  <=>  y op' -c / k
    core::CmpOp op = cmp->op;
    if (k < 0) {
      switch (op) {
        case core::CmpOp::LT: op = core::CmpOp::GT; break;
        case core::CmpOp::LE: op = core::CmpOp::GE; break;
        case core::CmpOp::GT: op = core::CmpOp::LT; break;
        case core::CmpOp::GE: op = core::CmpOp::LE; break;
        default: break;
      }
    }
    const double root = -c / k;
    const bool is_upper = op == core::CmpOp::LT || op == core::CmpOp::LE;
    const bool is_lower = op == core::CmpOp::GT || op == core::CmpOp::GE;
    if ((upper && !is_upper) || (!upper && !is_lower)) continue;
    const bool strict = op == core::CmpOp::LT || op == core::CmpOp::GT;
    if (!best || (upper ? root < best->first : root > best->first)) best = std::pair{root, strict};
  }
  return best;
}

bool on_lattice(double v, double step) { return std::fabs(v / step - std::round(v / step)) < 1e-9; }

// Bounds of a fluent changed only discretely (see the header).
Interval discrete_bounds(const core::Task& task, const std::vector<Block>& blocks, NumVarId y) {
  const std::size_t n = task.numvar_names.size();
  const double y0 = task.initial_values[y.index()];
  if (std::isnan(y0)) return Interval::everything();
  double step = 0.0;
  bool lattice = true;
  std::vector<std::pair<const Block*, const core::NumericEffect*>> changes;
  for (const Block& b : blocks) {
    const core::NumericEffect* e = effect_on(*b.effect, y);
    if (!e) continue;
    if (!e->value.is_constant()) return Interval::everything();
    const double c = e->value.code[0].value;
    if (e->op == core::AssignOp::INCREASE || e->op == core::AssignOp::DECREASE) {
      if (step == 0.0) step = std::fabs(c);
      lattice = lattice && c != 0.0 && std::fabs(std::fabs(c) - step) < 1e-12;
    } else if (e->op != core::AssignOp::ASSIGN) {
      return Interval::everything();
    }
    changes.emplace_back(&b, e);
  }
  lattice = lattice && step > 0.0 && on_lattice(y0, step);
  for (const auto& [b, e] : changes)
    if (e->op == core::AssignOp::ASSIGN) lattice = lattice && on_lattice(e->value.code[0].value, step);
  Interval out = Interval::point(y0);
  for (const auto& [b, e] : changes) {
    const double c = e->value.code[0].value;
    if (e->op == core::AssignOp::ASSIGN) {
      out = hull(out, Interval::point(c));
      continue;
    }
    const bool up = (e->op == core::AssignOp::INCREASE) == (c > 0);
    const auto guard = cap(b->pre, y, n, up);
    if (!guard) return up ? Interval{out.lo, kInf} : Interval{-kInf, out.hi};  // no cap this way
    double before = guard->first;  // the most y can be when the step applies
    if (lattice && guard->second && on_lattice(before, step)) before += up ? -step : step;
    const double after = before + (up ? std::fabs(c) : -std::fabs(c));
    out = hull(out, Interval::point(after));
  }
  return out;
}

// Bounds of a fluent changed only continuously (see the header).
Interval continuous_bounds(const core::Task& task, const std::vector<Interval>& box, NumVarId y) {
  const std::size_t n = task.numvar_names.size();
  const double y0 = task.initial_values[y.index()];
  if (std::isnan(y0)) return Interval::everything();
  IntervalScratch scratch;
  IntervalContext ctx{box, Interval::everything(), Interval::everything(), &task.externals};
  bool rises = false, falls = false, guarded = true;
  std::optional<double> floor, ceiling;
  auto note = [&](const core::NumExpr& rate, const Condition* guard_cond) {
    const Interval r = evaluate_interval(rate, ctx, scratch);
    rises = rises || r.hi > 0;
    falls = falls || r.lo < 0;
    const auto lo = cap(guard_cond, y, n, false), hi = cap(guard_cond, y, n, true);
    if (r.lo < 0) {
      if (lo) floor = floor ? std::min(*floor, lo->first) : lo->first;
      else guarded = false;
    }
    if (r.hi > 0) {
      if (hi) ceiling = ceiling ? std::max(*ceiling, hi->first) : hi->first;
      else guarded = false;
    }
  };
  for (const auto& p : task.processes)
    for (const auto& r : p.rates)
      if (r.var == y) note(r.rate, &p.precondition);
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == y) note(r.rate, &d.over_all);
  Interval out = Interval::everything();
  if (!rises) out.hi = y0;
  if (!falls) out.lo = y0;
  if (guarded && floor) out.lo = std::max(out.lo, std::min(*floor, y0));
  if (guarded && ceiling) out.hi = std::min(out.hi, std::max(*ceiling, y0));
  return out;
}

}  // namespace

std::vector<Interval> derived_bounds(const core::Task& task, const TaskBounds& bounds) {
  std::vector<Interval> box = bounds.box;
  const std::vector<Block> blocks = all_blocks(task);
  std::vector<bool> continuous(task.numvar_names.size(), false), discrete(task.numvar_names.size(), false);
  for (const auto& p : task.processes)
    for (const auto& r : p.rates) continuous[r.var.index()] = true;
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous) continuous[r.var.index()] = true;
  for (const Block& b : blocks)
    for (const auto& e : b.effect->numeric) discrete[e.var.index()] = true;
  // Discrete ones first: continuous rates (the lander's thrust) may read them.
  for (std::size_t y = 0; y < box.size(); ++y) {
    if (discrete[y] && !continuous[y]) box[y] = intersect(box[y], discrete_bounds(task, blocks, NumVarId(static_cast<std::int32_t>(y))));
  }
  for (std::size_t y = 0; y < box.size(); ++y) {
    if (continuous[y] && !discrete[y]) box[y] = intersect(box[y], continuous_bounds(task, box, NumVarId(static_cast<std::int32_t>(y))));
  }
  return box;
}

namespace {

// Bands on x and v in the top-level comparisons of `c`.
MotionTarget bands(const Condition& c, NumVarId x, NumVarId v, std::size_t n) {
  MotionTarget t{Interval::everything(), Interval::everything(), 0};
  for (const core::Comparison* cmp : top_level_comparisons(c)) {
    for (auto [var, band] : {std::pair{x, &t.x}, std::pair{v, &t.v}}) {
      if (auto b = bound_on(*cmp, var.value(), n)) {
        if (b->lower) band->lo = std::max(band->lo, b->root);
        else band->hi = std::min(band->hi, b->root);
      }
    }
  }
  return t;
}

bool in_one_group(const std::vector<AtomGroup>& groups, core::AtomId a, core::AtomId b) {
  for (const AtomGroup& g : groups)
    if (contains(g, a) && contains(g, b)) return true;
  return false;
}

// Step 1: x' = k v from every rate on x; nothing discrete changes x.
bool position(const core::Task& task, const std::vector<Block>& blocks, NumVarId x, Motion& m) {
  std::optional<std::pair<NumVarId, double>> rate;
  auto take = [&](const core::NumExpr& e) {
    const auto s = scaled_fluent(e);
    if (!s || s->second <= 0 || s->first == x || (rate && *rate != *s)) return false;
    rate = s;
    return true;
  };
  for (const auto& p : task.processes)
    for (const auto& r : p.rates)
      if (r.var == x && !take(r.rate)) return false;
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == x && !take(r.rate)) return false;
  if (!rate) return false;
  for (const Block& b : blocks)
    if (effect_on(*b.effect, x)) return false;
  m.x = x;
  m.v = rate->first;
  m.k = rate->second;
  return true;
}

// Step 2: the acceleration bounds, and the jumps of v.
bool acceleration(const core::Task& task, const std::vector<Block>& blocks, const std::vector<Interval>& box,
                  Motion& m) {
  IntervalScratch scratch;
  IntervalContext ctx{box, Interval::everything(), Interval::everything(), &task.externals};
  Interval a = Interval::point(0.0);
  auto add = [&](const core::NumExpr& e, bool always) {
    Interval r = evaluate_interval(e, ctx, scratch);
    if (!always) r = hull(r, Interval::point(0.0));
    a = {a.lo + r.lo, a.hi + r.hi};
  };
  for (const auto& p : task.processes)
    for (const auto& r : p.rates)
      if (r.var == m.v) add(r.rate, p.precondition.kind == Condition::Kind::TRUE);
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == m.v) add(r.rate, false);
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) return false;
  m.a_lo = a.lo;
  m.a_hi = a.hi;
  const std::size_t n = task.numvar_names.size();
  for (const Block& b : blocks) {
    const core::NumericEffect* e = effect_on(*b.effect, m.v);
    if (!e) continue;
    if (b.timed || !is_constant_assign(*e) || !b.pre) return false;
    const MotionTarget from = bands(*b.pre, m.x, m.v, n);
    if (!std::isfinite(from.v.lo) && !std::isfinite(from.v.hi)) return false;  // a jump from anywhere
    m.jumps.push_back({from.v, e->value.code[0].value});
  }
  return true;
}

// The achievers of goal atom g: actions that add it, and ends of durative
// actions that add it; nullopt when anything else adds it (no band then).
struct Achiever {
  const Condition* condition;
  const core::Action* action = nullptr;
  const core::DurativeAction* durative = nullptr;
};

std::optional<std::vector<Achiever>> achievers(const core::Task& task, core::AtomId g) {
  auto adds = [&](const std::vector<core::EffectSet>& sets) {
    return std::any_of(sets.begin(), sets.end(), [&](const core::EffectSet& es) { return contains(es.adds, g); });
  };
  std::vector<Achiever> out;
  for (const auto& e : task.events)
    if (adds(e.effects)) return std::nullopt;
  for (const auto& t : task.timed_effects)
    if (contains(t.effect.adds, g)) return std::nullopt;
  for (const auto& d : task.durative_actions) {
    if (adds(d.start_effects)) return std::nullopt;
    if (adds(d.end_effects)) out.push_back({&d.at_end, nullptr, &d});
  }
  for (const auto& a : task.actions)
    if (adds(a.effects)) out.push_back({&a.precondition, &a, nullptr});
  return out;
}

// Does x stay where it is once `a` has achieved goal atom g (step 3 (b))?
bool frozen_after(const core::Task& task, const Motion& m, const Achiever& a, core::AtomId g,
                  const std::vector<AtomGroup>& groups) {
  if (a.durative) {
    // x's rates are a's alone, and a cannot start again while g holds.
    for (const auto& p : task.processes)
      for (const auto& r : p.rates)
        if (r.var == m.x) return false;
    for (const auto& d : task.durative_actions)
      for (const auto& r : d.continuous)
        if (r.var == m.x && &d != a.durative) return false;
    const Condition& start = a.durative->at_start;
    if (start.kind == Condition::Kind::NOT_ATOM && start.atom == g) return true;
    return std::any_of(start.kids.begin(), start.kids.end(), [&](const Condition& k) {
      return k.kind == Condition::Kind::NOT_ATOM && k.atom == g;
    }) && start.kind == Condition::Kind::AND;
  }
  // Every rate on x needs an atom R that the goal's g excludes (one
  // exactly-one group), and no durative action moves x.
  for (const auto& d : task.durative_actions)
    for (const auto& r : d.continuous)
      if (r.var == m.x) return false;
  for (const auto& p : task.processes) {
    bool moves = std::any_of(p.rates.begin(), p.rates.end(), [&](const auto& r) { return r.var == m.x; });
    if (!moves) continue;
    const std::vector<core::AtomId> needs = required_atoms(p.precondition);
    if (std::none_of(needs.begin(), needs.end(), [&](core::AtomId r) { return in_one_group(groups, r, g); })) return false;
  }
  return true;
}

void targets(const core::Task& task, const std::vector<AtomGroup>& groups, Motion& m) {
  const std::size_t n = task.numvar_names.size();
  const MotionTarget at_goal = bands(task.goal, m.x, m.v, n);
  const std::vector<core::AtomId> goals = required_atoms(task.goal);
  for (std::size_t gi = 0; gi < goals.size(); ++gi) {
    const auto found = achievers(task, goals[gi]);
    if (!found || found->empty()) continue;
    std::vector<MotionTarget> alternatives;
    bool phases_known = true;
    for (const Achiever& a : *found) {
      MotionTarget t = bands(*a.condition, m.x, m.v, n);
      t.frozen = frozen_after(task, m, a, goals[gi], groups);
      if (t.frozen) t.x = intersect(t.x, at_goal.x);
      t.goal_atom = gi;
      if (a.durative) {
        // The forced end comes at a tick plus the longest duration's
        // fraction of a step: known only for a constant bound.
        double hi = std::numeric_limits<double>::infinity();
        for (const core::DurationConstraint& c : a.durative->duration) {
          if (c.op == core::CmpOp::GE || c.op == core::CmpOp::GT || c.op == core::CmpOp::NE) continue;
          if (!c.bound.is_constant()) phases_known = false;
          else hi = std::min(hi, c.bound.code[0].value);
        }
        t.phase = std::isfinite(hi) ? hi : 0.0;  // reduced to a fraction of dt by the heuristic
      }
      alternatives.push_back(t);
    }
    if (!phases_known) continue;
    // A group helps only if every achiever bands something.
    const bool informative = std::all_of(alternatives.begin(), alternatives.end(), [](const MotionTarget& t) {
      return std::isfinite(t.x.lo) || std::isfinite(t.x.hi);
    });
    if (informative) m.targets.insert(m.targets.end(), alternatives.begin(), alternatives.end());
  }
  if (std::isfinite(at_goal.x.lo) || std::isfinite(at_goal.x.hi)) {
    MotionTarget t = at_goal;
    t.goal_atom = SIZE_MAX;
    m.targets.push_back(t);
  }
}

}  // namespace

std::vector<Motion> find_motions(const core::Task& task, const TaskBounds& bounds, const std::vector<AtomGroup>& groups) {
  const std::vector<Interval> box = derived_bounds(task, bounds);
  const std::vector<Block> blocks = all_blocks(task);
  std::vector<Motion> out;
  for (std::size_t xi = 0; xi < task.numvar_names.size(); ++xi) {
    Motion m;
    if (!position(task, blocks, NumVarId(static_cast<std::int32_t>(xi)), m)) continue;
    if (!acceleration(task, blocks, box, m)) continue;
    targets(task, groups, m);
    if (!m.targets.empty()) out.push_back(std::move(m));
  }
  return out;
}

}  // namespace pddl::planner
