// The small tasks of the search tests, each with a horizon short enough to
// enumerate exhaustively (planner_test_util.h): one for each kind of metric
// (total-time, total-cost, a process-accumulated fluent) and for the rules
// of time (timed_tasks.h). Shared by the optimality, bounded and HDA* tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/planner/cart.h"
#include "tests/planner/shuttle.h"
#include "tests/planner/timed_tasks.h"

namespace pddl::planner::testing {

// Filling a tank: boosting the pump doubles the rate; too much overflows.
inline const char* kTankDomain = R"(
(define (domain tank)
  (:requirements :fluents :negative-preconditions :processes :events)
  (:predicates (pump-on) (boosted))
  (:functions (level) (rate))
  (:action start-pump :parameters () :precondition (not (pump-on)) :effect (pump-on))
  (:action stop-pump :parameters () :precondition (pump-on) :effect (not (pump-on)))
  (:action boost :parameters () :precondition (not (boosted))
    :effect (and (boosted) (assign (rate) 2)))
  (:process fill :parameters () :precondition (pump-on)
    :effect (increase (level) (* #t (rate))))
  (:event overflow :parameters () :precondition (> (level) 12)
    :effect (assign (level) 0)))
)";

inline const char* kTankProblem = R"(
(define (problem fill) (:domain tank)
  (:init (= (level) 0) (= (rate) 1))
  (:goal (and (>= (level) 9) (not (pump-on))))
  (:metric minimize (total-time)))
)";

// Getting to b: driving is cheap but takes time; flying costs 10.
inline const char* kDeliverDomain = R"(
(define (domain deliver)
  (:requirements :fluents :negative-preconditions :processes :action-costs)
  (:predicates (driving) (at-b))
  (:functions (pos) (total-cost))
  (:action drive :parameters () :precondition (and (not (driving)) (not (at-b)))
    :effect (and (driving) (increase (total-cost) 1)))
  (:action fly :parameters () :precondition (not (at-b))
    :effect (and (at-b) (increase (total-cost) 10)))
  (:action arrive :parameters () :precondition (and (driving) (>= (pos) 5))
    :effect (and (at-b) (not (driving)) (increase (total-cost) 1)))
  (:process move :parameters () :precondition (driving)
    :effect (increase (pos) (* #t 1))))
)";

inline const char* kDeliverProblem = R"(
(define (problem go) (:domain deliver)
  (:init (= (pos) 0) (= (total-cost) 0))
  (:goal (at-b))
  (:metric minimize (total-cost)))
)";

// Driving 6 m: energy accrues at 1 + v^2 while moving and 1 while idle.
inline const char* kDriveDomain = R"(
(define (domain drive)
  (:requirements :fluents :processes)
  (:predicates (done))
  (:functions (x) (v) (energy))
  (:constraint speed-range :parameters () :condition (and (>= (v) 0) (<= (v) 3)))
  (:action faster :parameters () :precondition (< (v) 3) :effect (increase (v) 1))
  (:action slower :parameters () :precondition (> (v) 0) :effect (decrease (v) 1))
  (:action stop :parameters () :precondition (and (>= (x) 6) (= (v) 0)) :effect (done))
  (:process move :parameters () :precondition (> (v) 0)
    :effect (and (increase (x) (* #t (v))) (increase (energy) (* #t (+ 1 (* (v) (v)))))))
  (:process idle :parameters () :precondition (<= (v) 0)
    :effect (increase (energy) (* #t 1))))
)";

inline const char* kDriveProblem = R"(
(define (problem six) (:domain drive)
  (:init (= (x) 0) (= (v) 0) (= (energy) 0))
  (:goal (done))
  (:metric minimize (energy)))
)";

// The same trip with explicit gears: exactly one of parked / slow / fast.
inline const char* kGearsDomain = R"(
(define (domain gears)
  (:requirements :fluents :processes)
  (:predicates (parked) (slow) (fast) (done))
  (:functions (x) (energy))
  (:action park-to-slow :parameters () :precondition (parked) :effect (and (not (parked)) (slow)))
  (:action slow-to-fast :parameters () :precondition (slow) :effect (and (not (slow)) (fast)))
  (:action fast-to-slow :parameters () :precondition (fast) :effect (and (not (fast)) (slow)))
  (:action slow-to-park :parameters () :precondition (slow) :effect (and (not (slow)) (parked)))
  (:action finish :parameters () :precondition (and (parked) (>= (x) 6)) :effect (done))
  (:process crawl :parameters () :precondition (slow)
    :effect (and (increase (x) (* #t 1)) (increase (energy) (* #t 2))))
  (:process race :parameters () :precondition (fast)
    :effect (and (increase (x) (* #t 3)) (increase (energy) (* #t 10))))
  (:process wait :parameters () :precondition (parked) :effect (increase (energy) (* #t 1))))
)";

inline const char* kGearsProblem = R"(
(define (problem six) (:domain gears)
  (:init (parked) (= (x) 0) (= (energy) 0))
  (:goal (done))
  (:metric minimize (energy)))
)";

// The shuttle of shuttle.h with 4 m to go by t = 10 (small enough to enumerate).
inline const std::string kShuttle4m = shuttle("4", "10");

// The cart of cart.h with 4 m to go by t = 14: one forced cooling, and the
// kinematic bound applies.
inline const std::string kCart4m = cart("4", "14");

struct Case {
  const char* name;
  const char* domain;
  const char* problem;
  double horizon;
};


// Every small task, with the horizon its test uses.
inline auto small_tasks() {
  return ::testing::Values(Case{"total-time", kTankDomain, kTankProblem, 12.0},
                           Case{"total-cost", kDeliverDomain, kDeliverProblem, 10.0},
                           Case{"total-cost-short", kDeliverDomain, kDeliverProblem, 4.0},
                           Case{"accumulated", kDriveDomain, kDriveProblem, 12.0},
                           Case{"gears", kGearsDomain, kGearsProblem, 12.0},
                           Case{"dwell", kShuttle4m.c_str(), kShuttleProblem, 10.0},
                           Case{"kinematic", kCart4m.c_str(), kCartProblem, 14.0},
                           Case{"ranged-durative", kHeaterDomain, kHeaterProblem, 12.0},
                           Case{"goal-by-waiting", kValveDomain, kValveProblem, 12.0},
                           Case{"long-forced-wait", kDoorDomain, kDoorProblem, 12.0},
                           Case{"reach-and-stop", kCarDomain, kCarProblem, 10.0});
}

// A test name from a case name.
inline std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

}  // namespace pddl::planner::testing
