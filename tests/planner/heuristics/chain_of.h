// The kinematic chain and the dwell landmark as the planner reads them off
// a task, for the heuristics' tests (kinematic_bound_test, stretch_cost_test).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "planner/analysis/dwell_landmark.h"
#include "planner/analysis/kinematics/kinematic_chain.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/task_bounds.h"
#include "planner/heuristics/kinematic_bound.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/task_lookup.h"

namespace pddl::planner::testing {

struct Found {
  std::optional<KinematicChain> chain;
  std::optional<DwellLandmark> landmark;
};

inline Found chain_of(const core::Task& task, const std::string& x, const std::string& achiever,
               const std::string& mode_atom) {
  auto groups = find_exactly_one_groups(task);
  const AtomGroup& modes = group_with(groups, task, mode_atom);
  const auto box = constraint_box(task);
  Found f;
  f.landmark = find_dwell_landmark(task, var(task, x), action_index(task, achiever), modes, box);
  f.chain = find_kinematic_chain(task, var(task, x), action_index(task, achiever),
                                 f.landmark ? &*f.landmark : nullptr, &modes, box, clock_rates(task));
  return f;
}

inline Found rover_chain(const core::Task& task) { return chain_of(task, "d", "arrive", "running"); }

// The rover's kinematic bound at dt = 1 s, its stretches up to the gain.
inline KinematicBound rover_bound(const core::Task& task) {
  Found f = rover_chain(task);
  if (!f.chain || !f.landmark) throw std::runtime_error("no kinematic chain on the rover");
  return KinematicBound(*f.chain, 1.0, f.landmark->gain);
}

inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no '" + from + "' to edit");
  return text.replace(at, from.size(), to);
}

}  // namespace pddl::planner::testing
