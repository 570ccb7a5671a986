// [TrajectoryCost] (planner/heuristics/stretch_cost.h) on the rover: the
// least cost of a stretch the tables give is never more than the exactly
// integrated cost of any of the rover's command sequences, from rest and
// from moving lattice points, ended by a halt or by braking; and close to
// one of them. The braking entry is read off the task as it should be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "planner/heuristics/stretch_cost.h"
#include "tests/planner/cart.h"
#include "tests/planner/heuristics/chain_of.h"

namespace pddl::planner::testing {
namespace {

// The rover's cost rate (MODEL.md): (gs + engine-power(v, a))^2 / (t-max - t).
double engine(double v, double a) {
  const double V = v / 100.0, A = a / 100.0;
  return (0.5 * 0.1 * V * V * 1.0 * 1.0 + 71.73 * (3.8 * 0.8 + A)) * V;
}
double rate(double v, double a, double t) {
  const double p = 25.0 + engine(v, a);
  return p * p / (60.0 - t);
}
// Composite Simpson over [t, t + span] of the rate along v(u), a(u).
double integrate(const std::function<double(double)>& v, const std::function<double(double)>& a, double t,
                 double span) {
  const int n = 64;
  const double h = span / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double u = i * h;
    const double w = i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0;
    sum += w * rate(std::max(0.0, v(u)), a(u), t + u);
  }
  return sum * h / 3.0;
}

// Per slice of 0.25 s up to t-max = 60, a lower bound on the rate at speed
// v: a >= -6 (the box) and t no earlier than the slice. It is convex and
// increasing in v; the vertices (v_{i+1}, f(v_i)) stay under it.
RateHull rover_hull(double a, int k) {
  RateHull h{{0.0, rate(0.0, -6.0, 0.25 * k)}};  // at rest: the least rate of any state
  for (int i = 0; i < 1000; ++i) h.emplace_back(0.01 * (i + 1), rate(0.01 * i, a, 0.25 * k));
  return h;
}
std::vector<RateHull> rover_hulls() {
  std::vector<RateHull> out;
  for (int k = 0; k < 240; ++k) out.push_back(rover_hull(-6.0, k));
  return out;
}
// The same per acceleration of the lattice, -6 to 4.5.
std::vector<std::vector<RateHull>> rover_accel_hulls() {
  std::vector<std::vector<RateHull>> out(240);
  for (int k = 0; k < 240; ++k)
    for (int ai = -4; ai <= 3; ++ai) out[static_cast<std::size_t>(k)].push_back(rover_hull(1.5 * ai, k));
  return out;
}

struct Ending {
  double length, cost;
  bool braked;
  double waited = 0.0;  // a halt: the cost of waiting at rest for the next decision instant
};

// Every command sequence from (v, a) at time t, depth seconds deep: a
// changes by at most 1.5 per second within [-4.5, 4.5], v stays within
// [0, 10]; a halt stops the rover when v reaches 0 while a < 0, and at any
// instant and half-way through any second the rover may switch into
// braking (a := 0, a' = -1.5) to rest. Costs exactly integrated.
void enumerate(double v, double a, double d, double t, double cost, int depth, std::vector<Ending>& out,
               bool command_now = true) {
  auto brake_from = [&](double v0, double d0, double t0, double c0) {
    if (v0 <= 0) return;
    const double stop = std::sqrt(2.0 * v0 / 1.5);
    const double c = integrate([&](double u) { return v0 - 0.75 * u * u; }, [&](double u) { return -1.5 * u; }, t0, stop);
    out.push_back({d0 + v0 * stop - 0.25 * stop * stop * stop, c0 + c, true});
  };
  brake_from(v, d, t, cost);
  if (depth == 0) return;
  for (double step : {-1.5, 0.0, 1.5}) {
    if (!command_now && step != 0.0) continue;  // the token is spent: a stays for this second
    const double na = a + step;
    if (na > 4.5 + 1e-9 || na < -4.5 - 1e-9) continue;
    auto speed = [&](double u) { return v + na * u; };
    auto accel = [&](double) { return na; };
    if (na < 0 && v + na <= 0) {  // stops within this second: a halt
      const double stop = -v / na;
      if (stop > 0) {
        const double c = cost + integrate(speed, accel, t, stop);
        const double wait = integrate([](double) { return 0.0; }, [](double) { return 0.0; }, t + stop, 1.0 - stop);
        out.push_back({d + v * stop + 0.5 * na * stop * stop, c, false, c + wait});
      }
      continue;
    }
    const double nv = v + na;
    if (nv > 9.0 + 1e-9) continue;  // 10.5 and more break v <= 10 within the second
    if (v + 0.5 * na <= 10.0) brake_from(v + 0.5 * na, d + 0.5 * v + 0.125 * na, t + 0.5, cost + integrate(speed, accel, t, 0.5));
    enumerate(nv, na, d + v + 0.5 * na, t + 1.0, cost + integrate(speed, accel, t, 1.0), depth - 1, out);
  }
}

// The rover's kinematic bound with the test's hulls, and three readings
// of the braking entry: none known; braking from the start and only
// braking into the dwell; never braking.
struct RoverTables {
  core::Task task = load_rover("rover-problem.pddl");
  KinematicBound kin = rover_bound(task);
  static constexpr double kCell = 0.5;
  static constexpr std::size_t kCells = 321;  // 160 cm
  static BrakingEntry entry(double threshold, bool only_braking) {
    BrakingEntry b;
    b.known = true;
    b.threshold = threshold;
    b.dwell_after_braking = only_braking;
    return b;
  }
  StretchCost cost{kin, 0.25, rover_hulls(), {}, kCell, kCells, BrakingEntry{}};
  StretchCost braking{kin, 0.25, rover_hulls(), {}, kCell, kCells, entry(0.0, true)};
  StretchCost never{kin, 0.25, rover_hulls(), {}, kCell, kCells, entry(1e9, false)};
  StretchCost per_accel{kin, 0.25, rover_hulls(), rover_accel_hulls(), kCell, kCells, entry(1e9, false)};
};

std::size_t cell_of(double length) {
  return std::min(RoverTables::kCells - 1, static_cast<std::size_t>(std::floor(length / RoverTables::kCell)));
}

TEST(StretchCost, NoStretchFromRestCostsLessThanItsTable) {
  RoverTables s;
  ASSERT_TRUE(s.cost.usable());
  for (double t0 : {0.0, 26.0}) {
    std::vector<Ending> ends;
    enumerate(0.0, 0.0, 0.0, t0, 0.0, 11, ends);
    ASSERT_GT(ends.size(), 10000u);
    std::vector<double> any, goal, braked, none, exact;
    s.per_accel.from_rest(t0, After::kDwell, exact);  // never braking, the rate per acceleration
    s.cost.from_rest(t0, After::kDwell, any);       // braking or halting, at any moment
    s.cost.from_rest(t0, After::kGoal, goal);       // a halt waits for the next instant
    s.braking.from_rest(t0, After::kDwell, braked);  // it must brake
    s.never.from_rest(t0, After::kDwell, none);      // it never brakes
    double tightest = 1e9, closest = 1e9;
    for (const Ending& e : ends) {
      const std::size_t j = cell_of(e.length);
      EXPECT_LE(any[j], e.cost + 1e-6) << t0 << " s, " << e.length << " cm";
      EXPECT_GE(exact[j], none[j] - 1e-6);
      if (e.braked) {
        EXPECT_LE(braked[j], e.cost + 1e-6) << t0 << " s, " << e.length << " cm";
        EXPECT_LE(goal[j], e.cost + 1e-6) << t0 << " s, " << e.length << " cm";
      } else {
        EXPECT_LE(none[j], e.cost + 1e-6) << t0 << " s, " << e.length << " cm";
        EXPECT_LE(exact[j], e.cost + 1e-6) << t0 << " s, " << e.length << " cm";
        EXPECT_LE(goal[j], e.waited + 1e-6) << t0 << " s, " << e.length << " cm";
      }
      if (!e.braked && e.length > 20) {
        tightest = std::min(tightest, (e.cost - none[j]) / e.cost);
        closest = std::min(closest, (e.cost - exact[j]) / e.cost);
      }
    }
    // Close to some halting sequence: within 3% (the sub-steps, the speed
    // grid and the a >= -6 box), within 2% with the rate per acceleration.
    EXPECT_LT(tightest, 0.03) << t0;
    EXPECT_LT(closest, 0.02) << t0;
  }
}

TEST(StretchCost, NoStretchFromAMovingLatticePointCostsLessThanItsTable) {
  RoverTables s;
  core::State st = initial(s.task);
  st.atoms[atom(s.task, "stopped").index()] = false;
  st.atoms[atom(s.task, "running").index()] = true;
  const std::size_t v_at = var(s.task, "v").index(), a_at = var(s.task, "a").index();
  int checked = 0;
  for (int vi = 1; vi <= 6; ++vi)
    for (int ai = -2; ai <= 2; ++ai) {
      const double v = 1.5 * vi, a = 1.5 * ai;
      if (v + a > 9.0 || v + a < 0.0) continue;
      st.values[v_at] = v;
      st.values[a_at] = a;
      std::vector<double> table;
      ASSERT_TRUE(s.cost.current(st, 10.0, After::kDwell, table));
      std::vector<Ending> ends;
      enumerate(v, a, 0.0, 10.0, 0.0, 6, ends);
      for (const Ending& e : ends) {
        EXPECT_LE(table[cell_of(e.length)], e.cost + 1e-6) << "v " << v << " a " << a << ", " << e.length << " cm";
        ++checked;
      }
    }
  EXPECT_GT(checked, 1000);
  // The token spent at this instant: a stays for a second. Never above those
  // sequences, and above the table that allows a command now somewhere.
  st.atoms[atom(s.task, "ready").index()] = false;
  double raised = 0.0;
  for (int vi = 1; vi <= 6; ++vi) {
    const double v = 1.5 * vi, a = 1.5;
    if (v + a > 9.0) continue;
    st.values[v_at] = v;
    st.values[a_at] = a;
    std::vector<double> spent, free;
    ASSERT_TRUE(s.cost.current(st, 10.0, After::kDwell, spent));
    st.atoms[atom(s.task, "ready").index()] = true;
    ASSERT_TRUE(s.cost.current(st, 10.0, After::kDwell, free));
    st.atoms[atom(s.task, "ready").index()] = false;
    std::vector<Ending> ends;
    enumerate(v, a, 0.0, 10.0, 0.0, 6, ends, false);
    for (const Ending& e : ends) EXPECT_LE(spent[cell_of(e.length)], e.cost + 1e-6) << "v " << v << ", " << e.length << " cm";
    for (std::size_t j = 0; j < spent.size(); ++j) {
      EXPECT_GE(spent[j], free[j] - 1e-6);
      if (std::isfinite(spent[j])) raised = std::max(raised, spent[j] - free[j]);
    }
  }
  EXPECT_GT(raised, 1.0);
  st.atoms[atom(s.task, "ready").index()] = true;
  // Off an instant while moving: nothing is claimed.
  std::vector<double> table;
  st.values[v_at] = 4.5;
  EXPECT_FALSE(s.cost.current(st, 10.5, After::kDwell, table));
}

TEST(StretchCost, TheBrakingEntryIsReadOffTheTask) {
  core::Task rover = load_rover("rover-problem.pddl");
  Found f = rover_chain(rover);
  ASSERT_TRUE(f.chain && f.landmark);
  BrakingEntry b = read_braking_entry(rover, *f.chain, *f.landmark);
  EXPECT_TRUE(b.known);
  EXPECT_DOUBLE_EQ(b.threshold, 130.0);  // max-distance: s >= d-max
  EXPECT_DOUBLE_EQ(b.after_reset, 0.0);  // restart: s := 0
  EXPECT_TRUE(b.dwell_after_braking);    // arrest needs braking

  // The cart, and edits that take each fact away.
  auto cart_entry = [](const std::string& domain) {
    core::Task task = ground_or_fail(edited(edited(domain, "GOAL", "4"), "DEADLINE", "16"), kCartProblem);
    Found g = chain_of(task, "x", "finish", "moving");
    if (!g.chain || !g.landmark) throw std::runtime_error("no chain on the edited cart");
    return read_braking_entry(task, *g.chain, *g.landmark);
  };
  BrakingEntry cart = cart_entry(kCartTemplate);
  EXPECT_TRUE(cart.known);
  EXPECT_DOUBLE_EQ(cart.threshold, 3.0);
  EXPECT_TRUE(cart.dwell_after_braking);
  // A brake the driver can pull at any distance: no threshold.
  BrakingEntry anytime = cart_entry(edited(kCartTemplate, "(:action finish",
                                           "(:action pull :parameters () :precondition (moving)\n"
                                           "    :effect (and (not (moving)) (braking) (assign (a) 0)))\n"
                                           "  (:action finish"));
  EXPECT_FALSE(anytime.known);
  // Cooling entered from rest in the moving mode too: a stretch before a
  // dwell need not brake.
  BrakingEntry halted = cart_entry(edited(kCartTemplate, "(:event cooled",
                                          "(:event stall :parameters () :precondition (and (moving) (<= (v) 0) (>= (s) 3))\n"
                                          "    :effect (and (not (moving)) (cooling) (assign (v) 0) (assign (a) 0) (assign (tc) 0)))\n"
                                          "  (:event cooled"));
  EXPECT_TRUE(halted.known);
  EXPECT_FALSE(halted.dwell_after_braking);

  // [BrakesAtTheThreshold] max-distance and overheat are events needing
  // only the mode every command needs and s >= K.
  EXPECT_TRUE(b.at_threshold);
  EXPECT_TRUE(cart.at_threshold);
  // An overheat that also needs `ready` may wait for the next token.
  BrakingEntry waits = cart_entry(edited(kCartTemplate, "(and (moving) (>= (s) 3))", "(and (moving) (ready) (>= (s) 3))"));
  EXPECT_TRUE(waits.known);
  EXPECT_FALSE(waits.at_threshold);
  // A stop that leaves `moving` while still rolling: the mode may be gone at K.
  BrakingEntry coast = cart_entry(edited(kCartTemplate, "(:action finish",
                                         "(:action coast :parameters () :precondition (moving)\n"
                                         "    :effect (and (not (moving)) (parked)))\n"
                                         "  (:action finish"));
  EXPECT_FALSE(coast.at_threshold);
}

// [BrakesAtTheThreshold] Every command sequence from rest that brakes the
// moment it has covered K (here 20 cm, so that 10 s of commands reach it
// every way) costs no less than its table, and the full stretch of the
// rover's plan (to 130 cm at 9 cm/s, then braking) is costed within 3% of
// its exact cost, against 4% below it when braking may start anywhere.
TEST(StretchCost, AStretchThatBrakesAtTheThresholdCostsNoLessThanItsTable) {
  RoverTables s;
  BrakingEntry at = RoverTables::entry(20.0, true);
  at.at_threshold = true;
  StretchCost table{s.kin, 0.25, rover_hulls(), rover_accel_hulls(), RoverTables::kCell, RoverTables::kCells, at};
  ASSERT_TRUE(table.usable());
  for (double t0 : {0.0, 26.0}) {
    std::vector<double> w;
    table.from_rest(t0, After::kDwell, w);
    int runs = 0;
    // Depth-first over one command a second; the motion integrated in
    // small steps, braking from the speed at the step where d reaches K.
    std::function<void(double, double, double, double, double, int)> go = [&](double v, double a, double d, double t,
                                                                             double cost, int depth) {
      if (depth == 0) return;
      for (double step : {-1.5, 0.0, 1.5}) {
        const double na = a + step;
        if (na > 4.5 + 1e-9 || na < -4.5 - 1e-9) continue;
        double vv = v, dd = d, c = cost;
        const int n = 200;
        const double h = 1.0 / n;
        bool over = false, halted = false;
        for (int i = 0; i < n && !over && !halted; ++i) {
          const double nv = vv + na * h;
          if (nv > 10.0) { over = true; break; }
          if (nv <= 0 && na < 0) {  // a halt
            halted = true;
            break;
          }
          const double nd = dd + vv * h + 0.5 * na * h * h;
          if (nd >= 20.0) {  // K reached within this step: brake from here
            const double u = std::max(0.0, vv + na * h * (20.0 - dd) / std::max(nd - dd, 1e-12));
            const double tk = t + i * h;
            c += integrate([&](double x) { return vv + na * x; }, [&](double) { return na; }, tk, h * (20.0 - dd) / std::max(nd - dd, 1e-12));
            const double stop = std::sqrt(2.0 * u / 1.5);
            c += integrate([&](double x) { return u - 0.75 * x * x; }, [&](double x) { return -1.5 * x; }, tk, stop);
            const double length = 20.0 + braking_distance(u, 1.5);
            ++runs;
            EXPECT_LE(w[cell_of(length)], c + 1e-6) << t0 << " s, " << length << " cm";
            over = true;
            break;
          }
          c += integrate([&](double x) { return vv + na * x; }, [&](double) { return na; }, t + i * h, h);
          vv = nv;
          dd = nd;
        }
        if (over) continue;
        if (halted) continue;  // a stretch that halts short of K goes on from rest: not enumerated
        go(vv, na, dd, t + 1.0, c, depth - 1);
      }
    };
    go(0.0, 0.0, 0.0, t0, 0.0, 10);
    EXPECT_GT(runs, 1000) << t0;
  }
  // The plan's full stretch: a = 1.5, 3, 3, 1.5 for a second each, then 9
  // cm/s to 130 cm, then braking (150.78 cm).
  BrakingEntry full = RoverTables::entry(130.0, true), anywhere = full;
  full.at_threshold = true;
  StretchCost with{s.kin, 0.25, rover_hulls(), rover_accel_hulls(), RoverTables::kCell, RoverTables::kCells, full};
  StretchCost without{s.kin, 0.25, rover_hulls(), rover_accel_hulls(), RoverTables::kCell, RoverTables::kCells, anywhere};
  double cost = 0.0, v = 0.0, d = 0.0, t = 0.0;
  for (double a : {1.5, 3.0, 3.0, 1.5}) {
    const double v0 = v;
    cost += integrate([&](double x) { return v0 + a * x; }, [&](double) { return a; }, t, 1.0);
    d += v0 + 0.5 * a;
    v += a;
    t += 1.0;
  }
  const double cruise = (130.0 - d) / 9.0;
  cost += integrate([](double) { return 9.0; }, [](double) { return 0.0; }, t, cruise);
  cost += integrate([](double x) { return 9.0 - 0.75 * x * x; }, [](double x) { return -1.5 * x; }, t + cruise, std::sqrt(12.0));
  std::vector<double> tight, loose;
  with.from_rest(0.0, After::kDwell, tight);
  without.from_rest(0.0, After::kDwell, loose);
  const std::size_t j = cell_of(130.0 + braking_distance(9.0, 1.5));
  EXPECT_LE(tight[j], cost + 1e-6);
  EXPECT_GT(tight[j], 0.97 * cost);
  EXPECT_LT(loose[j], 0.97 * cost);
}

}  // namespace
}  // namespace pddl::planner::testing
