// "trr": an admissible heuristic from time-relaxed reachability.
//
// From a state, fluents are over-approximated by intervals (a box) and atoms
// by "can be true" / "can be false" flags, layer by layer, one planning step
// dt per layer. At each layer boundary every action, event, durative snap and
// due timed effect whose condition can hold applies, optionally and as often
// as it likes (increases saturate to infinity); across a layer every process
// that can be active may or may not be, so each fluent moves at a rate in the
// hull of 0 and its possible rates (processes with no precondition always
// run). Boxes are intersected with the bounds that global constraints put on
// single fluents: states outside them are dead. Fluents that only a
// precondition-free process changes, at a constant rate (the rover's clock),
// are known exactly at every time.
//
// Two rules keep the relaxation from reaching everything at once:
//  - [EndsAfterDurations] a durative action's end effects apply no earlier
//    than its earliest end: a running instance's end (closed) or start plus
//    least duration (open); an instance the relaxation starts at t, at t plus
//    the least duration its constraints allow over the box;
//  - [OneShotOnce] an operator that consumes an atom nothing adds
//    (analysis/mutex_groups.h: OneShot) applies its constant numeric effects
//    once, not as often as it likes (the solar rover's energy cannot come
//    from switching the general battery on five times).
// Layers where nothing discrete can change are taken several at a time
// [LayerJumps]: a jump over k layers encloses every state of the whole span;
// it is kept only when, over that larger box, no new atom, start, one-shot or
// the goal becomes possible and no timed effect or earliest end falls inside,
// so the first layer at which the goal can hold is never skipped.
// [IncrementalClosure] A closure round re-examines only the operators whose
// inputs changed since they were last examined (time_relaxation_reads.cc);
// that changes the cost of an estimate, not its value.
//
// Every real trajectory stays inside the relaxed one, so the first boundary
// at which the goal can hold bounds the time a plan still needs from below.
// The estimate is the least the metric can grow until then:
//   total-time: that time;
//   an accumulator fluent (the rover's cost): the sum over the layers before
//   it of dt times a lower bound of its rate there. When an exactly-one group
//   of atoms (mutex_groups.h) is known, exactly one member holds at any time,
//   so the bound is the minimum over the members that can hold of the rates
//   of the processes that surely run with it (processes that only may run
//   count with min(0, rate)); without one, only processes with no
//   precondition count.
// For an accumulator, progress_bound.h gives a second lower bound (the cost
// of the progress the goal still needs); the estimate is the larger.
// Both never exceed the true remaining cost, so A* stays optimal. A goal the
// relaxation cannot reach before the horizon is a proven dead end.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/task/task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/analysis/interval.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/kinematic_time.h"
#include "planner/heuristics/progress_bound.h"

namespace pddl::planner {

class TimeRelaxationHeuristic final : public Heuristic {
 public:
  // `layers` false: only the progress bound (cheaper; "progress").
  TimeRelaxationHeuristic(const core::Task& task, const TaskFacts& facts, const HeuristicOptions& options,
                          bool layers = true);
  double estimate(const core::State& s) override;
  bool admissible() const override { return true; }
  std::string name() const override { return layers_ ? "trr" : "progress"; }
  bool has_progress_bound() const { return progress_ && progress_->active(); }

 private:
  // The discrete part of the working state, to undo a layer jump.
  struct Discrete {
    std::vector<bool> can_true, can_false, started, used_actions, used_events, used_starts;
    std::vector<double> earliest_end;
    std::size_t next_timed = 0;
    bool operator==(const Discrete&) const = default;
  };

  bool possible(const core::Condition& c);
  // `once`: numeric effects apply at most once [OneShotOnce].
  void apply(const core::EffectSet& es, bool& changed, bool once = false);
  void apply_all(const std::vector<core::EffectSet>& effects, bool& changed, bool one_shot,
                 std::vector<bool>& used, std::size_t index);
  double least_duration(const core::DurativeAction& d);
  void closure(double time);
  void init(const core::State& s);
  // One layer [t, t + width]: the enclosure of its states, mid-layer
  // switches, and the closure at its end; returns the metric's least growth.
  double layer(double t, double width);
  // The earliest absolute time after t when a timed effect or a durative
  // end becomes due in the relaxation (+inf: none).
  double next_due(double t) const;
  void save_discrete(Discrete& out) const;
  bool discrete_unchanged(const Discrete& d) const;
  void restore(const Discrete& d);
  void set_clocks(double time, double width);
  void rates(std::vector<Interval>& out);
  double metric_rate_lower_bound();
  // [IncrementalClosure] (time_relaxation_reads.cc). Operator ids: actions,
  // then events, then durative starts, then processes (for rates()).
  void index_readers();
  void mark_all_dirty();
  // Marks the readers of every fluent and atom changed since last seen.
  void mark_changes();
  void touched_var(std::size_t x) {
    seen_box_[x] = box_[x];
    for (std::uint32_t op : readers_of_var_[x]) dirty_[op] = 1;
  }
  void touched_atom(std::size_t a) {
    seen_true_[a] = can_true_[a];
    seen_false_[a] = can_false_[a];
    for (std::uint32_t op : readers_of_atom_[a]) dirty_[op] = 1;
  }

  const core::Task& task_;
  HeuristicOptions options_;
  bool layers_ = true;
  const TaskFacts& facts_;
  MetricKind metric_kind_ = MetricKind::OTHER;
  core::NumVarId accumulator_;
  int mode_group_ = -1;  // index into facts_.groups covering the accumulator's processes
  std::vector<Interval> constraint_box_;  // by NumVarId
  std::vector<double> clock_rate_;        // by NumVarId; NaN = not clock-like
  std::vector<bool> surely_active_;       // by ProcessId: no precondition
  std::vector<bool> needed_;              // by NumVarId: its box can matter

  // Working state of one estimate.
  std::vector<Interval> box_;
  std::vector<bool> can_true_, can_false_;
  std::vector<bool> started_;  // by DurativeId
  std::vector<double> earliest_end_;  // by DurativeId: [EndsAfterDurations]
  std::vector<bool> used_actions_, used_events_, used_starts_;  // [OneShotOnce]
  std::vector<bool> once_actions_, once_events_, once_starts_;  // one-shot with constant numeric effects
  std::size_t next_timed_ = 0;
  std::vector<double> clock_origin_;  // value of each clock-like fluent at time 0
  std::vector<Interval> rate_;
  std::vector<Interval> enclosure_;
  std::vector<Interval> layer_start_, jump_box_;  // reused buffers of layer() and a layer jump
  Discrete jump_discrete_;
  IntervalScratch scratch_;
  std::vector<std::vector<std::uint32_t>> readers_of_var_, readers_of_atom_;  // operator ids
  std::vector<char> dirty_;  // by operator id: to be examined
  std::vector<Interval> seen_box_;  // the box and flags as the operators last saw them
  std::vector<bool> seen_true_, seen_false_;
  std::uint32_t first_process_op_ = 0;  // operator id of process 0
  std::vector<char> proc_on_;  // by ProcessId: can be active over the box, as last evaluated
  std::vector<std::size_t> proc_rate_begin_;  // by ProcessId: first of its rates in proc_rates_
  std::vector<Interval> proc_rates_;  // the rates as last evaluated (hulled with 0 unless sure)
  // The progress bound (progress_bound.h); the estimate is the larger of the two.
  std::optional<ProgressBound> progress_;
  // Total time: the kinematic time bound (kinematic_time.h), also the larger.
  std::optional<KinematicTime> kinematic_;
};

}  // namespace pddl::planner
