// Replaying a timestamped plan through the simulator: the one place that says
// what a plan file means as a sequence of happenings. The validator checks
// plans with it, and the planner checks its own plans with it before it
// prints them, so both read plans the same way.
//
// Steps whose times lie within `same_instant` of the first step of a group
// form one happening (VAL's -t tolerance). Between happenings time passes
// (processes, events, durative ends, timed effects on the way). After the
// last step, time passes until every running durative action has ended;
// then what is pending settles and the goal is checked.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::core {

// A plan step named by its ground name ("move r1 a b"), as a plan file has it.
struct NamedStep {
  double time = 0.0;
  std::string name;                 // lower case, single spaces
  std::optional<double> duration;   // for durative actions
};

// A plan step resolved against a task.
struct ResolvedStep {
  double time = 0.0;
  Snap snap;
};

// Resolves names to actions and durative starts. On failure returns nullopt
// and sets `error` (unknown action, missing or unneeded duration) and
// `failed_index` to the step.
std::optional<std::vector<ResolvedStep>> resolve_plan(const Task& task,
                                                      const std::vector<NamedStep>& steps,
                                                      std::string& error,
                                                      std::size_t& failed_index);

// Decimal places that show times spaced by `epsilon` exactly (at least 3),
// and a time rounded to them: what a plan file written with that spacing
// says, and so what reading it back gives.
int plan_time_decimals(double epsilon);
double printed_time(double t, double epsilon);

// The ground name of a snap's operator.
const std::string& snap_name(const Task& task, const Snap& snap);

struct ReplayResult {
  Outcome outcome;              // ok, or the first violation
  int failed_step = -1;         // index of the plan step at fault, if one is
  bool goal_reached = false;    // only meaningful when outcome.ok()
  double end_time = 0.0;
  double metric = 0.0;          // NaN when the task has no metric
  State final_state;
  bool valid() const { return outcome.ok() && goal_reached; }
};

// `end_time` (optional, e.g. ENHSP's @PlanEND): if later than the last step
// and the ends of running actions, time passes to it before the goal is
// checked. NaN (the default) = VAL's reading: the goal is checked right after.
ReplayResult replay(const Task& task, const std::vector<ResolvedStep>& plan,
                    const SimOptions& options, double same_instant, TraceSink* trace = nullptr,
                    double end_time = std::numeric_limits<double>::quiet_NaN());

}  // namespace pddl::core
