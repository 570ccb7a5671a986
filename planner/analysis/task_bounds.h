// Facts about a grounded task that several parts of the planner read off
// once (task_facts.h): the box that global constraints put on single
// fluents, the clock-like fluents, and the latest time by which a goal can
// be reached.
#pragma once

#include <vector>

#include "core/task/task.h"
#include "planner/analysis/interval.h"

namespace pddl::planner {

// By NumVarId: the bounds `x op c` / `c op x` in the top-level conjunctions
// of the global constraints. A state outside the box is dead.
std::vector<Interval> constraint_box(const core::Task& task);

// By NumVarId: the constant rate of a clock-like fluent (changed only by one
// precondition-free process at a constant rate, and by nothing discrete), NaN
// for every other fluent. A clock-like fluent equals its initial value plus
// rate * time in every state.
std::vector<double> clock_rates(const core::Task& task);

// The actions whose effects add `atom`, or none when something other than an
// action (an event, a durative snap, a timed effect) can add it too: then
// no precondition of these actions bounds when the atom can become true.
std::vector<std::size_t> sole_action_achievers(const core::Task& task, core::AtomId atom);

// The latest absolute time at which a goal state can be reached: the
// horizon, or earlier when every achiever of some goal atom (a goal atom
// that only actions add) requires a clock-like fluent to be at most a bound,
// as the rover's arrive requires clock <= t-max.
double goal_deadline(const core::Task& task, const std::vector<double>& clock_rate, double horizon);

// The bounds above, computed once.
struct TaskBounds {
  std::vector<Interval> box;        // constraint_box()
  std::vector<double> clock_rate;   // clock_rates()
  double horizon = 0.0;
  double deadline = 0.0;            // goal_deadline()
  // The box with every clock-like fluent narrowed to the values it takes
  // between time 0 and the deadline: what holds on every path to a goal.
  std::vector<Interval> clock_box;
};

TaskBounds find_task_bounds(const core::Task& task, double horizon);

// Can the metric the search minimises (the metric, negated when maximised;
// total time without one) never decrease along a transition? Proven when it
// is total-time, or an accumulator fluent whose every process and durative
// rate is >= 0 (interval evaluation over the constraint box, with the
// clock-like fluents between their initial value and the goal deadline)
// and whose every discrete effect is an increase by an amount >= 0 (signs
// swapped when maximising). The clock range makes this a statement about
// every transition before the goal deadline, which covers every path to a
// goal: what A* needs. False means "not proven": the search then relies on
// its check of every increment (which it makes either way).
bool metric_increments_nonnegative(const core::Task& task, const TaskBounds& bounds);

}  // namespace pddl::planner
