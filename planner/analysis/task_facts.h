// Everything the planner proves about a grounded task before it searches,
// computed once per run into one value (after Fast Downward's task_utils:
// the search, the successor generator and the heuristics read it; none
// recomputes it). `planner --explain` prints it, `--json` records it.
//
//   bounds     the constraint box, clock-like fluents, the goal deadline
//   groups     exactly-one groups of atoms (modes)
//   roles      which fluents are key, metric-only or dominance fluents
//   safe       levels past which a dominance fluent no longer matters
//   shift      whether states equal up to a shift in time may be merged
//   progress   progress fluents, dwell landmarks and kinematic chains
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/task/task.h"
#include "planner/analysis/kinematics/motion.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/progress_facts.h"
#include "planner/analysis/safe_levels.h"
#include "planner/analysis/task_bounds.h"
#include "planner/analysis/time_shift.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

struct AnalysisOptions {
  double horizon = 3600.0;
  bool dominance = true;  // false: every fluent but the metric is compared exactly, no time shift
};

// What the search minimises, as the heuristics need to know it.
enum class MetricKind : std::uint8_t {
  TIME,         // total time (also when the problem states no metric)
  ACCUMULATOR,  // a fluent that is minimised
  OTHER,        // anything else (maximised, or an expression)
};

struct TaskFacts {
  AnalysisOptions options;
  TaskBounds bounds;
  std::vector<AtomGroup> groups;
  OneShot one_shot;
  VariableRoles roles;
  SafeLevels safe;
  TimeShift shift;
  bool metric_nonnegative = false;  // metric_increments_nonnegative()
  MetricKind metric_kind = MetricKind::OTHER;
  core::NumVarId accumulator;              // ACCUMULATOR: the fluent
  std::optional<ProgressFacts> progress;   // ACCUMULATOR only
  std::vector<Motion> motions;             // motion.h (used for total-time metrics)
};

TaskFacts analyse_task(const core::Task& task, const AnalysisOptions& options);

// The facts as lines a person reads ("time shift: on (clock, next-tick)").
std::vector<std::string> explain(const core::Task& task, const TaskFacts& facts);

}  // namespace pddl::planner
