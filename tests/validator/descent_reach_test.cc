// Issue #11: why DiNo's powered descent prob_earth17-20 have no plan on the
// planner's 1 s grid, replayed in continuous time by the validator
// (../shared/benchmarks; skipped, saying so, when it is absent).
//
// Everything moves only while `falling` runs (at most 40 s, once), and its
// end needs v < 10 and d_final - 10 < d < d_final. While `thrust` runs,
// dv = (ISP g / M) dM, so v at the end of `falling` depends only on how long
// it lasted (T) and how many seconds it thrusted in all (tau). For T and tau
// fixed, thrusting last keeps the mass, hence v, highest at every instant,
// so it gives the largest d. On the 1 s grid T and tau are whole seconds:
// the thrust's longest duration, (M - M_min) / q, is whole at every tick.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/load/load.h"
#include "validator/check.h"
#include "validator/plan_reader.h"

namespace pddl::validator {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(PDDL_SHARED_DIR) / "benchmarks" / "powered-descent-1d--dino";

std::optional<core::Task> load(const fs::path& problem) {
  DiagnosticSink sink;
  return core::load_task((kDir / "descent.pddl").string(), problem.string(), core::LoadOptions{}, sink);
}

// p20 with d_final far away, so that no schedule crashes and every replay
// runs to the end of `falling` (whose at-end condition then fails). One file
// per test, since ctest runs the tests of this file in parallel processes.
fs::path far_ground() {
  std::ifstream in(kDir / "prob_earth20.pddl");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "(= d_final 2000)";
  std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) s.replace(at, from.size(), "(= d_final 1000000)");
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::path out = fs::path(::testing::TempDir()) / ("descent_far_ground_" + test + ".pddl");
  std::ofstream(out) << s;
  return out;
}

double value(const core::Task& task, const core::State& s, const std::string& name) {
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x)
    if (task.numvar_names[x] == name) return s.values[x];
  ADD_FAILURE() << "no fluent " << name;
  return 0.0;
}

// `falling` for T seconds from 0, and `thrust` over each [from, to).
CheckResult replay(const core::Task& task, int T, const std::vector<std::pair<double, double>>& thrusts) {
  std::string text = "0.000: (falling) [" + std::to_string(T) + "]\n";
  char line[80];
  for (auto [from, to] : thrusts) {
    std::snprintf(line, sizeof line, "%.3f: (thrust) [%.3f]\n", from, to - from);
    text += line;
  }
  DiagnosticSink sink;
  std::optional<Plan> plan = read_plan(text, "descent.plan", sink);
  EXPECT_TRUE(plan) << text;
  if (!plan) return {};
  return check_plan(task, *plan, CheckOptions{}, sink);
}

// On a grid of 0.2 s, p17 lands: fall 16.2 s, thrust 9.2, fall 0.2, thrust 14.4.
TEST(PoweredDescent, Earth17LandsOnAFifthOfASecondGrid) {
  if (!fs::exists(kDir)) GTEST_SKIP() << kDir << " is absent";
  std::optional<core::Task> task = load(kDir / "prob_earth17.pddl");
  ASSERT_TRUE(task);
  CheckResult r = replay(*task, 40, {{16.2, 25.4}, {25.6, 40.0}});
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  EXPECT_NEAR(value(*task, r.final_state, "d"), 1695.006, 0.01);
}

// The largest d any whole-second schedule ends `falling` with while v < 10:
// 1632.13 m (T = 40, thrust the last 24 s), 58 m short of p17's band
// (1690, 1700); p18-p20 need more.
TEST(PoweredDescent, NoWholeSecondScheduleReachesTheEarth17Band) {
  if (!fs::exists(kDir)) GTEST_SKIP() << kDir << " is absent";
  std::optional<core::Task> task = load(far_ground());
  ASSERT_TRUE(task);
  auto end_of = [&](int T, const std::vector<std::pair<double, double>>& thrusts) {
    CheckResult r = replay(*task, T, thrusts);
    EXPECT_NEAR(r.final_state.time, T, 1e-9) << render_text(r.report);
    return std::pair{value(*task, r.final_state, "v"), value(*task, r.final_state, "d")};
  };
  double best = 0.0;
  for (int T = 1; T <= 40; ++T) {
    // The least whole tau with v < 10 (v falls with tau), thrusting last.
    int lo = 0, hi = T + 1;
    while (lo + 1 < hi) {
      int tau = (lo + hi) / 2;
      (end_of(T, {{T - tau, T}}).first < 10 ? hi : lo) = tau;
    }
    if (hi <= T) best = std::max(best, end_of(T, {{T - hi, T}}).second);
  }
  EXPECT_NEAR(best, 1632.128, 0.01);
  EXPECT_LT(best, 1690.0);

  // The exchange argument, on random schedules of 24 thrust seconds in 40:
  // the same v as thrusting last, and no more d.
  auto [v_last, d_last] = end_of(40, {{16, 40}});
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<bool> on(40, false);
    for (int k = 0; k < 24; ++k) on[k] = true;
    std::shuffle(on.begin(), on.end(), rng);
    std::vector<std::pair<double, double>> thrusts;
    for (int t = 0; t < 40; ++t) {
      if (!on[t]) continue;
      if (!thrusts.empty() && thrusts.back().second == t)
        thrusts.back().second = t + 1;
      else
        thrusts.push_back({t, t + 1});
    }
    auto [v, d] = end_of(40, thrusts);
    EXPECT_NEAR(v, v_last, 1e-6);
    EXPECT_LE(d, d_last + 1e-6);
  }
}

// In continuous time too, thrusting last for the least time that ends the
// 40 s of `falling` below 10 m/s (23.560 s, to the millisecond) ends at
// d = 1717 m, short of p18's band (1790, 1800): p18-p20 have no plan at any
// dt (a shorter `falling` reaches less: 1630.6 m at T = 39).
TEST(PoweredDescent, NoScheduleAtAllReachesTheEarth18Band) {
  if (!fs::exists(kDir)) GTEST_SKIP() << kDir << " is absent";
  std::optional<core::Task> task = load(far_ground());
  ASSERT_TRUE(task);
  int lo = 0, hi = 40000;  // thrust milliseconds
  while (lo + 1 < hi) {
    int tau = (lo + hi) / 2;
    CheckResult r = replay(*task, 40, {{40 - tau / 1000.0, 40}});
    (value(*task, r.final_state, "v") < 10 ? hi : lo) = tau;
  }
  EXPECT_EQ(hi, 23560);
  CheckResult r = replay(*task, 40, {{40 - hi / 1000.0, 40}});
  EXPECT_NEAR(value(*task, r.final_state, "d"), 1717.0, 0.5);
}

}  // namespace
}  // namespace pddl::validator
