// Shared by the planner tests: find a grounded task's actions, atoms,
// fluents and mode groups by name, its initial state, and the rover.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "core/load/load.h"
#include "core/sim/simulator.h"
#include "planner/analysis/mutex_groups.h"

namespace pddl::planner::testing {

inline std::size_t action_index(const core::Task& task, const std::string& name) {
  for (std::size_t a = 0; a < task.actions.size(); ++a)
    if (task.actions[a].name == name) return a;
  throw std::runtime_error("no action " + name);
}

inline core::AtomId atom(const core::Task& task, const std::string& name) {
  for (std::size_t a = 0; a < task.atom_names.size(); ++a)
    if (task.atom_names[a] == name) return core::AtomId(static_cast<std::int32_t>(a));
  throw std::runtime_error("no atom " + name);
}

inline core::NumVarId var(const core::Task& task, const std::string& name) {
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x)
    if (task.numvar_names[x] == name) return core::NumVarId(static_cast<std::int32_t>(x));
  throw std::runtime_error("no fluent " + name);
}

inline const AtomGroup& group_with(const std::vector<AtomGroup>& groups, const core::Task& task,
                                   const std::string& atom) {
  for (const AtomGroup& g : groups)
    for (core::AtomId a : g)
      if (task.atom_names[a.index()] == atom) return g;
  throw std::runtime_error("no group with " + atom);
}

inline core::State initial(const core::Task& task) {
  core::Simulator sim(task);
  core::State s = sim.initial_state();
  EXPECT_TRUE(sim.start(s).ok());
  return s;
}

#ifdef ROVER_LIBRARY_DIR
// The rover domain, or a copy of its text edited by `edit`, with a problem
// from problems/.
inline core::Task load_rover(const std::string& problem, const std::string& domain_path =
                                                               PDDL_SOURCE_DIR "/domains/rover-domain.pddl") {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  auto task = core::load_task(domain_path, PDDL_SOURCE_DIR "/problems/" + problem, lo, sink);
  std::ostringstream msgs;
  sink.print(msgs);
  if (!task) throw std::runtime_error(msgs.str());
  return std::move(*task);
}
#endif

}  // namespace pddl::planner::testing
