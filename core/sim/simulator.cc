// The discrete half of the simulator: happenings (both ordering modes), the
// event cascade, the checks of invariants and global constraints. Time
// passing is in time_passing.cc. Rule names in [brackets] are those of
// docs/semantics.md.
#include "core/sim/simulator.h"

#include <algorithm>
#include <cmath>

#include "core/sim/sim_impl.h"

namespace pddl::core {

Simulator::Impl::Impl(const Task& t, const SimOptions& o, SimStats& st, TraceSink*& tr)
    : task(t), options(o), stats(st), trace(tr) {
  integrator = make_integrator(options.integrator, options.integration);
  for (const Action& a : task.actions) action_fp.push_back(footprint(a.precondition, a.effects));
  for (const DurativeAction& d : task.durative_actions) {
    start_fp.push_back(footprint(d.at_start, d.start_effects, &d.duration));
    end_fp.push_back(footprint(d.at_end, d.end_effects));
  }
  static const Condition kTrue{};
  for (const TimedEffect& te : task.timed_effects) {
    til_fp.push_back(footprint(kTrue, std::vector<EffectSet>{te.effect}));
  }
  for (const Event& e : task.events) event_fp.push_back(footprint(e.precondition, e.effects));
  for (const Event& e : task.events) watches_read_time |= reads_time(e.precondition);
  for (const Process& p : task.processes) watches_read_time |= reads_time(p.precondition);
  for (const DurativeAction& d : task.durative_actions) watches_read_time |= reads_time(d.over_all);
  for (const Condition& c : task.global_constraints) watches_read_time |= reads_time(c);
}

void Simulator::Impl::set_time(State& s, double t) const {
  if (t != s.time) {
    s.fired_now.clear();
    s.snapped_now.clear();
    s.fired_before_snaps = 0;
  }
  s.time = t;
}

namespace {
std::uint32_t snap_code(const Snap& sn) {
  return (static_cast<std::uint32_t>(sn.kind) << 30) | static_cast<std::uint32_t>(sn.index);
}
}  // namespace

const Footprint& Simulator::Impl::footprint_of(std::uint32_t code) const {
  const std::size_t i = code & 0x3fffffffU;
  switch (static_cast<Snap::Kind>(code >> 30)) {
    case Snap::Kind::ACTION: return action_fp[i];
    case Snap::Kind::START: return start_fp[i];
    case Snap::Kind::END: return end_fp[i];
  }
  return action_fp[i];
}

// [ValHappenings] Could VAL apply `p` together with the snaps already
// applied at this instant?
Outcome Simulator::Impl::check_one_happening(const State& s, const Part& p) const {
  if (s.snapped_now.empty()) return {};
  if (s.fired_now.size() > s.fired_before_snaps) {
    Outcome o = failure(Violation::MUTEX, p.subject, p.index, s.time);
    o.other_subject = Subject::EVENT;
    o.other = s.fired_now.back().value();
    return o;
  }
  for (std::uint32_t code : s.snapped_now) {
    if (!interferes(*p.footprint, footprint_of(code))) continue;
    Outcome o = failure(Violation::MUTEX, p.subject, p.index, s.time);
    const auto kind = static_cast<Snap::Kind>(code >> 30);
    o.other_subject = kind == Snap::Kind::ACTION  ? Subject::ACTION
                      : kind == Snap::Kind::START ? Subject::DURATIVE_START
                                                  : Subject::DURATIVE_END;
    o.other = static_cast<std::int32_t>(code & 0x3fffffffU);
    return o;
  }
  return {};
}

Outcome Simulator::Impl::failure(Violation v, Subject subject, std::int32_t index,
                                 double time) const {
  Outcome o;
  o.violation = v;
  o.subject = subject;
  o.index = index;
  o.time = time;
  return o;
}

Outcome Simulator::Impl::explain(Violation v, Subject subject, std::int32_t index,
                                 const State& s, const Condition& c, double duration) const {
  Outcome o = failure(v, subject, index, s.time);
  explain_failure(c, s.atoms, context(s, duration), options.slack, o);
  return o;
}

void Simulator::Impl::trace_happening(Subject subject, std::int32_t index, const State& s) const {
  if (trace) trace->on_happening(subject, index, s.time, s);
}

Part Simulator::Impl::make_part(const Snap& snap, const State& s) const {
  Part p;
  p.index = snap.index;
  if (snap.kind == Snap::Kind::ACTION) {
    const Action& a = task.actions[static_cast<std::size_t>(snap.index)];
    p.subject = Subject::ACTION;
    p.pre = &a.precondition;
    p.effects = &a.effects;
    p.footprint = &action_fp[static_cast<std::size_t>(snap.index)];
    return p;
  }
  const DurativeAction& d = task.durative_actions[static_cast<std::size_t>(snap.index)];
  if (snap.kind == Snap::Kind::START) {
    p.subject = Subject::DURATIVE_START;
    p.open = snap.open;
    // An open start's conditions and effects do not read ?duration (the
    // planner opens only such actions); its longest duration stands in.
    p.duration = snap.duration;
    if (snap.open) {
      const DurationBounds b = duration_bounds(d, s);
      p.duration = b.hi;
      p.min_duration = std::max(0.0, b.lo);
      p.min_open = b.lo_open;
      p.max_open = b.hi_open;
    }
    p.pre = &d.at_start;
    p.effects = &d.start_effects;
    p.footprint = &start_fp[static_cast<std::size_t>(snap.index)];
    return p;
  }
  // END: the earliest-started open instance of d [DurativeOpenEnd].
  p.subject = Subject::DURATIVE_END;
  p.open = true;
  p.pre = &d.at_end;
  p.effects = &d.end_effects;
  p.footprint = &end_fp[static_cast<std::size_t>(snap.index)];
  for (std::size_t i = 0; i < s.running.size(); ++i) {
    const RunningAction& r = s.running[i];
    if (r.open && r.action.value() == snap.index) {
      p.running_slot = static_cast<std::int32_t>(i);
      p.duration = s.time - r.start;
      break;
    }
  }
  return p;
}

DurationBounds Simulator::Impl::duration_bounds(const DurativeAction& d, const State& s) const {
  DurationBounds b;
  const EvalContext ctx = context(s, 0.0);
  for (const DurationConstraint& dc : d.duration) {
    const double v = evaluate(dc.bound, ctx);
    switch (dc.op) {
      case CmpOp::EQ: b.lo = b.hi = v; b.exact = true; break;
      case CmpOp::GE: if (v >= b.lo) { b.lo = v; b.lo_open = false; } break;
      case CmpOp::GT: if (v >= b.lo) { b.lo = v; b.lo_open = true; } break;
      case CmpOp::LE: if (v <= b.hi) { b.hi = v; b.hi_open = false; } break;
      case CmpOp::LT: if (v <= b.hi) { b.hi = v; b.hi_open = true; } break;
      case CmpOp::NE: break;
    }
  }
  return b;
}

// [DurationConstraints] A closed start's ?duration must meet its
// constraints; [DurationNonNegative] it must be a number >= 0. An open start
// needs some duration to be possible; its end (an END snap, or the longest
// duration reached) must meet the bounds fixed at the start.
Outcome Simulator::Impl::check_duration(const State& s, const Part& p) const {
  auto violated = [&](double lhs, CmpOp op, double rhs) {
    Outcome o = failure(Violation::DURATION, p.subject, p.index, s.time);
    o.has_comparison = true;
    o.lhs = lhs;
    o.op = op;
    o.rhs = rhs;
    return o;
  };
  const DurativeAction& d = task.durative_actions[static_cast<std::size_t>(p.index)];
  if (p.subject == Subject::DURATIVE_START && !p.open) {
    if (!(p.duration >= 0.0)) return violated(p.duration, CmpOp::GE, 0.0);
    const EvalContext ctx = context(s, p.duration);
    for (const DurationConstraint& dc : d.duration) {
      const double bound = evaluate(dc.bound, ctx);
      if (!compare_with_slack(p.duration, dc.op, bound, options.slack)) return violated(p.duration, dc.op, bound);
    }
    return {};
  }
  if (p.subject == Subject::DURATIVE_START) {
    const DurationBounds b = duration_bounds(d, s);
    const double lo = std::max(0.0, b.lo);
    if (std::isnan(b.lo) || std::isnan(b.hi) || lo > b.hi || (lo == b.hi && (b.lo_open || b.hi_open))) {
      return violated(lo, b.lo_open || b.hi_open ? CmpOp::LT : CmpOp::LE, b.hi);
    }
    return {};
  }
  if (p.running_slot < 0) return failure(Violation::BAD_REQUEST, p.subject, p.index, s.time);
  const RunningAction& r = s.running[static_cast<std::size_t>(p.running_slot)];
  if (!r.open) return {};
  const double elapsed = s.time - r.start;
  if (r.min_open ? !(elapsed > r.min_duration - options.slack) : !(elapsed >= r.min_duration - options.slack)) {
    return violated(elapsed, r.min_open ? CmpOp::GT : CmpOp::GE, r.min_duration);
  }
  if (r.max_open && !(elapsed < r.duration + options.slack)) return violated(elapsed, CmpOp::LT, r.duration);
  return {};
}

// Everything scheduled for now: end snaps [DurativeEndScheduled] and timed
// effects [TimedEffectsAtTheirTime].
void Simulator::Impl::collect_due(const State& s, std::vector<Part>& out) const {
  for (std::size_t i = 0; i < s.running.size(); ++i) {
    const RunningAction& r = s.running[i];
    if (r.end() > s.time + tol::kSameInstant) continue;
    const DurativeAction& d = task.durative_actions[r.action.index()];
    Part p;
    p.subject = Subject::DURATIVE_END;
    p.index = r.action.value();
    p.duration = r.duration;
    p.pre = &d.at_end;
    p.effects = &d.end_effects;
    p.footprint = &end_fp[r.action.index()];
    p.running_slot = static_cast<std::int32_t>(i);
    p.open = r.open;
    out.push_back(p);
  }
  for (std::size_t i = s.next_timed_effect; i < task.timed_effects.size(); ++i) {
    if (task.timed_effects[i].time > s.time + tol::kSameInstant) break;
    Part p;
    p.subject = Subject::TIMED_EFFECT;
    p.index = static_cast<std::int32_t>(i);
    p.effects = nullptr;  // the single EffectSet of the timed effect, see apply_parts
    p.footprint = &til_fp[i];
    out.push_back(p);
  }
}

// Preconditions are checked on the state the happening meets; a start snap
// also checks its duration constraints [DurationConstraints], an end snap
// of an open instance the bounds its start fixed [DurativeOpenEnd].
Outcome Simulator::Impl::check_part(const State& s, const Part& p) const {
  if (p.subject == Subject::DURATIVE_START || p.subject == Subject::DURATIVE_END) {
    if (Outcome o = check_duration(s, p); !o.ok()) return o;
  }
  if (p.pre && !holds(*p.pre, s, p.duration)) {
    return explain(Violation::PRECONDITION, p.subject, p.index, s, *p.pre, p.duration);
  }
  if (options.over_all_at_end && p.subject == Subject::DURATIVE_END) {
    const Condition& over_all = task.durative_actions[static_cast<std::size_t>(p.index)].over_all;
    if (!holds_strictly(over_all, s.atoms, context(s, p.duration), tol::kOverAllEndMargin)) {
      return explain(Violation::INVARIANT, Subject::DURATIVE_OVER_ALL, p.index, s, over_all, p.duration);
    }
  }
  return {};
}

// All parts together: conditions and values read the state before, deletes
// then adds (an add wins), numeric updates in order [HappeningSimultaneous].
void Simulator::Impl::apply_parts(State& s, std::span<const Part> ps) {
  adds.clear();
  dels.clear();
  numeric.clear();
  ended_slots.clear();
  for (const Part& p : ps) {
    const EvalContext ctx = context(s, p.duration);
    auto gather = [&](const EffectSet& e) {
      if (!holds_slack(e.condition, s.atoms, ctx, options.slack)) return;
      adds.insert(adds.end(), e.adds.begin(), e.adds.end());
      dels.insert(dels.end(), e.dels.begin(), e.dels.end());
      for (const NumericEffect& n : e.numeric) {
        numeric.push_back({n.var.index(), n.op, evaluate(n.value, ctx)});
      }
    };
    if (p.subject == Subject::TIMED_EFFECT) {
      gather(task.timed_effects[static_cast<std::size_t>(p.index)].effect);
    } else {
      for (const EffectSet& e : *p.effects) gather(e);
    }
  }
  for (AtomId a : dels) s.atoms[a.index()] = false;
  for (AtomId a : adds) s.atoms[a.index()] = true;
  for (const PendingNumeric& n : numeric) {
    double& v = s.values[n.var];
    // [UnassignedFluent] VAL reads an undefined fluent as 0 when it is
    // increased or decreased (and aborts on any other read of it).
    if (std::isnan(v) && (n.op == AssignOp::INCREASE || n.op == AssignOp::DECREASE)) v = 0.0;
    switch (n.op) {
      case AssignOp::ASSIGN: v = n.value; break;
      case AssignOp::INCREASE: v += n.value; break;
      case AssignOp::DECREASE: v -= n.value; break;
      case AssignOp::SCALE_UP: v *= n.value; break;
      case AssignOp::SCALE_DOWN: v /= n.value; break;
    }
    if (v == 0.0) v = 0.0;  // canonical zero: -0.0 would make equal states differ
  }
  for (const Part& p : ps) {
    if (p.subject == Subject::DURATIVE_START && p.open) {
      s.running.push_back({DurativeId(p.index), s.time, p.duration, p.min_duration, true, p.min_open, p.max_open});
    } else if (p.subject == Subject::DURATIVE_START) {
      s.running.push_back({DurativeId(p.index), s.time, p.duration});
    } else if (p.subject == Subject::DURATIVE_END) {
      ended_slots.push_back(p.running_slot);
    } else if (p.subject == Subject::TIMED_EFFECT) {
      s.next_timed_effect = std::max<std::uint32_t>(s.next_timed_effect,
                                                    static_cast<std::uint32_t>(p.index + 1));
    }
  }
  std::sort(ended_slots.begin(), ended_slots.end(), std::greater<>());
  for (std::int32_t slot : ended_slots) s.running.erase(s.running.begin() + slot);
  update_derived(task, s.atoms, context(s), options.slack);
  ++stats.happenings;
  if (trace) {
    for (const Part& p : ps) trace_happening(p.subject, p.index, s);
  }
}

// Events fire to a fixpoint [EventCascadeFixpoint]; at most once per
// instant [NoEventFiresTwiceAtOneInstant]; each must falsify its own
// precondition [EventFalsifiesOwnPrecondition]. VAL: all enabled events of a
// round fire together; SEQUENTIAL: one by one in task order.
Outcome Simulator::Impl::cascade(State& s) {
  if (task.events.empty()) return {};
  for (int round = 0;; ++round) {
    enabled.clear();
    for (std::size_t e = 0; e < task.events.size(); ++e) {
      if (!holds(task.events[e].precondition, s)) continue;
      const EventId id(static_cast<std::int32_t>(e));
      const bool fired = std::find(s.fired_now.begin(), s.fired_now.end(), id) != s.fired_now.end();
      if (fired) {
        if (options.check_event_falsifies) {
          return explain(Violation::EVENT_TWICE, Subject::EVENT, id.value(), s,
                         task.events[e].precondition, 0.0);
        }
        continue;  // relaxed: an event that stays enabled simply does not refire
      }
      enabled.push_back(id);
    }
    if (enabled.empty()) return {};
    if (round >= options.max_cascade_rounds) {
      return failure(Violation::CASCADE_LIMIT, Subject::EVENT, enabled.front().value(), s.time);
    }
    if (options.ordering == Ordering::VAL) {
      parts.clear();
      for (EventId id : enabled) {
        const Event& ev = task.events[id.index()];
        Part p;
        p.subject = Subject::EVENT;
        p.index = id.value();
        p.effects = &ev.effects;
        parts.push_back(p);
      }
      apply_parts(s, parts);
      for (EventId id : enabled) s.fired_now.push_back(id);
      stats.events_fired += static_cast<std::int64_t>(enabled.size());
    } else {
      for (EventId id : enabled) {
        const Event& ev = task.events[id.index()];
        if (!holds(ev.precondition, s)) continue;  // an earlier event of this round disabled it
        Part p;
        p.subject = Subject::EVENT;
        p.index = id.value();
        p.effects = &ev.effects;
        apply_parts(s, std::span<const Part>(&p, 1));
        s.fired_now.push_back(id);
        ++stats.events_fired;
      }
    }
    if (options.check_event_falsifies) {
      for (EventId id : enabled) {
        if (holds(task.events[id.index()].precondition, s)) {
          return failure(Violation::EVENT_NOT_FALSIFIED, Subject::EVENT, id.value(), s.time);
        }
      }
    }
  }
}

// Over-all conditions of running actions [OverAllMonitored] and global
// constraints [GlobalConstraintsDead], on one state.
Outcome Simulator::Impl::check_state(const State& s) const {
  for (const RunningAction& r : s.running) {
    // The over-all interval is open: an action ending now is checked by its
    // at-end, one starting now just after (time_passing.cc); its last
    // moments are not monitored [OverAllEndGrace].
    if (r.end() <= s.time + tol::kInvariantEndGrace) continue;
    if (r.start >= s.time - tol::kSameInstant) continue;
    const DurativeAction& d = task.durative_actions[r.action.index()];
    if (!holds(d.over_all, s, r.duration)) {
      return explain(Violation::INVARIANT, Subject::DURATIVE_OVER_ALL, r.action.value(), s,
                     d.over_all, r.duration);
    }
  }
  for (std::size_t i = 0; i < task.global_constraints.size(); ++i) {
    if (!holds(task.global_constraints[i], s)) {
      return explain(Violation::GLOBAL_CONSTRAINT, Subject::GLOBAL_CONSTRAINT,
                     static_cast<std::int32_t>(i), s, task.global_constraints[i], 0.0);
    }
  }
  return {};
}

// Pending things at s.time, no plan snaps. SEQUENTIAL: triggered events
// first, then scheduled snaps; VAL: scheduled snaps (they are plan
// happenings to VAL) then events [OrderingVal] [OrderingSequential].
Outcome Simulator::Impl::settle(State& s) {
  if (options.ordering == Ordering::SEQUENTIAL) {
    if (Outcome o = cascade(s); !o.ok()) return o;
  }
  parts.clear();
  collect_due(s, parts);
  if (!parts.empty()) {
    for (const Part& p : parts) {
      if (Outcome o = check_at_step(s, p); !o.ok()) return o;
    }
    if (options.ordering == Ordering::VAL && options.check_mutex) {
      for (std::size_t i = 0; i < parts.size(); ++i) {
        for (std::size_t j = i + 1; j < parts.size(); ++j) {
          if (interferes(*parts[i].footprint, *parts[j].footprint)) {
            Outcome o = failure(Violation::MUTEX, parts[i].subject, parts[i].index, s.time);
            o.other = parts[j].index;
            o.other_subject = parts[j].subject;
            return o;
          }
        }
      }
    }
    std::vector<Part> due = parts;  // cascade() reuses `parts`
    apply_parts(s, due);
  }
  if (Outcome o = cascade(s); !o.ok()) return o;
  return check_state(s);
}

Outcome Simulator::Impl::happening(State& s, std::span<const Snap> snaps) {
  for (const Snap& sn : snaps) {
    const std::size_t limit = sn.kind == Snap::Kind::ACTION ? task.actions.size()
                                                            : task.durative_actions.size();  // START, END
    if (sn.index < 0 || static_cast<std::size_t>(sn.index) >= limit) {
      return failure(Violation::BAD_REQUEST, Subject::NONE, sn.index, s.time);
    }
  }
  if (options.ordering == Ordering::SEQUENTIAL) {
    if (Outcome o = settle(s); !o.ok()) return o;
    for (const Snap& sn : snaps) {
      const Part p = make_part(sn, s);
      if (Outcome o = check_at_step(s, p); !o.ok()) return o;
      if (options.val_happenings) {
        if (Outcome o = check_one_happening(s, p); !o.ok()) return o;
        if (s.snapped_now.empty()) s.fired_before_snaps = static_cast<std::uint32_t>(s.fired_now.size());
        s.snapped_now.push_back(snap_code(sn));
      }
      apply_parts(s, std::span<const Part>(&p, 1));
      if (Outcome o = cascade(s); !o.ok()) return o;
    }
    return check_state(s);
  }
  // VAL: scheduled snaps and plan snaps form one happening, checked on the
  // state it meets, mutex if they interfere [MutexSnaps].
  std::vector<Part> all;
  collect_due(s, all);
  for (const Snap& sn : snaps) all.push_back(make_part(sn, s));
  for (const Part& p : all) {
    if (Outcome o = check_at_step(s, p); !o.ok()) return o;
  }
  if (options.check_mutex) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      for (std::size_t j = i + 1; j < all.size(); ++j) {
        if (interferes(*all[i].footprint, *all[j].footprint)) {
          Outcome o = failure(Violation::MUTEX, all[i].subject, all[i].index, s.time);
          o.other = all[j].index;
          o.other_subject = all[j].subject;
          return o;
        }
      }
    }
  }
  if (!all.empty()) apply_parts(s, all);
  if (Outcome o = cascade(s); !o.ok()) return o;
  return check_state(s);
}

// ---------------------------------------------------------------------------

Simulator::Simulator(const Task& task, SimOptions options)
    : task_(task), options_(options),
      impl_(std::make_unique<Impl>(task_, options_, stats_, trace_)) {}

Simulator::~Simulator() = default;

State Simulator::initial_state() const {
  State s;
  s.atoms = task_.initial_atoms;
  s.values = task_.initial_values;
  s.atoms.resize(task_.atom_names.size(), false);
  for (double& v : s.values) {
    if (v == 0.0) v = 0.0;
  }
  update_derived(task_, s.atoms, impl_->context(s), options_.slack);
  return s;
}

Outcome Simulator::start(State& state) {
  impl_->prev_active.clear();
  if (options_.check_initial_events) {
    for (std::size_t e = 0; e < task_.events.size(); ++e) {
      if (impl_->holds(task_.events[e].precondition, state)) {
        return impl_->explain(Violation::EVENT_IN_INITIAL, Subject::EVENT,
                              static_cast<std::int32_t>(e), state, Condition{}, 0.0);
      }
    }
  }
  if (trace_) trace_->on_sample(state.time, state);
  return impl_->settle(state);
}

bool Simulator::applicable(const State& state, const Snap& snap) const {
  if (snap.index < 0) return false;
  if (snap.kind == Snap::Kind::ACTION) {
    if (static_cast<std::size_t>(snap.index) >= task_.actions.size()) return false;
    return impl_->holds(task_.actions[static_cast<std::size_t>(snap.index)].precondition, state);
  }
  if (static_cast<std::size_t>(snap.index) >= task_.durative_actions.size()) return false;
  return impl_->check_part(state, impl_->make_part(snap, state)).ok();
}

Outcome Simulator::apply_happening(State& state, std::span<const Snap> snaps) {
  return impl_->happening(state, snaps);
}

Outcome Simulator::advance(State& state, double until) { return impl_->advance(state, until); }

Outcome Simulator::settle(State& state) { return impl_->settle(state); }

bool Simulator::goal_holds(const State& state) const { return impl_->holds(task_.goal, state); }

double Simulator::metric_value(const State& state) const {
  if (!task_.metric) return std::nan("");
  return evaluate(task_.metric->expr, impl_->context(state));
}

bool Simulator::holds(const Condition& c, const State& state, double duration) const {
  return impl_->holds(c, state, duration);
}

}  // namespace pddl::core
