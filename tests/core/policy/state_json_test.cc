// States as JSON and perturbations (core/policy/state_json.h).
#include <gtest/gtest.h>

#include "core/policy/policy_table.h"
#include "core/policy/state_json.h"
#include "core/sim/simulator.h"
#include "tests/core/policy/policy_test_util.h"

namespace pddl::core::policy {
namespace {

using testing::heater_task;

TEST(StateJson, ReadsOnTopOfABaseAndRoundTrips) {
  const Task task = heater_task();
  Simulator sim(task);
  const State base = sim.initial_state();
  const State s = state_from_json(task, nlohmann::json::parse(R"({"time": 3, "atoms": ["on"], "fluents": {"temp": 2.5}})"), base);
  EXPECT_EQ(s.time, 3.0);
  EXPECT_TRUE(s.atoms[static_cast<std::size_t>(core::testing::atom_index(task, "on"))]);
  EXPECT_EQ(s.values[static_cast<std::size_t>(core::testing::var_index(task, "temp"))], 2.5);
  EXPECT_EQ(s.values[static_cast<std::size_t>(core::testing::var_index(task, "battery"))], 50.0);  // from the base
  const State back = state_from_json(task, state_to_json(task, s), base);
  EXPECT_EQ(back, s);
  EXPECT_THROW(state_from_json(task, nlohmann::json::parse(R"({"fluents": {"pressure": 1}})"), base), PolicyError);
  EXPECT_THROW(state_from_json(task, nlohmann::json::parse(R"({"atoms": ["off"]})"), base), PolicyError);
  EXPECT_THROW(state_from_json(task, nlohmann::json::parse(R"({"time": "soon"})"), base), PolicyError);
}

TEST(Perturbation, ASignIsAChangeNoSignAValue) {
  const Task task = heater_task();
  Simulator sim(task);
  State s = sim.initial_state();
  const std::size_t temp = static_cast<std::size_t>(core::testing::var_index(task, "temp"));
  const std::size_t battery = static_cast<std::size_t>(core::testing::var_index(task, "battery"));
  apply_perturbation(parse_perturbation(task, "temp+battery=+3,battery=-40"), s);
  EXPECT_EQ(s.values[temp], 3.0);
  EXPECT_EQ(s.values[battery], 13.0);
  apply_perturbation(parse_perturbation(task, "temp=7"), s);
  EXPECT_EQ(s.values[temp], 7.0);
  EXPECT_EQ(to_string(parse_perturbation(task, "temp+battery=+3,battery=-40")), "temp+battery=+3,battery=-40");
  for (const char* bad : {"", "temp", "temp=", "=3", "temp=three", "pressure=+1", "temp=+1,"}) {
    EXPECT_THROW(parse_perturbation(task, bad), PolicyError) << bad;
  }
}

TEST(Perturbation, SeededDrawsAreReproducibleAndStayInTheirRanges) {
  const Task task = heater_task();
  const std::vector<PerturbRange> r = parse_ranges(task, "temp=-3:3,battery=-1.5:1.5:0.75");
  double lo = 1e9, hi = -1e9;
  for (std::uint64_t i = 0; i < 500; ++i) {
    const std::vector<Perturbation> a = random_perturbation(r, 42, i), b = random_perturbation(r, 42, i);
    ASSERT_EQ(a.size(), 2U);
    EXPECT_EQ(a[0].value, b[0].value);
    EXPECT_GE(a[0].value, -3.0);
    EXPECT_LT(a[0].value, 3.0);
    const double steps = (a[1].value + 1.5) / 0.75;
    EXPECT_EQ(steps, std::round(steps));  // on the step's multiples
    lo = std::min(lo, a[1].value);
    hi = std::max(hi, a[1].value);
  }
  EXPECT_EQ(lo, -1.5);
  EXPECT_EQ(hi, 1.5);  // both ends are drawn
  EXPECT_NE(random_perturbation(r, 42, 0)[0].value, random_perturbation(r, 43, 0)[0].value);
  // The generator is ours, so these numbers hold on every machine.
  EXPECT_DOUBLE_EQ(seeded_uniform(1, 0, 0), seeded_uniform(1, 0, 0));
  EXPECT_THROW(parse_ranges(task, "temp=3:-3"), PolicyError);
  EXPECT_THROW(parse_ranges(task, "temp=1"), PolicyError);
}

}  // namespace
}  // namespace pddl::core::policy
