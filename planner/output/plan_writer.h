// Writing plans in the timestamped PDDL+ plan format that VAL reads:
//   0.000: (start-engine)
//   0.001: (accelerate)
//   2.000: (heat-water) [6.000]
//
// The search applies several snaps at one decision instant in sequence, after
// the events that time passing triggered there. VAL reads same-time steps as
// one happening applied before those events, so the writer spreads them:
// the k-th step at instant T is written at T + k * epsilon, and one epsilon
// later again when events fired at T before the first of them.
#pragma once

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/replay.h"
#include "core/task/task.h"
#include "planner/search/search.h"

namespace pddl::planner {

struct WrittenStep {
  double time = 0.0;
  double instant = 0.0;  // the decision instant of the search it came from
  core::Snap snap;
  std::string name;
  std::optional<double> duration;
};

// `one_happening`: the search made each instant's snaps one VAL happening
// ([ValHappenings]): they share one time (an epsilon after the tick when
// events fired there before them) instead of being spread.
std::vector<WrittenStep> schedule_for_val(const core::Task& task, const std::vector<PlanStep>& plan,
                                          double epsilon, bool one_happening = false);

// Decimal places that show epsilon-spaced times exactly (at least 3).
int time_decimals(double epsilon);

// Replays `steps` in the VAL reading (same_instant = epsilon). While a step
// fails its precondition, it and the later steps of its decision instant
// move one epsilon later: in the VAL reading the events a step waits for can
// themselves fall an epsilon late (the rover's halt, when the decelerations
// before it were written an epsilon after their ticks). At most
// `max_moves` moves; returns the last replay.
// `end_time` as in core::replay (NaN: the goal at the last happening).
core::ReplayResult fit_to_val(const core::Task& task, std::vector<WrittenStep>& steps,
                              const core::SimOptions& options, double epsilon, int max_moves,
                              double end_time = std::numeric_limits<double>::quiet_NaN());

// `end`: the plan's declared end (`; t: @PlanEND`, plan_end_after_waiting).
void write_plan(std::ostream& out, const std::vector<WrittenStep>& steps, int decimals,
                std::optional<double> end = std::nullopt);

// The time the goal is reached, when it comes after every happening of the
// written plan (its last step, the ends of its durative actions); else none.
std::optional<double> plan_end_after_waiting(const std::vector<WrittenStep>& steps, double goal_time, double epsilon);

std::vector<core::ResolvedStep> to_resolved(const std::vector<WrittenStep>& steps);

}  // namespace pddl::planner
