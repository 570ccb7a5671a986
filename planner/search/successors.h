// The discretised PDDL+ transition system the planner searches.
//
// A search state is a simulator state at a decision instant, a whole tick of
// the planning step dt. Its successors are, in the SEQUENTIAL reading
// (core/sim/simulator.h), which leaves time where it is:
//  - each instantaneous action that applies now;
//  - each durative start that applies now. A fixed duration is given at the
//    start. A duration range is decided later [TwoDecisionDurations]: the
//    start opens the instance, and an END successor exists at every later
//    tick its constraints allow (the instance ends by itself at its longest
//    duration). So a range costs one successor per tick, not one per
//    possible duration. (Where the action's continuous effects, over-all
//    conditions or start effects read ?duration, the duration must be known
//    at the start: then the whole ticks of the range are enumerated, at most
//    kMaxDurationCandidates of them.) A ground durative action does not
//    overlap itself unless SearchOptions::self_overlap allows it (no command-line option) [NoSelfOverlap];
//  - each END of a running open instance whose bounds allow ending now;
//  - letting time pass [WaitJumps]: to the next tick; from a state where
//    nothing else applies, on from there while the tick reached offers no
//    other successor, is no goal and something can still change. A tick
//    with no choice but to wait is not a decision, so skipping it loses no
//    plan; a wait that changes nothing any more (no running action, no
//    timed effect left, the same values) is a dead end.
// Anything the simulator reports as a violation is not a successor; the
// reasons are counted so that "no plan" can say what bound it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::planner {

// What led from a state to its successor.
struct Label {
  enum class Kind : std::uint8_t { NONE, WAIT, SNAP };
  Kind kind = Kind::NONE;
  core::Snap snap;  // SNAP only
  double at = 0.0;  // SNAP: when it applied (the plan step's time)
};

// Why candidate successors were not successors, by (violation, subject,
// index), with the first description seen.
class PruneCounter {
 public:
  void count(const core::Task& task, const core::Outcome& o);
  void count_horizon() { ++horizon_; }
  void count_frozen() { ++frozen_; }
  std::int64_t horizon() const { return horizon_; }
  // Reasons, most frequent first: "1234 x global constraint ... violated".
  std::vector<std::pair<std::int64_t, std::string>> reasons() const;

 private:
  std::map<std::tuple<int, int, int>, std::pair<std::int64_t, std::string>> by_reason_;
  std::int64_t horizon_ = 0;
  std::int64_t frozen_ = 0;
};

struct SuccessorOptions {
  double dt = 1.0;
  double horizon = 3600.0;
  // How many instances of one ground durative action may run at once
  // (PDDL allows more; most models mean one, and more can make the space
  // infinite: every tick could start another).
  int self_overlap = 1;
  // Skip ticks where waiting is the only choice [WaitJumps].
  bool jump = true;
  // The goal test of the search, for the jumps: a goal state is never
  // skipped. nullptr: goal_holds.
  std::function<bool(const core::State&)> is_goal;
};

class SuccessorGenerator {
 public:
  static constexpr std::size_t kMaxDurationCandidates = 256;

  SuccessorGenerator(const core::Task& task, core::Simulator& sim, const SuccessorOptions& options);
  // Without jumps or a goal test (tests, enumeration).
  SuccessorGenerator(const core::Task& task, core::Simulator& sim, double dt, double horizon);

  // Calls `emit(label, successor)` for every successor of `s` (which is left
  // unchanged). Successor states are built in an internal buffer: copy what
  // you keep.
  void generate(const core::State& s, PruneCounter& prunes,
                const std::function<void(const Label&, const core::State&)>& emit);

  std::int64_t tick_of(double time) const;
  double dt() const { return options_.dt; }
  // Ticks skipped by waiting jumps so far.
  std::int64_t jumped() const { return jumped_; }

 private:
  // The snaps to try in s: actions, starts (open, fixed, or enumerated
  // durations), ends of open instances.
  void candidate_snaps(const core::State& s, std::vector<core::Snap>& out);
  void enumerate_durations(const core::DurativeAction& da, const core::State& s, std::vector<double>& out) const;
  bool instance_running(const core::State& s, std::size_t d, int& count) const;
  // Does some snap apply to s as a successor (the happening succeeds)?
  bool any_snap(const core::State& s, PruneCounter& prunes);
  // Time passes from s; the state where a decision (or the goal) comes next
  // is left in wait_; false when waiting leads nowhere.
  bool wait_from(const core::State& s, bool jump, PruneCounter& prunes);

  const core::Task& task_;
  core::Simulator& sim_;
  SuccessorOptions options_;
  std::vector<bool> openable_;      // by DurativeId: the duration may be decided at the end
  bool conditions_read_time_ = false;
  core::State scratch_, wait_, probe_;
  std::vector<core::Snap> snaps_, probe_snaps_;
  std::vector<double> durations_;
  std::int64_t jumped_ = 0;
};

}  // namespace pddl::planner
