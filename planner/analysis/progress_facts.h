// The structure behind the progress bound (heuristics/progress_bound.h),
// read off the task once: which fluents measure progress towards the goal,
// how much of it each goal achiever needs, the dwell each must still spend
// (dwell_landmark.h) and the kinematics that limit how fast progress comes
// (kinematic_chain.h).
//
// A progress fluent x is changed only by processes (not discretely, not a
// clock, not the metric), and some achiever of a goal atom (an atom only
// actions add) needs x beyond a threshold in a top-level comparison. The
// facts apply only when the metric is an accumulator (minimised fluent).
#pragma once

#include <optional>
#include <vector>

#include "core/task/task.h"
#include "planner/analysis/dwell_landmark.h"
#include "planner/analysis/kinematics/kinematic_chain.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/task_bounds.h"

namespace pddl::planner {

struct ProgressFluent {
  // x must reach `threshold` from below (or above, when !from_below) for
  // achiever `achiever` (an index into ProgressFacts::achievers[goal_atom])
  // of the goal atom `goal_atom` to apply.
  struct Need {
    std::size_t goal_atom = 0;
    std::size_t achiever = 0;
    bool from_below = true;
    double threshold = 0.0;
  };
  core::NumVarId x;
  std::vector<Need> needs;
  std::vector<std::int32_t> split_vars;  // fluents x's rates read
  // [goal atom][achiever]: the dwell landmark and the kinematic chain, and
  // the progress the initial state needs (which sizes the kinematic tables).
  std::vector<std::vector<std::optional<DwellLandmark>>> landmark;
  std::vector<std::vector<std::optional<KinematicChain>>> chain;
  std::vector<std::vector<double>> initial_need;
};

struct ProgressFacts {
  core::NumVarId accumulator;  // the metric fluent
  int mode_group = -1;         // index into the task's exactly-one groups, or -1
  std::vector<core::AtomId> goal_atoms;
  std::vector<std::vector<std::size_t>> achievers;  // per goal atom: action indices
  // Per goal atom, per clock-like fluent: the largest value any achiever allows.
  std::vector<std::vector<double>> clock_bound;
  std::vector<ProgressFluent> fluents;
};

// Does `c` hold whenever `atom` does (as far as its structure says)?
bool implied_by(const core::Condition& c, core::AtomId atom);

// The exactly-one group whose members decide which of the accumulator's
// processes run (each such process requires a member), or -1.
int find_mode_group(const core::Task& task, const std::vector<AtomGroup>& groups, core::NumVarId accumulator);

ProgressFacts find_progress_facts(const core::Task& task, const TaskBounds& bounds,
                                  const std::vector<AtomGroup>& groups, core::NumVarId accumulator);

}  // namespace pddl::planner
