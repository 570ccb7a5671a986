// Near-ties: a crossing, or a step's condition, within tol::kNearTie of an
// instant where something is scheduled [EventAtStep] [ConditionAtStep]. A
// crossing exactly at an instant is located up to the crossing tolerance
// late, and rounding moves trajectories by ulps; these rules say what such
// a near-tie means, so that a verdict does not rest on the last bits.
#include <algorithm>
#include <cmath>

#include "core/sim/sim_impl.h"

namespace pddl::core {

namespace {

Outcome integration_failure(Outcome o, IntegrationStatus st) {
  o.integration = st;
  return o;
}

void comparisons_of(const Condition& c, std::vector<const Comparison*>& out) {
  if (c.kind == Condition::Kind::COMPARE) out.push_back(&c.comparison);
  for (const Condition& k : c.kids) comparisons_of(k, out);
}

}  // namespace

// [EventAtStep] At the end of the stretch (a step's time, an end snap, a
// timed effect) with nothing found: an event whose precondition becomes true
// within near_tie after it is taken to be at the stop. Numerically such a
// crossing cannot be told from one at the stop or just before it: a crossing
// is located up to the crossing tolerance late, and rounding moves it by
// ulps. On return x holds the values at the stop, or at the crossing when
// one was found (end_stretch keeps the time of the stop).
Outcome Simulator::Impl::look_past_stop(double t_end, double& crossing, bool& found) {
  if (options.near_tie <= 0.0 || !options.locate_crossings || task.events.empty()) return {};
  const double b = t_end + options.near_tie;
  if (IntegrationStatus st = state_at(b); st != IntegrationStatus::OK) {
    return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, b), st);
  }
  const int w = first_change(x, b);
  if (w < 0 || watches[static_cast<std::size_t>(w)].kind != Watch::Kind::EVENT) {
    x.assign(x_prev.begin(), x_prev.end());  // the values at t_end
    return {};
  }
  crossing = b;
  crossing_watch = w;
  found = true;
  if (IntegrationStatus st = locate(t_end, b, w, crossing); st != IntegrationStatus::OK) {
    return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, b), st);
  }
  return {};
}

// Is every comparison of the watched condition linear in time near the stop
// (a clock, a constant rate)? Second differences of lhs - rhs over two short
// steps back from t_end; leaves x at an unspecified probe.
bool Simulator::Impl::linear_near(const Watch& w, double t0, double t_end) {
  const double h = std::min(1e-3, 0.25 * (t_end - t0));
  if (!(h > 1e-9)) return true;
  std::vector<const Comparison*> cmps;
  comparisons_of(*w.condition, cmps);
  double g[3][8];
  const std::size_t n = std::min<std::size_t>(cmps.size(), 8);
  for (int k = 0; k < 3; ++k) {
    const double t = t_end - k * h;
    if (state_at(t) != IntegrationStatus::OK) return true;
    const EvalContext ctx{x, t, w.duration, &task.externals};
    for (std::size_t i = 0; i < n; ++i) g[k][i] = evaluate(cmps[i]->lhs, ctx) - evaluate(cmps[i]->rhs, ctx);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double second = g[0][i] - 2 * g[1][i] + g[2][i];
    const double scale = std::max({1.0, std::fabs(g[0][i]), std::fabs(g[1][i]), std::fabs(g[2][i])});
    if (!(std::fabs(second) <= 1e-12 * scale)) return false;
  }
  return true;
}

namespace {

// True if some comparison of `c` has its two sides exactly equal: the
// boundary is reached at this very instant.
bool at_boundary(const Condition& c, const EvalContext& ctx) {
  if (c.kind == Condition::Kind::COMPARE) return evaluate(c.comparison.lhs, ctx) == evaluate(c.comparison.rhs, ctx);
  for (const Condition& k : c.kids) {
    if (at_boundary(k, ctx)) return true;
  }
  return false;
}

}  // namespace

// [EventAtStep] Does the event found at the stop tc == t_end, or just past
// it, fire before what is scheduled there? On a linear trajectory (a clock)
// the arithmetic is exact and decides: the condition already holds at the
// stop with its boundary passed, so the crossing came before the stop (yes);
// both sides are equal there, an exact tie, an event of that instant after
// its steps [OrderingVal] (no); it holds only past the stop (no). On any
// other trajectory rounding decides which side of the stop the crossing
// lands on, so the event is due at the stop, before its steps.
bool Simulator::Impl::due_before_stop(const State& s, double t0, double tc, double t_end) {
  if (options.near_tie <= 0.0 || crossing_watch < 0) return false;
  const Watch& w = watches[static_cast<std::size_t>(crossing_watch)];
  if (w.kind != Watch::Kind::EVENT) return false;
  if (!linear_near(w, t0, t_end)) return true;
  return tc <= t_end && !at_boundary(*w.condition, context(s, w.duration));
}


namespace {

// Does comparison `k` hold at t, at t + tau, or at t - tau (linear
// extrapolation back), or do its two sides meet in between (for `=`)?
bool compare_near(const Comparison& k, const EvalContext& now, const EvalContext& later, double slack) {
  const double g0 = evaluate(k.lhs, now) - evaluate(k.rhs, now);
  const double g1 = evaluate(k.lhs, later) - evaluate(k.rhs, later);
  const double gm = 2 * g0 - g1;
  for (double g : {g0, g1, gm}) {
    if (compare_with_slack(g, k.op, 0.0, slack)) return true;
  }
  return k.op == CmpOp::EQ && ((gm <= 0 && g0 >= 0) || (gm >= 0 && g0 <= 0) || (g0 <= 0 && g1 >= 0) ||
                               (g0 >= 0 && g1 <= 0));
}

bool holds_near(const Condition& c, const std::vector<bool>& atoms, const EvalContext& now,
                const EvalContext& later, double slack) {
  switch (c.kind) {
    case Condition::Kind::TRUE: return true;
    case Condition::Kind::FALSE: return false;
    case Condition::Kind::ATOM: return atoms[c.atom.index()];
    case Condition::Kind::NOT_ATOM: return !atoms[c.atom.index()];
    case Condition::Kind::COMPARE: return compare_near(c.comparison, now, later, slack);
    case Condition::Kind::AND:
      return std::all_of(c.kids.begin(), c.kids.end(),
                         [&](const Condition& k) { return holds_near(k, atoms, now, later, slack); });
    case Condition::Kind::OR:
      return std::any_of(c.kids.begin(), c.kids.end(),
                         [&](const Condition& k) { return holds_near(k, atoms, now, later, slack); });
  }
  return false;
}

}  // namespace

// [ConditionAtStep] The condition of a step (an action, a start, an end)
// that fails at its time holds there if each comparison in it holds within
// near_tie of that time, or its two sides meet within it: `(= (v) 0)` where
// v passes through 0 at the step's time, computed a few ulps off. Only on
// the failure path of a happening: applicable() stays exact.
Outcome Simulator::Impl::check_at_step(State& s, const Part& p) {
  Outcome o = check_part(s, p);
  if (o.ok() || o.violation != Violation::PRECONDITION || !o.has_comparison || p.pre == nullptr ||
      options.near_tie <= 0.0) {
    return o;
  }
  TraceSink* const saved = trace;
  trace = nullptr;  // building the flow here is no happening
  build_flow(s);
  trace = saved;
  if (flow.terms.empty()) return o;  // nothing changes: the comparison is exact
  const double later_t = s.time + options.near_tie;
  if (integrator->begin(flow, s.values, s.time) != IntegrationStatus::OK || state_at(later_t) != IntegrationStatus::OK) {
    return o;
  }
  const EvalContext now = context(s, p.duration);
  const EvalContext later{x, later_t, p.duration, &task.externals};
  return holds_near(*p.pre, s.atoms, now, later, options.slack) ? Outcome{} : o;
}

}  // namespace pddl::core
