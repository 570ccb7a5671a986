// What the planner learns about a task before it searches: fluent roles,
// exactly-one groups, the interval extension of external functions.
#include <gtest/gtest.h>

#include <sstream>

#include "core/load/load.h"
#include "planner/analysis/mutex_groups.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {
namespace {

core::Task load_rover() {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  auto task = core::load_task(PDDL_SOURCE_DIR "/domains/rover-domain.pddl",
                              PDDL_SOURCE_DIR "/problems/rover-problem.pddl", lo, sink);
  std::ostringstream msgs;
  sink.print(msgs);
  if (!task) throw std::runtime_error("rover did not load:\n" + msgs.str());
  return std::move(*task);
}

VarRole role_of(const core::Task& t, const VariableRoles& roles, const std::string& name) {
  for (std::size_t x = 0; x < t.numvar_names.size(); ++x) {
    if (t.numvar_names[x] == name) return roles.role[x];
  }
  throw std::runtime_error("no fluent " + name);
}

TEST(VariableRoles, RoverCostIsCarriedInGAndChargeIsADominanceFluent) {
  core::Task task = load_rover();
  VariableRoles roles = analyse_variables(task, true);
  EXPECT_EQ(role_of(task, roles, "cost"), VarRole::METRIC_ONLY);
  EXPECT_EQ(role_of(task, roles, "charge"), VarRole::HIGHER_BETTER);
  // Everything the dynamics reads is compared exactly.
  for (const char* name : {"d", "s", "v", "a", "tc", "clock", "next-tick"}) {
    EXPECT_EQ(role_of(task, roles, name), VarRole::KEY) << name;
  }
  EXPECT_TRUE(roles.metric_is_accumulated);
}

TEST(VariableRoles, WithoutDominanceOnlyTheMetricLeavesTheKey) {
  core::Task task = load_rover();
  VariableRoles roles = analyse_variables(task, false);
  EXPECT_EQ(role_of(task, roles, "cost"), VarRole::METRIC_ONLY);
  EXPECT_EQ(role_of(task, roles, "charge"), VarRole::KEY);
}

TEST(MutexGroups, RoverModesFormAnExactlyOneGroup) {
  core::Task task = load_rover();
  std::vector<AtomGroup> groups = find_exactly_one_groups(task);
  ASSERT_EQ(groups.size(), 1U);
  std::vector<std::string> names;
  for (core::AtomId a : groups[0]) names.push_back(task.atom_names[a.index()]);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"braking", "cooling", "running", "stopped"}));
}

TEST(ExternalBounds, RoverEnginePowerBoundsContainSampledValues) {
  core::Task task = load_rover();
  ASSERT_EQ(task.externals.size(), 1U);
  const core::ExternalFunction& f = task.externals[0];
  ASSERT_NE(f.bounds, nullptr) << "the rover library exports its interval extension";
  const double lo[8] = {2, -4.5, 0.1, 1, 1, 71.73, 3.8, 0.8};
  const double hi[8] = {9, 3.0, 0.1, 1, 1, 71.73, 3.8, 0.8};
  double out_lo = 0, out_hi = 0;
  ASSERT_EQ(f.bounds(lo, hi, 8, &out_lo, &out_hi), 0);
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      double args[8] = {2 + 7 * i / 20.0, -4.5 + 7.5 * j / 20.0, 0.1, 1, 1, 71.73, 3.8, 0.8};
      double v = f.fn(args, 8);
      EXPECT_GE(v, out_lo - 1e-12);
      EXPECT_LE(v, out_hi + 1e-12);
    }
  }
  EXPECT_GT(out_lo, 0.0) << "bounds this box away from zero: informative, not just sound";
}

}  // namespace
}  // namespace pddl::planner
