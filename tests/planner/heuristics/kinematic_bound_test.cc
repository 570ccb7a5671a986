// The kinematic chain read off a task (found on the rover and the cart, not
// found where a step breaks, weaker where a command is not gated), and the
// times it gives: never more than any command sequence needs, and more than
// full speed from the first instant would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <functional>

#include "planner/heuristics/kinematic_bound.h"
#include "tests/planner/cart.h"
#include "tests/planner/heuristics/chain_of.h"
#include "tests/planner/planner_test_util.h"
#include "tests/planner/task_lookup.h"

namespace pddl::planner::testing {
namespace {

TEST(KinematicChain, FoundOnTheRover) {
  core::Task task = load_rover("rover-problem.pddl");
  Found f = rover_chain(task);
  ASSERT_TRUE(f.chain.has_value());
  const KinematicChain& c = *f.chain;
  EXPECT_EQ(task.numvar_names[c.speed.index()], "v");
  EXPECT_EQ(task.numvar_names[c.accel.index()], "a");
  EXPECT_DOUBLE_EQ(c.v_max, 10.0);
  EXPECT_DOUBLE_EQ(c.a_lo, -6.0);
  EXPECT_DOUBLE_EQ(c.a_hi, 4.5);
  EXPECT_DOUBLE_EQ(c.step_up, 1.5);    // accelerate: a += a-step, needs and consumes ready
  EXPECT_DOUBLE_EQ(c.step_down, 1.5);
  EXPECT_DOUBLE_EQ(c.jerk, 1.5);       // automatic braking
  EXPECT_FALSE(c.instant_stop);        // halt and arrest need v <= 0
  EXPECT_TRUE(c.exclusive);            // braking: no commands; entered and left with a := 0
  ASSERT_TRUE(c.has_token);
  EXPECT_EQ(task.atom_names[c.token.index()], "ready");
  EXPECT_EQ(task.numvar_names[c.tick.index()], "next-tick");
  EXPECT_EQ(task.numvar_names[c.clock.index()], "clock");
  EXPECT_DOUBLE_EQ(c.period, 1.0);
}

TEST(KinematicChain, FoundOnTheCart) {
  core::Task task = ground_or_fail(cart("4"), kCartProblem);
  Found f = chain_of(task, "x", "finish", "moving");
  ASSERT_TRUE(f.landmark.has_value());
  ASSERT_TRUE(f.chain.has_value());
  EXPECT_DOUBLE_EQ(f.chain->step_up, 1.0);
  EXPECT_DOUBLE_EQ(f.chain->jerk, 1.0);
  EXPECT_TRUE(f.chain->exclusive);
  EXPECT_TRUE(f.chain->has_token);
}

TEST(KinematicChain, NotFoundWhenAStepBreaks) {
  const std::pair<const char*, const char*> edits[] = {
      // The goal does not need rest.
      {"(= (v) 0) (= (a) 0) (>= (x) GOAL)", "(= (a) 0) (>= (x) GOAL)"},
      // Progress is not at the rate of one fluent.
      {"(increase (x) (* #t (v)))", "(increase (x) (* #t (* 2 (v))))"},
      // Speed at the rate of something other than one fluent.
      {"(increase (v) (* #t (a)))", "(increase (v) (* #t (+ (a) 1)))"},
      // Cooling entered while moving: later stretches need not start at rest.
      {"(and (braking) (<= (v) 0))", "(and (braking) (<= (v) 1))"},
      // A process raises the acceleration.
      {"(decrease (a) (* #t 1))", "(increase (a) (* #t 1))"},
  };
  for (auto [from, to] : edits) {
    std::string domain = edited(kCartTemplate, from, to);
    domain = edited(domain, "GOAL", "4");
    domain = edited(domain, "DEADLINE", "16");
    core::Task task = ground_or_fail(domain, kCartProblem);
    EXPECT_FALSE(chain_of(task, "x", "finish", "moving").chain.has_value()) << to;
  }
}

TEST(KinematicChain, UngatedCommandsOnlyWeakenIt) {
  // faster without the token: the acceleration may jump to its bound at once.
  core::Task task = ground_or_fail(edited(cart("4"), "(and (moving) (ready) (<= (+ (a) 1) 1))",
                                          "(and (moving) (<= (+ (a) 1) 1))"),
                                   kCartProblem);
  Found f = chain_of(task, "x", "finish", "moving");
  ASSERT_TRUE(f.chain.has_value());
  EXPECT_TRUE(std::isinf(f.chain->step_up));
  EXPECT_DOUBLE_EQ(f.chain->step_down, 1.0);
  // A tick every 2 s: the token's period.
  core::Task slow = ground_or_fail(edited(cart("4"), "(increase (next-tick) 1)", "(increase (next-tick) 2)"),
                                   kCartProblem);
  Found g = chain_of(slow, "x", "finish", "moving");
  ASSERT_TRUE(g.chain.has_value());
  EXPECT_DOUBLE_EQ(g.chain->period, 2.0);
}

// Every rest-to-rest command sequence of the rover's running mode, exactly
// integrated second by second: a changes by at most 1.5 per second within
// [-4.5, 4.5], v stays within [0, 10], halt stops the rover when v reaches 0
// while a < 0. `report(length, time)` sees each stretch that ends at rest.
void enumerate_stretches(double v, double a, double d, double t, int depth,
                         const std::function<void(double, double)>& report) {
  if (depth == 0) return;
  for (double step : {-1.5, 0.0, 1.5}) {
    const double na = a + step;
    if (na > 4.5 + 1e-9 || na < -4.5 - 1e-9) continue;
    if (na < 0 && v + na <= 0) {  // stops within this second
      const double stop = -v / na;
      if (d + v * stop + 0.5 * na * stop * stop > 0) report(d + v * stop + 0.5 * na * stop * stop, t + stop);
      continue;
    }
    const double nv = v + na;
    if (nv > 10.0 + 1e-9) continue;
    enumerate_stretches(nv, na, d + v + 0.5 * na, t + 1.0, depth - 1, report);
  }
}

TEST(KinematicBound, RestToRestTimeBoundsEveryCommandSequence) {
  KinematicBound bound = rover_bound(load_rover("rover-problem.pddl"));
  int stretches = 0;
  double slack = 1e9;
  enumerate_stretches(0.0, 0.0, 0.0, 0.0, 11, [&](double length, double time) {
    ++stretches;
    const double lb = bound.rest_time(length);
    EXPECT_LE(lb, time + 1e-9) << length << " cm in " << time << " s";
    slack = std::min(slack, time - lb);
  });
  EXPECT_GT(stretches, 1000);
  // Tight somewhere: some sequence is within a second of the bound.
  EXPECT_LT(slack, 1.0);
}

// From every moving lattice point (v a multiple of 1.5, a of 1.5), no
// command sequence comes to rest in less than the least stopping distance.
TEST(KinematicBound, NoCommandSequenceStopsShorterThanTheLeastStoppingDistance) {
  core::Task task = load_rover("rover-problem.pddl");
  KinematicBound bound = rover_bound(task);
  core::State s;
  s.values = task.initial_values;
  s.atoms.assign(task.atom_names.size(), false);
  auto atom = [&](const char* n) {
    return static_cast<std::size_t>(std::find(task.atom_names.begin(), task.atom_names.end(), n) - task.atom_names.begin());
  };
  s.atoms[atom("running")] = true;
  s.atoms[atom("ready")] = true;
  const std::size_t v_at = var(task, "v").index(), a_at = var(task, "a").index();
  int checked = 0;
  double tightest = 0.0;
  for (int vi = 1; vi <= 6; ++vi)
    for (int ai = -3; ai <= 3; ++ai) {
      const double v = 1.5 * vi, a = 1.5 * ai;
      if (v + a > 10.0) continue;
      s.values[v_at] = v;
      s.values[a_at] = a;
      const double lb = bound.least_stop(s);
      double least = 1e9;
      enumerate_stretches(v, a, 0.0, 0.0, 9, [&](double length, double) { least = std::min(least, length); });
      if (least >= 1e9) continue;
      ++checked;
      EXPECT_LE(lb, least + 1e-9) << "v " << v << " a " << a;
      tightest = std::max(tightest, lb / least);
    }
  EXPECT_GT(checked, 20);
  EXPECT_GT(tightest, 0.8);  // and close somewhere
}

// At an instant whose command token is spent, a stays for that second: no
// sequence that keeps it comes to rest having covered l earlier than the
// current stretch's table says, and the table is later than with the token.
TEST(KinematicBound, ASpentTokenKeepsTheAccelerationForASecond) {
  core::Task task = load_rover("rover-problem.pddl");
  KinematicBound bound = rover_bound(task);
  core::State s = initial(task);
  s.atoms[atom(task, "stopped").index()] = false;
  s.atoms[atom(task, "running").index()] = true;
  s.time = 10.0;
  const std::size_t v_at = var(task, "v").index(), a_at = var(task, "a").index(), ready = atom(task, "ready").index();
  int checked = 0;
  double later = 0.0;
  for (int vi = 0; vi <= 5; ++vi) {
    // At rest with a = 0 too: it waits a second, then may go (the
    // exhaustive Optimality.* on the cart caught a table that never went).
    const double v = 1.5 * vi, a = vi == 0 ? 0.0 : 1.5;
    s.values[v_at] = v;
    s.values[a_at] = a;
    s.atoms[ready] = true;
    const std::vector<double> free = bound.current_times(s);
    s.atoms[ready] = false;
    const std::vector<double> spent = bound.current_times(s);
    // Keep a for the first second, then every sequence.
    enumerate_stretches(v + a, a, v + 0.5 * a, 1.0, 8, [&](double length, double time) {
      const std::size_t j = std::min(spent.size() - 1, static_cast<std::size_t>(std::floor(length / bound.grid())));
      EXPECT_LE(spent[j], time + 1e-9) << "v " << v << ", " << length << " cm in " << time << " s";
      ++checked;
    });
    for (std::size_t j = 0; j < spent.size(); ++j) {
      EXPECT_GE(spent[j], free[j] - 1e-9);
      if (std::isfinite(spent[j])) later = std::max(later, spent[j] - free[j]);
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(later, 0.1);
}

TEST(KinematicBound, TheRoversStretchesTakeLongerThanFullSpeedWould) {
  KinematicBound bound = rover_bound(load_rover("rover-problem.pddl"));
  // The optimal plan's last stretch: 49.5 cm from the restart at 25.9 s to
  // rest (halt) at 34.0 s. Full speed at once would take 4.95 s.
  const double last = bound.rest_time(49.5);
  EXPECT_LE(last, 34.0 - 25.909);
  EXPECT_GT(last, 7.5);
  // Its first stretch: 150.8 cm in 19.91 s (to the arrest), 15.1 s at full speed.
  const double first = bound.rest_time(150.78);
  EXPECT_LE(first, 19.908);
  EXPECT_GT(first, 17.0);
}

TEST(KinematicBound, TheLatticeCapsTheRoverSpeedAtNineUnlessAnEventMovesTheAcceleration) {
  core::Task task = load_rover("rover-problem.pddl");
  EXPECT_TRUE(rover_chain(task).chain->lattice_safe);
  EXPECT_DOUBLE_EQ(rover_bound(task).speed_cap(0.0, 0.0), 9.0);
  // Off the lattice at the start: no cap beyond v-max.
  EXPECT_DOUBLE_EQ(rover_bound(task).speed_cap(0.5, 0.0), 10.0);

  // An event that sets a := 0 while the rover moves, outside braking, puts
  // v off the lattice: the chain stays, the cap goes.
  std::ifstream in(PDDL_SOURCE_DIR "/domains/rover-domain.pddl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string coast =
      "  (:event coast :parameters () :precondition (and (running) (>= (a) 4.5) (>= (s) 100))\n"
      "    :effect (assign (a) 0))\n)";
  text.replace(text.rfind(')'), 1, coast);
  const std::string path = ::testing::TempDir() + "/rover-coast.pddl";
  std::ofstream(path) << text;
  core::Task edited = load_rover("rover-problem.pddl", path);
  Found g = rover_chain(edited);
  ASSERT_TRUE(g.chain.has_value());
  EXPECT_FALSE(g.chain->lattice_safe);
  EXPECT_DOUBLE_EQ(KinematicBound(*g.chain, 1.0, g.landmark->gain).speed_cap(0.0, 0.0), 10.0);
}

}  // namespace
}  // namespace pddl::planner::testing
