// The discretised PDDL+ transition system the planner searches.
//
// A search state is a simulator state at a decision instant, a whole tick of
// the planning step dt. Its successors are (1) each snap applicable now, an
// instantaneous action or the start of a durative action with one of its
// allowed durations, applied in the SEQUENTIAL reading (core/sim/simulator.h),
// which leaves time where it is, and (2) letting time pass to the next tick,
// with processes integrated and events fired where they occur inside the
// step. Anything the simulator reports as a violation is not a successor;
// the reasons are counted so that "no plan" can say what bound it.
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
};

// Why candidate successors were not successors, by (violation, subject,
// index), with the first description seen.
class PruneCounter {
 public:
  void count(const core::Task& task, const core::Outcome& o);
  void count_horizon() { ++horizon_; }
  std::int64_t horizon() const { return horizon_; }
  // Reasons, most frequent first: "1234 x global constraint ... violated".
  std::vector<std::pair<std::int64_t, std::string>> reasons() const;

 private:
  std::map<std::tuple<int, int, int>, std::pair<std::int64_t, std::string>> by_reason_;
  std::int64_t horizon_ = 0;
};

class SuccessorGenerator {
 public:
  SuccessorGenerator(const core::Task& task, core::Simulator& sim, double dt, double horizon);

  // Calls `emit(label, successor)` for every successor of `s` (which is left
  // unchanged). Successor states are built in an internal buffer: copy what
  // you keep.
  void generate(const core::State& s, PruneCounter& prunes,
                const std::function<void(const Label&, const core::State&)>& emit);

  std::int64_t tick_of(double time) const;
  double dt() const { return dt_; }

 private:
  void duration_candidates(const core::DurativeAction& da, const core::State& s,
                           std::vector<double>& out) const;

  const core::Task& task_;
  core::Simulator& sim_;
  double dt_;
  double horizon_;
  core::State scratch_;
  std::vector<double> durations_;
};

}  // namespace pddl::planner
