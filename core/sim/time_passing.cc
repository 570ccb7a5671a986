// Time passing: the continuous half of the simulator. Between two discrete
// changes the active processes and running actions are fixed; the
// integrator gives x(t); the watched conditions (event preconditions,
// process preconditions, over-all invariants, global constraints) are
// checked on a grid of scan_step, and where one changes truth value the
// instant is located by bisection to crossing_tolerance and the stretch is
// split there [CrossingLocated].
#include <algorithm>
#include <cmath>

#include "core/sim/sim_impl.h"

namespace pddl::core {

namespace {
// Crossings closer together than tol::kZenoStretch, in a row, before the
// simulation is declared Zeno (a process switching on and off forever). The
// stretch is wider than the crossing tolerance: a process that switches every
// few nanoseconds is just as stuck, and would otherwise take billions of
// stretches to cross a second.
constexpr int kZenoLimit = 1000;
}  // namespace

double Simulator::Impl::next_stop(const State& s, double until) const {
  double stop = until;
  for (const RunningAction& r : s.running) {
    const double e = r.end();
    if (e > s.time + tol::kSameInstant && e < stop) stop = e;
  }
  if (s.next_timed_effect < task.timed_effects.size()) {
    const double t = task.timed_effects[s.next_timed_effect].time;
    if (t > s.time + tol::kSameInstant && t < stop) stop = t;
  }
  return stop >= until - tol::kSameInstant ? until : stop;
}

// The ODE right side: active processes [ProcessesContribute] and running
// durative actions [DurativeContinuous], summed per fluent.
void Simulator::Impl::build_flow(const State& s) {
  flow.terms.clear();
  flow.num_vars = s.values.size();
  flow.externals = &task.externals;
  active.assign(task.processes.size(), 0);
  for (std::size_t p = 0; p < task.processes.size(); ++p) {
    const Process& proc = task.processes[p];
    if (!holds(proc.precondition, s)) continue;
    active[p] = 1;
    for (const ContinuousEffect& c : proc.rates) flow.terms.push_back({c.var, &c.rate, 0.0});
  }
  for (const RunningAction& r : s.running) {
    const DurativeAction& d = task.durative_actions[r.action.index()];
    for (const ContinuousEffect& c : d.continuous) {
      flow.terms.push_back({c.var, &c.rate, r.duration});
    }
  }
  if (trace) {
    if (prev_active.size() == active.size()) {
      for (std::size_t p = 0; p < active.size(); ++p) {
        if (active[p] != prev_active[p]) {
          trace->on_happening(Subject::PROCESS, static_cast<std::int32_t>(p), s.time, s);
        }
      }
    }
    prev_active = active;
  }
}

void Simulator::Impl::build_watches(const State& s) {
  watches.clear();
  for (std::size_t e = 0; e < task.events.size(); ++e) {
    watches.push_back({Watch::Kind::EVENT, static_cast<std::int32_t>(e),
                       &task.events[e].precondition, 0.0});
  }
  for (std::size_t p = 0; p < task.processes.size(); ++p) {
    watches.push_back({Watch::Kind::PROCESS, static_cast<std::int32_t>(p),
                       &task.processes[p].precondition, 0.0});
  }
  for (const RunningAction& r : s.running) {
    if (r.end() <= s.time + tol::kInvariantEndGrace) continue;  // [OverAllEndGrace]
    watches.push_back({Watch::Kind::INVARIANT, r.action.value(),
                       &task.durative_actions[r.action.index()].over_all, r.duration});
  }
  for (std::size_t c = 0; c < task.global_constraints.size(); ++c) {
    watches.push_back({Watch::Kind::CONSTRAINT, static_cast<std::int32_t>(c),
                       &task.global_constraints[c], 0.0});
  }
}

void Simulator::Impl::statuses(const std::vector<bool>& at, std::span<const double> xs, double t,
                               std::vector<char>& out) const {
  out.resize(watches.size());
  EvalContext ctx{xs, t, 0.0, &task.externals};
  for (std::size_t i = 0; i < watches.size(); ++i) {
    ctx.duration = watches[i].duration;
    out[i] = holds_slack(*watches[i].condition, at, ctx, options.slack) ? 1 : 0;
  }
}

// Has a watched condition changed the way that matters since the start of
// the stretch? Events matter when they become true, processes either way,
// invariants and constraints when they become false.
int Simulator::Impl::first_change(std::span<const double> xs, double t) {
  const std::vector<bool>* at = base_atoms;
  if (!task.axioms.empty()) {
    atoms = *base_atoms;
    update_derived(task, atoms, EvalContext{xs, t, 0.0, &task.externals}, options.slack);
    at = &atoms;
  }
  statuses(*at, xs, t, status_now);
  for (std::size_t i = 0; i < watches.size(); ++i) {
    const bool was = status_start[i] != 0;
    const bool now = status_now[i] != 0;
    bool matters = false;
    switch (watches[i].kind) {
      case Watch::Kind::EVENT: matters = !was && now; break;
      case Watch::Kind::PROCESS: matters = was != now; break;
      case Watch::Kind::INVARIANT:
      case Watch::Kind::CONSTRAINT: matters = was && !now; break;
    }
    if (matters) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// A comparison inside c whose truth differs between two valuations: the
// one whose lhs - rhs guides the search for the crossing.
const Comparison* changed_comparison(const Condition& c, const EvalContext& a,
                                     const EvalContext& b) {
  switch (c.kind) {
    case Condition::Kind::COMPARE: {
      const Comparison& k = c.comparison;
      if (k.op == CmpOp::EQ || k.op == CmpOp::NE) return nullptr;  // no sign change to follow
      const bool ta = compare(evaluate(k.lhs, a), k.op, evaluate(k.rhs, a));
      const bool tb = compare(evaluate(k.lhs, b), k.op, evaluate(k.rhs, b));
      return ta != tb ? &k : nullptr;
    }
    case Condition::Kind::AND:
    case Condition::Kind::OR:
      for (const Condition& kid : c.kids) {
        if (const Comparison* k = changed_comparison(kid, a, b)) return k;
      }
      return nullptr;
    default: return nullptr;
  }
}

}  // namespace

// Bracketing search: the bracket [lo, hi] always has "no change yet" at lo
// and "changed" at hi (all watches are re-evaluated at every probe, so the
// answer is the first change of any of them). Probes follow regula falsi on
// lhs - rhs of the comparison that changed (Illinois variant), which finds
// a linear crossing in one or two probes, with a bisection step whenever the
// bracket fails to halve.
IntegrationStatus Simulator::Impl::locate(double lo, double hi, int watch, double& crossing) {
  const double tol_t = options.crossing_tolerance;
  const Watch& w = watches[static_cast<std::size_t>(watch)];
  const EvalContext at_lo{x_prev, lo, w.duration, &task.externals};
  const EvalContext at_hi{x, hi, w.duration, &task.externals};
  const Comparison* guide = changed_comparison(*w.condition, at_lo, at_hi);
  auto g = [&](std::span<const double> xs, double t) {
    const EvalContext ctx{xs, t, w.duration, &task.externals};
    return evaluate(guide->lhs, ctx) - evaluate(guide->rhs, ctx);
  };
  double g_lo = guide ? g(x_prev, lo) : 0.0;
  double g_hi = guide ? g(x, hi) : 0.0;
  int last_side = 0;
  bool bisect_next = guide == nullptr;
  while (hi - lo > tol_t) {
    const double width = hi - lo;
    double t = lo + 0.5 * width;
    const bool straddles = (g_lo < 0.0 && g_hi >= 0.0) || (g_lo > 0.0 && g_hi <= 0.0);
    if (!bisect_next && straddles && std::isfinite(g_lo) && std::isfinite(g_hi)) {
      t = hi - g_hi * width / (g_hi - g_lo);
    }
    // Stay strictly inside, close enough to an end for the bracket to close there.
    const double margin = std::min(0.5 * tol_t, 0.25 * width);
    t = std::clamp(t, lo + margin, hi - margin);
    if (t <= lo || t >= hi) break;  // no double between them
    ++stats.state_at_calls;
    if (IntegrationStatus st = integrator->state_at(t, x); st != IntegrationStatus::OK) return st;
    const bool changed_here = changed(x, t);
    const double g_t = guide ? g(x, t) : 0.0;
    if (changed_here) {
      hi = t;
      g_hi = g_t;
      if (last_side == 1) g_lo *= 0.5;  // Illinois: do not let one end stick
      last_side = 1;
    } else {
      lo = t;
      g_lo = g_t;
      if (last_side == -1) g_hi *= 0.5;
      last_side = -1;
    }
    bisect_next = guide == nullptr || (hi - lo) > 0.5 * width;
  }
  crossing = hi;
  return IntegrationStatus::OK;
}

void Simulator::Impl::sample(double t, std::span<const double> xs, const State& s) {
  sample_state = s;
  std::copy(xs.begin(), xs.end(), sample_state.values.begin());
  sample_state.time = t;
  trace->on_sample(t, sample_state);
}

namespace {

Outcome integration_failure(Outcome o, IntegrationStatus st) {
  o.integration = st;
  return o;
}

// Grid points at absolute multiples of the step, so that traces line up.
double next_multiple(double a, double step) { return (std::floor(a / step + 1e-9) + 1.0) * step; }

}  // namespace

IntegrationStatus Simulator::Impl::state_at(double t) {
  ++stats.state_at_calls;
  return integrator->state_at(t, x);
}

// The flow and the watched conditions of the stretch from s.time; starts
// the integrator unless nothing can change while time passes (`still`).
Outcome Simulator::Impl::begin_stretch(State& s, bool& still) {
  const double t0 = s.time;
  build_flow(s);
  build_watches(s);
  base_atoms = &s.atoms;
  statuses(s.atoms, s.values, t0, status_start);
  still = flow.terms.empty() && (!watches_read_time || watches.empty());
  x.resize(s.values.size());
  if (still) return {};
  ++stats.integration_steps;
  if (IntegrationStatus st = integrator->begin(flow, s.values, t0); st != IntegrationStatus::OK) {
    return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, t0), st);
  }
  const bool exact_kind = options.integrator == IntegratorKind::AUTO || options.integrator == IntegratorKind::EXACT;
  if (exact_kind && integrator->numeric_vars() > 0) ++stats.numeric_fallbacks;
  return {};
}

// [OverAllMonitored] An action started at t0 needs its over-all condition
// on (t0, end) only: one false at t0 must hold just after, at t0 + the
// crossing tolerance, or it is violated from the start.
Outcome Simulator::Impl::check_open_start(const State& s, double t_end, bool still) {
  const double t0 = s.time;
  for (std::size_t i = 0; i < watches.size(); ++i) {
    if (watches[i].kind != Watch::Kind::INVARIANT || status_start[i]) continue;
    const double probe = t0 + std::min(options.crossing_tolerance, t_end - t0);
    bool holds_after = false;
    if (!still) {
      if (IntegrationStatus st = state_at(probe); st != IntegrationStatus::OK) {
        return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, probe), st);
      }
      const EvalContext ctx{x, probe, watches[i].duration, &task.externals};
      holds_after = holds_slack(*watches[i].condition, s.atoms, ctx, options.slack);
    }
    if (!holds_after) {
      return explain(Violation::INVARIANT, Subject::DURATIVE_OVER_ALL, watches[i].index, s,
                     *watches[i].condition, watches[i].duration);
    }
    status_start[i] = 1;
  }
  return {};
}

// Scans the stretch [s.time, t_end] on the scan grid for the first change of
// a watched condition and locates it [CrossingLocated]. On return x holds
// the values at `crossing` (t_end when `found` is false).
Outcome Simulator::Impl::scan_stretch(const State& s, double t_end, double& crossing, bool& found) {
  const bool sampling = trace && options.trace_step > 0.0;
  double a = s.time;
  x_prev.assign(s.values.begin(), s.values.end());
  found = false;
  crossing = t_end;
  crossing_watch = -1;
  while (a < t_end) {
    double b = t_end;
    if (!watches.empty() && options.scan_step > 0.0) b = std::min(b, next_multiple(a, options.scan_step));
    double sample_at = t_end;
    if (sampling) sample_at = next_multiple(a, options.trace_step);
    b = std::min(b, sample_at);
    if (t_end - b <= tol::kSameInstant) b = t_end;  // no slivers from grid rounding
    if (IntegrationStatus st = state_at(b); st != IntegrationStatus::OK) {
      return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, b), st);
    }
    if (const int w = watches.empty() ? -1 : first_change(x, b); w >= 0) {
      crossing = b;
      crossing_watch = w;
      if (options.locate_crossings) {
        if (IntegrationStatus st = locate(a, b, w, crossing); st != IntegrationStatus::OK) {
          return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, b), st);
        }
      }
      found = true;
      break;
    }
    if (sampling && b == sample_at && b < t_end) sample(b, x, s);
    a = b;
    x_prev.assign(x.begin(), x.end());
  }
  if (!found) {
    if (Outcome o = look_past_stop(t_end, crossing, found); !o.ok()) return o;
  }
  if (found) {  // the bisection left x at its last probe
    if (IntegrationStatus st = state_at(crossing); st != IntegrationStatus::OK) {
      return integration_failure(failure(Violation::INTEGRATION, Subject::NONE, -1, crossing), st);
    }
  }
  return {};
}

// Moves s to the crossing tc found in [t0, t_end] (or to t_end), and there
// checks the state and fires the cascade; counts stretches that are too short
// to be anything but a process switching itself on and off [ZENO]. A crossing
// found just past t_end counts at t_end [EventAtStep].
Outcome Simulator::Impl::end_stretch(State& s, double t0, double tc, bool found, double t_end, int& zeno) {
  for (std::size_t v = 0; v < x.size(); ++v) s.values[v] = x[v] == 0.0 ? 0.0 : x[v];
  set_time(s, std::min(tc, t_end));
  update_derived(task, s.atoms, context(s), options.slack);
  if (!found) return {};
  ++stats.crossings_located;
  zeno = tc - t0 <= std::max(options.crossing_tolerance, tol::kZenoStretch) ? zeno + 1 : 0;
  if (zeno > kZenoLimit) return failure(Violation::ZENO, Subject::NONE, -1, tc);
  if (Outcome o = check_state(s); !o.ok()) return o;
  // A crossing at the end of the stretch is left to the caller's settle(),
  // which orders it against the snaps due there per the ordering mode,
  // unless it is due before them.
  if (tc >= t_end && !due_before_stop(s, t0, tc, t_end)) return {};
  if (Outcome o = cascade(s); !o.ok()) return o;
  return check_state(s);
}

// Time passes to t_end with no scheduled snap on the way: stretch by
// stretch, each ending at the next located crossing, where the flow is
// rebuilt (processes switch exactly there).
Outcome Simulator::Impl::pass_time(State& s, double t_end) {
  int zeno = 0;
  while (s.time < t_end) {
    const double t0 = s.time;
    bool still = false;
    if (Outcome o = begin_stretch(s, still); !o.ok()) return o;
    if (Outcome o = check_open_start(s, t_end, still); !o.ok()) return o;
    if (still) {
      set_time(s, t_end);  // nothing can change while time passes
      return {};
    }
    double tc = t_end;
    bool found = false;
    if (Outcome o = scan_stretch(s, t_end, tc, found); !o.ok()) return o;
    if (Outcome o = end_stretch(s, t0, tc, found, t_end, zeno); !o.ok()) return o;
  }
  return {};
}

Outcome Simulator::Impl::advance(State& s, double until) {
  if (!(until >= s.time - tol::kSameInstant)) {
    return failure(Violation::BAD_REQUEST, Subject::NONE, -1, s.time);
  }
  until = std::max(until, s.time);
  if (Outcome o = settle(s); !o.ok()) return o;
  while (s.time < until) {
    const double stop = next_stop(s, until);
    if (Outcome o = pass_time(s, stop); !o.ok()) return o;
    // A scheduled snap (end, timed effect) inside the step is a happening
    // of its own [DurativeEndScheduled] [TimedEffectsAtTheirTime].
    if (stop < until) {
      if (Outcome o = settle(s); !o.ok()) return o;
    }
  }
  set_time(s, until);
  if (options.ordering == Ordering::SEQUENTIAL) {
    if (Outcome o = settle(s); !o.ok()) return o;
  }
  if (trace) trace->on_sample(s.time, s);
  return {};
}

}  // namespace pddl::core
