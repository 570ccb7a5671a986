// The simulator's insides (internal to core/): shared by simulator.cc (the
// discrete part: happenings, cascades, checks) and time_passing.cc (advance,
// zero crossings). Scratch buffers live here so that the inner loops reuse
// them instead of allocating.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "core/task/expression.h"
#include "core/sim/integrator.h"
#include "core/sim/sim_eval.h"
#include "core/sim/simulator.h"

namespace pddl::core {

// One element of a happening as applied: a plan snap, a scheduled end, a
// timed effect or an event.
struct Part {
  Subject subject = Subject::NONE;
  std::int32_t index = -1;
  double duration = 0.0;
  const Condition* pre = nullptr;
  const std::vector<EffectSet>* effects = nullptr;
  const Footprint* footprint = nullptr;
  std::int32_t running_slot = -1;  // DURATIVE_END: index into State::running
  bool open = false;                 // DURATIVE_START of an open instance; DURATIVE_END by an END snap
  // DURATIVE_START, open: the bounds fixed at the start (duration holds the longest).
  double min_duration = 0.0;
  bool min_open = false, max_open = false;
};

// The duration constraints of a start, evaluated on the state it meets:
// lo <= (or <) ?duration <= (or <) hi.
struct DurationBounds {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool exact = false;  // an (= ?duration c) constraint: lo == hi
};

// A condition whose truth value is monitored while time passes.
struct Watch {
  enum class Kind : std::uint8_t { EVENT, PROCESS, INVARIANT, CONSTRAINT };
  Kind kind = Kind::EVENT;
  std::int32_t index = -1;
  const Condition* condition = nullptr;
  double duration = 0.0;
};

struct PendingNumeric {
  std::size_t var = 0;
  AssignOp op = AssignOp::ASSIGN;
  double value = 0.0;
};

struct Simulator::Impl {
  Impl(const Task& task, const SimOptions& options, SimStats& stats, TraceSink*& trace);

  // --- discrete part (simulator.cc) ---
  EvalContext context(const State& s, double duration = 0.0) const {
    return EvalContext{s.values, s.time, duration, &task.externals};
  }
  bool holds(const Condition& c, const State& s, double duration = 0.0) const {
    return holds_slack(c, s.atoms, context(s, duration), options.slack);
  }
  Outcome check_part(const State& s, const Part& p) const;
  Outcome check_at_step(State& s, const Part& p);  // near_tie.cc
  void apply_parts(State& s, std::span<const Part> parts);
  void collect_due(const State& s, std::vector<Part>& out) const;
  Outcome cascade(State& s);
  Outcome check_state(const State& s) const;
  Outcome settle(State& s);
  Outcome happening(State& s, std::span<const Snap> snaps);
  Outcome failure(Violation v, Subject subject, std::int32_t index, double time) const;
  Outcome explain(Violation v, Subject subject, std::int32_t index, const State& s,
                  const Condition& c, double duration) const;
  Part make_part(const Snap& snap, const State& s) const;
  DurationBounds duration_bounds(const DurativeAction& d, const State& s) const;
  Outcome check_duration(const State& s, const Part& p) const;
  const Footprint& footprint_of(std::uint32_t snap_code) const;
  Outcome check_one_happening(const State& s, const Part& p) const;
  void trace_happening(Subject subject, std::int32_t index, const State& s) const;
  void set_time(State& s, double t) const;

  // --- time passing (time_passing.cc) ---
  Outcome advance(State& s, double until);
  Outcome pass_time(State& s, double t_end);
  Outcome begin_stretch(State& s, bool& still);
  Outcome check_open_start(const State& s, double t_end, bool still);
  Outcome scan_stretch(const State& s, double t_end, double& crossing, bool& found);
  Outcome end_stretch(State& s, double t0, double tc, bool found, double t_end, int& zeno);
  // near_tie.cc
  Outcome look_past_stop(double t_end, double& crossing, bool& found);
  bool due_before_stop(const State& s, double t0, double tc, double t_end);
  bool linear_near(const Watch& w, double t0, double t_end);
  IntegrationStatus state_at(double t);  // x := values at t
  double next_stop(const State& s, double until) const;
  void build_flow(const State& s);
  void build_watches(const State& s);
  void statuses(const std::vector<bool>& atoms, std::span<const double> x, double t,
                std::vector<char>& out) const;
  bool changed(std::span<const double> x, double t) { return first_change(x, t) >= 0; }
  // Index into `watches` of the first watched condition that changed, or -1.
  int first_change(std::span<const double> x, double t);
  // The instant in (lo, hi] where the first change happens, given that it
  // has not happened at lo (values x_lo) and has at hi (values in x).
  IntegrationStatus locate(double lo, double hi, int watch, double& crossing);
  void sample(double t, std::span<const double> x, const State& s);

  const Task& task;
  const SimOptions& options;
  SimStats& stats;
  TraceSink*& trace;

  std::unique_ptr<Integrator> integrator;
  std::vector<Footprint> action_fp, start_fp, end_fp, til_fp, event_fp;
  bool watches_read_time = false;

  // scratch
  Flow flow;
  std::vector<Watch> watches;
  const std::vector<bool>* base_atoms = nullptr;  // atoms of the state time is passing in
  int crossing_watch = -1;  // the watch whose change scan_stretch found, or -1
  std::vector<char> status_start, status_now;
  std::vector<double> x, x_prev;
  std::vector<bool> atoms;
  std::vector<Part> parts;
  std::vector<AtomId> adds, dels;
  std::vector<PendingNumeric> numeric;
  std::vector<std::int32_t> ended_slots;
  std::vector<EventId> enabled;
  std::vector<char> active, prev_active;  // processes, for trace on/off reports
  State sample_state;
};

}  // namespace pddl::core
