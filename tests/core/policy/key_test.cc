// The canonical key of a state on the grid (core/policy/grid.h) and its
// packing (key_packer.h): what the planner and the validator must agree on.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/policy/grid.h"
#include "core/policy/key_packer.h"
#include "core/sim/simulator.h"
#include "tests/core/policy/policy_test_util.h"

namespace pddl::core::policy {
namespace {

using testing::heater_grid;
using testing::heater_task;

std::size_t var(const Task& t, const char* name) { return static_cast<std::size_t>(core::testing::var_index(t, name)); }

TEST(KeyPacker, RoundTripsAndWidensWhereAValueDoesNotFit) {
  KeyPacker p(3);
  const Fields a{0, 1, 0}, b{-5, 70000, 3}, c{1LL << 40, -(1LL << 40), 0};
  for (const Fields& k : {a, b, c}) {
    if (!p.fits(k)) {
      EXPECT_TRUE(p.widen_for(k));
    }
    ASSERT_TRUE(p.fits(k));
    std::vector<std::uint64_t> w(p.words());
    p.pack(k, w.data());
    Fields back;
    p.unpack(w.data(), back);
    EXPECT_EQ(back, k);
  }
  // Widening keeps room, so that a growing field is widened a few times only.
  KeyPacker q(1);
  int widenings = 0;
  for (std::int64_t v = 0; v < 100000; v += 7) widenings += q.widen_for({v}) ? 1 : 0;
  EXPECT_LE(widenings, 18);
}

TEST(KeyPacker, PackedWordsSortAsTheirFields) {
  // The table's binary search and its "equal but for the last fields" scan
  // rely on word order being field order.
  std::mt19937_64 rng(7);
  std::vector<Fields> keys;
  for (int i = 0; i < 400; ++i) {
    keys.push_back({static_cast<std::int64_t>(rng() % 5), static_cast<std::int64_t>(rng() % 3) - 1,
                    static_cast<std::int64_t>(rng() % 100000) - 50000, static_cast<std::int64_t>(rng() % 2)});
  }
  Fields lo(4, INT64_MAX), hi(4, INT64_MIN);
  for (const Fields& k : keys) {
    for (int f = 0; f < 4; ++f) {
      lo[f] = std::min(lo[f], k[f]);
      hi[f] = std::max(hi[f], k[f]);
    }
  }
  const KeyPacker p = KeyPacker::for_ranges(lo, hi);
  auto packed = [&](const Fields& k) {
    std::vector<std::uint64_t> w(p.words());
    p.pack(k, w.data());
    return w;
  };
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    EXPECT_EQ(keys[i] < keys[i + 1], packed(keys[i]) < packed(keys[i + 1])) << i;
  }
}

TEST(GridKey, SnapsToTheNearestCellAndSaysByHowMuch) {
  const Task task = heater_task();
  const GridSpec spec = heater_grid(task, 0.01);
  Simulator sim(task);
  State s = sim.initial_state();
  s.values[var(task, "battery")] = 10.0;  // not safe at t=0 (needs 0 + 1 * 20)
  Fields k1, k2;
  s.values[var(task, "temp")] = 1.2341;
  ASSERT_TRUE(key_of(spec, s, false, k1));
  s.values[var(task, "temp")] = 1.2349;
  ASSERT_TRUE(key_of(spec, s, false, k2));
  EXPECT_EQ(k1, k2);  // one cell: 1.23
  const std::vector<double> off = cell_offsets(spec, s);
  EXPECT_NEAR(off[0], 0.0049, 1e-9);
  s.values[var(task, "temp")] = 1.2351;
  ASSERT_TRUE(key_of(spec, s, false, k2));
  EXPECT_NE(k1, k2);  // the next cell: 1.24
}

TEST(GridKey, ASafeFluentIsOneCellWhateverItsValue) {
  // Past its safe level the battery can no longer fail its test before the
  // deadline, so every value there has the same cost to go: one key.
  const Task task = heater_task();
  const GridSpec spec = heater_grid(task);
  Simulator sim(task);
  State s = sim.initial_state();
  Fields a, b, c;
  const std::size_t battery = var(task, "battery");
  s.values[battery] = 50.0;
  key_of(spec, s, false, a);
  s.values[battery] = 20.5;  // still >= 0 + 1 * (20 - 0)
  key_of(spec, s, false, b);
  s.values[battery] = 19.5;  // not safe: keyed by its value
  key_of(spec, s, false, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(b, c);
  s.time = 5.0;  // later, less is safe
  key_of(spec, s, false, c);
  std::size_t slot = 0;
  while (spec.fluents[slot].name != "battery") ++slot;
  EXPECT_EQ(c[spec.fluent_field() + 2 * slot], static_cast<std::int64_t>(FluentStatus::SAFE));
}

TEST(GridKey, GoalTimeFiredEventsAndAtomsAreInTheKey) {
  const Task task = heater_task();
  const GridSpec spec = heater_grid(task);
  Simulator sim(task);
  State s = sim.initial_state();
  Fields base, k;
  key_of(spec, s, false, base);
  key_of(spec, s, true, k);
  EXPECT_NE(base, k);
  State t = s;
  t.time = 1.0;
  t.values[var(task, "clock")] = 1.0;
  key_of(spec, t, false, k);
  EXPECT_NE(base, k);
  t = s;
  t.fired_now.push_back(EventId(0));
  key_of(spec, t, false, k);
  EXPECT_NE(base, k);
  t = s;
  t.atoms[0] = !t.atoms[0];
  key_of(spec, t, false, k);
  EXPECT_NE(base, k);
  // The clock is keyed by the time; a state whose clock disagrees is refused.
  EXPECT_EQ(clock_mismatch(spec, s), -1);
  t = s;
  t.values[var(task, "clock")] = 0.5;
  EXPECT_EQ(clock_mismatch(spec, t), 0);
}

TEST(GoalReading, VALCountsAGoalOnlyAtAHappening) {
  EXPECT_TRUE(goal_counts(GoalReading::AT_HAPPENING, Arrival::SNAP));
  EXPECT_TRUE(goal_counts(GoalReading::AT_HAPPENING, Arrival::START));
  EXPECT_TRUE(goal_counts(GoalReading::AT_HAPPENING, Arrival::WAIT_ENDING_ACTION));
  EXPECT_FALSE(goal_counts(GoalReading::AT_HAPPENING, Arrival::WAIT));
  EXPECT_TRUE(goal_counts(GoalReading::ANY, Arrival::WAIT));
}

}  // namespace
}  // namespace pddl::core::policy
