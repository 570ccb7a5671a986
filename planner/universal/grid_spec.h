// The grid a universal plan is built on (core/policy/grid.h), read off the
// task and what the analysis proved about it (analysis/task_facts.h).
#pragma once

#include "core/policy/grid.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"

namespace pddl::planner::universal {

// The default cell width of every key fluent, in the fluent's own units
// (docs/universal.md says why): coarse enough that the validator's
// continuous-time states fall on the planner's cells (they differ by ~1e-8
// on the rover), fine enough that no two reachable rover states share one.
inline constexpr double kDefaultPrecision = 1e-4;

// The key holds every non-derived atom and every fluent whose role is KEY,
// HIGHER_BETTER or LOWER_BETTER; fluents only the metric reads, or nothing
// reads, are left out, and so are clock-like fluents (a function of the
// tick). A dominance fluent with a safe level keeps it.
//
// The dead bounds (core/policy/grid.h) come from the goal: for a goal atom
// that only actions add, a fluent that no discrete effect changes and that
// every achiever bounds in its precondition (the rover's arrive needs
// 199 <= d <= 201) must come back within the bound by the goal deadline, at
// the fastest rate its processes allow over the constraint box (d falls at
// most 0.01 cm/s, since v >= -0.01; it rises at most 10 cm/s). A state that
// cannot is dead, whatever else holds: the rover past 201.6 cm.
// `precision` 0 means kDefaultPrecision.
core::policy::GridSpec make_grid_spec(const core::Task& task, const TaskFacts& facts, double dt, double precision,
                                      core::policy::GoalReading reading);

}  // namespace pddl::planner::universal
