// The one PDDL+ simulator: what a happening, an event cascade and time
// passing do to a State. The planner and the validator both call it, so
// they cannot disagree about what a plan means; they differ only in the
// options (time resolution, integrator, ordering mode, slack).
//
// docs/semantics.md states the rules in order and names them; the names
// appear below in [brackets] and as GoogleTest names in tests/core/.
//
// Use:
//   Simulator sim(task, options);
//   State s = sim.initial_state();
//   Outcome o = sim.start(s);                        // the initial instant
//   o = sim.apply_happening(s, {Snap::action(a)});    // at s.time
//   o = sim.advance(s, 1.0);                          // time passes to t = 1
//   ...  sim.goal_holds(s)
// Every call returns an Outcome: ok, or the first violation with what, when
// and the two sides of the failed comparison. A state after a failed call
// is the state at the failure (useful for reporting, not for continuing).
//
// Not thread safe (scratch buffers are reused); use one Simulator per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/task/ids.h"
#include "core/sim/integrator.h"
#include "core/task/state.h"
#include "core/task/task.h"
#include "core/task/tolerance.h"

namespace pddl::core {

// How the snaps of one happening and the events time passing triggered at
// the same instant are ordered [OrderingVal] / [OrderingSequential].
enum class Ordering : std::uint8_t {
  // VAL reading: the plan's snaps at t are applied together, before the
  // events that continuous change triggered at t; each precondition is
  // checked on the state the happening meets; interfering snaps are a MUTEX
  // violation. advance() leaves events triggered exactly at its target time
  // pending; the next apply_happening() or advance() fires them after the
  // happening.
  VAL,
  // Discretised-planner reading: at a decision instant, the events time
  // passing triggered fire first (advance() ends with the cascade), then the
  // snaps are applied one by one in the order given, each precondition on
  // the state the previous one (and its event cascade) left.
  SEQUENTIAL,
};

struct SimOptions {
  Ordering ordering = Ordering::SEQUENTIAL;
  IntegratorKind integrator = IntegratorKind::AUTO;
  IntegratorOptions integration;
  // Comparison slack [ComparisonSlack]: 0 = exact; tol::kValSlack = VAL.
  double slack = 0.0;
  // Longest stretch of time between two checks of the watched conditions.
  double scan_step = tol::kScanStep;
  // Width to which a crossing is located [CrossingLocated].
  double crossing_tolerance = tol::kCrossingTime;
  // An event crossing located at most this long after a stop is due at the
  // stop, before its snaps [EventAtStep]; 0 = off (exact order only).
  double near_tie = tol::kNearTie;
  // false: events fire and conditions are checked only at the ends of
  // advance() and at scan_step boundaries, the way DiNo/ENHSP discretise
  // (for comparison only) [CrossingLocated].
  bool locate_crossings = true;
  // Rules that VAL enforces and some domains break; each can be relaxed.
  bool check_event_falsifies = true;   // [EventFalsifiesOwnPrecondition]
  bool check_initial_events = true;    // [NoEventEnabledInitially]
  bool check_mutex = true;             // [MutexSnaps], VAL mode only
  // SEQUENTIAL mode: the snaps applied one by one at an instant must be
  // ones VAL could apply together as one happening [ValHappenings]: none
  // interferes with an earlier one ([MutexSnaps]), and none comes after
  // events that an earlier one's cascade fired. A violation is MUTEX.
  bool val_happenings = false;
  // The over-all condition must also hold at the end instant, on the state
  // the end meets, by tol::kOverAllEndMargin [OverAllAtEnd]. PDDL's interval
  // is open there; VAL's numerics reject a plan whose invariant touches its
  // bound exactly at the end (a tank emptied as its refuelling ends), so the
  // planner searches with the closed interval and its plans hold in both
  // readings.
  bool over_all_at_end = false;
  int max_cascade_rounds = 1000;       // [EventCascadeFixpoint]
  // Trace samples during time passing, every trace_step seconds of absolute
  // time (0 = only at the ends of advance() and at happenings).
  double trace_step = 0.0;
};

// One element of a happening.
struct Snap {
  enum class Kind : std::uint8_t { ACTION, START, END };
  Kind kind = Kind::ACTION;
  std::int32_t index = -1;  // ActionId or DurativeId
  double duration = 0.0;    // START: the ?duration chosen (closed starts)
  bool open = false;        // START: the duration is decided by a later END
  static Snap action(ActionId a) { return {Kind::ACTION, a.value(), 0.0, false}; }
  static Snap start(DurativeId d, double duration) { return {Kind::START, d.value(), duration, false}; }
  // [DurativeOpenEnd] A start whose duration is chosen later: the instance
  // runs until an END snap of the same action ends it, or until the longest
  // duration its constraints allow.
  static Snap start_open(DurativeId d) { return {Kind::START, d.value(), 0.0, true}; }
  // Ends the earliest-started open instance of d now.
  static Snap end(DurativeId d) { return {Kind::END, d.value(), 0.0, false}; }
  bool operator==(const Snap&) const = default;
};
// A closed start's end snap is not given by the caller: the instance ends at
// start + duration by itself [DurativeEndScheduled].

enum class Violation : std::uint8_t {
  NONE,
  PRECONDITION,          // an action's precondition, a start's at-start, an end's at-end
  DURATION,              // a duration constraint of a start snap
  MUTEX,                 // interfering snaps in one happening (VAL mode)
  EVENT_TWICE,           // an event would fire a second time at one instant
  EVENT_NOT_FALSIFIED,   // an event's precondition still holds after it fired
  EVENT_IN_INITIAL,      // an event is enabled in the initial state
  CASCADE_LIMIT,         // more than max_cascade_rounds rounds of events
  INVARIANT,             // a running durative action's over-all condition
  GLOBAL_CONSTRAINT,     // a Task::global_constraints entry
  INTEGRATION,           // the integrator failed (see Outcome::integration)
  BAD_REQUEST,           // e.g. advance() to a time before state.time, bad index
  ZENO,                  // endless switching at one instant (e.g. a process chattering)
};

const char* to_string(Violation v);

// What an Outcome or a trace entry is about.
enum class Subject : std::uint8_t {
  NONE, ACTION, DURATIVE_START, DURATIVE_END, DURATIVE_OVER_ALL, EVENT, PROCESS,
  TIMED_EFFECT, GLOBAL_CONSTRAINT,
};

const char* to_string(Subject s);

// The result of a simulator call: ok, or the first violation. Holds indices,
// not strings, so that failing (frequent in search) costs nothing;
// describe() renders it for people.
struct Outcome {
  Violation violation = Violation::NONE;
  Subject subject = Subject::NONE;
  std::int32_t index = -1;   // into the Task vector named by subject
  std::int32_t other = -1;   // MUTEX: the Task index of the interfering snap
  Subject other_subject = Subject::NONE;  // MUTEX: what `other` indexes
  double time = 0.0;         // when
  // The first failed comparison of the violated condition, if any: the two
  // sides as evaluated (so "by how much" is lhs - rhs) and the operator.
  bool has_comparison = false;
  double lhs = 0.0;
  CmpOp op = CmpOp::EQ;
  double rhs = 0.0;
  const Comparison* comparison = nullptr;  // into the Task
  AtomId atom;  // the first failed literal, if the condition failed on an atom
  IntegrationStatus integration = IntegrationStatus::OK;

  bool ok() const { return violation == Violation::NONE; }
};

// "precondition of 'accelerate' violated at t=3.000000: a + a-step <= a-max
// is 6 <= 4.5 (off by 1.5)". For people; never called by the simulator.
std::string describe(const Task& task, const Outcome& outcome);

// Optional observer of a simulation (the validator writes CSV and plots from
// it). Callbacks get the state after the change.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // A sample of time passing, at least at every trace_step.
  virtual void on_sample(double time, const State& state) { (void)time; (void)state; }
  // A discrete change: subject ACTION / DURATIVE_START / DURATIVE_END / EVENT /
  // TIMED_EFFECT, or PROCESS when a process switches on or off (index = ProcessId).
  virtual void on_happening(Subject subject, std::int32_t index, double time,
                            const State& state) {
    (void)subject; (void)index; (void)time; (void)state;
  }
};

// Counters, for the planner's statistics and the accuracy report.
struct SimStats {
  std::int64_t happenings = 0;
  std::int64_t events_fired = 0;
  std::int64_t integration_steps = 0;  // begin() calls
  std::int64_t crossings_located = 0;
  std::int64_t state_at_calls = 0;
  // AUTO/EXACT: stretches in which some flowing fluent was not polynomial
  // and was integrated by Dormand-Prince instead (exact integration did not apply).
  std::int64_t numeric_fallbacks = 0;
};

class Simulator {
 public:
  explicit Simulator(const Task& task, SimOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Task& task() const { return task_; }
  const SimOptions& options() const { return options_; }
  const SimStats& stats() const { return stats_; }
  void set_trace(TraceSink* sink) { trace_ = sink; }  // not owned; nullptr = off

  // Initial atoms and values at time 0, derived atoms evaluated. Nothing
  // applied yet.
  State initial_state() const;

  // The initial instant: timed effects at time 0 are applied, the rule
  // [NoEventEnabledInitially] is checked (or, if disabled, the cascade
  // fires), global constraints are checked.
  Outcome start(State& state);

  // Would this snap's precondition (and duration constraints) hold in
  // `state`? No mutation, no allocation. The planner's applicability test.
  bool applicable(const State& state, const Snap& snap) const;

  // One happening at state.time: the snaps plus anything due now (end snaps
  // of running actions, timed effects), then the event cascade, then
  // invariants and global constraints. Ordering per options().ordering.
  Outcome apply_happening(State& state, std::span<const Snap> snaps);

  // Let time pass to `until` >= state.time. Fires whatever is pending at the
  // start, then integrates, stopping at every zero crossing, end snap and
  // timed effect on the way (each a happening with its cascade). On return
  // state.time == until exactly. SEQUENTIAL: ends with the cascade at until.
  // VAL: end snaps, timed effects and events due exactly at until stay
  // pending for the next apply_happening()/advance()/settle().
  Outcome advance(State& state, double until);

  // Apply what is pending at state.time (due end snaps, timed effects,
  // triggered events) as a happening with no plan snaps. A no-op when
  // nothing is pending. Call it before goal_holds() in VAL mode.
  Outcome settle(State& state);

  bool goal_holds(const State& state) const;
  double metric_value(const State& state) const;  // NaN if the task has no metric
  // Evaluate any condition of the task with this simulator's slack.
  bool holds(const Condition& c, const State& state, double duration = 0.0) const;

 private:
  struct Impl;
  const Task& task_;
  SimOptions options_;
  SimStats stats_;
  TraceSink* trace_ = nullptr;
  std::unique_ptr<Impl> impl_;

  friend struct SimulatorAccess;
};

}  // namespace pddl::core
