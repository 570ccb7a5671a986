// Small tasks for the universal-plan tests, each for one thing a table must
// get right besides what the shuttle and the cart (tests/planner) check:
//   pump     snaps that undo each other at one instant (a cycle of zero cost)
//   oven     a durative action whose end reaches the goal while time passes
//            (preheating first makes a shorter bake enough: 5 instead of 6)
//   harvest  a maximised metric: negative increments within an instant
//   warm     a goal that a process reaches while the plan only waits
//   drone    a battery that binds (flying fast drains it as v^2), so its
//            safe level separates states until late
#pragma once

namespace pddl::planner::testing {

inline const char* kPumpDomain = R"(
(define (domain pump)
  (:requirements :fluents :negative-preconditions :processes)
  (:predicates (on) (done))
  (:functions (level))
  (:action start :parameters () :precondition (not (on)) :effect (on))
  (:action stop :parameters () :precondition (on) :effect (not (on)))
  (:action finish :parameters () :precondition (and (not (on)) (>= (level) 3)) :effect (done))
  (:process fill :parameters () :precondition (on) :effect (increase (level) (* #t 1))))
)";

inline const char* kPumpProblem = R"(
(define (problem three) (:domain pump)
  (:init (= (level) 0))
  (:goal (done))
  (:metric minimize (total-time)))
)";

inline const char* kOvenDomain = R"(
(define (domain oven)
  (:requirements :fluents :durative-actions :negative-preconditions :processes)
  (:predicates (baked) (busy) (hot))
  (:functions (heat) (energy))
  (:action preheat :parameters () :precondition (not (hot)) :effect (and (hot) (increase (energy) 1)))
  (:durative-action bake :parameters ()
    :duration (and (>= ?duration 1) (<= ?duration 3))
    :condition (at start (and (not (busy)) (not (baked))))
    :effect (and (at start (busy)) (at end (not (busy))) (at end (baked))
                 (increase (heat) (* #t 1)) (increase (energy) (* #t 2))))
  (:process preheated :parameters () :precondition (and (busy) (hot)) :effect (increase (heat) (* #t 1))))
)";

inline const char* kOvenProblem = R"(
(define (problem cake) (:domain oven)
  (:init (= (heat) 0) (= (energy) 0))
  (:goal (and (baked) (>= (heat) 3)))
  (:metric minimize (energy)))
)";

inline const char* kHarvestDomain = R"(
(define (domain harvest)
  (:requirements :fluents :negative-preconditions :processes)
  (:predicates (open) (done))
  (:functions (crop) (gain))
  (:action open-field :parameters () :precondition (not (open)) :effect (open))
  (:action reap :parameters () :precondition (and (open) (not (done)) (>= (crop) 1))
    :effect (and (done) (increase (gain) (crop))))
  (:process grow :parameters () :precondition (open) :effect (increase (crop) (* #t 1))))
)";

inline const char* kHarvestProblem = R"(
(define (problem field) (:domain harvest)
  (:init (= (crop) 0) (= (gain) 0))
  (:goal (done))
  (:metric maximize (gain)))
)";

inline const char* kWarmDomain = R"(
(define (domain warm)
  (:requirements :fluents :negative-preconditions :processes)
  (:predicates (on))
  (:functions (temp))
  (:action switch-on :parameters () :precondition (not (on)) :effect (on))
  (:process heat :parameters () :precondition (on) :effect (increase (temp) (* #t 1))))
)";

inline const char* kWarmProblem = R"(
(define (problem three) (:domain warm)
  (:init (= (temp) 0))
  (:goal (>= (temp) 3))
  (:metric minimize (total-time)))
)";

inline const char* kDroneDomain = R"(
(define (domain drone)
  (:requirements :fluents :negative-preconditions :processes)
  (:predicates (flying) (landed))
  (:functions (x) (v) (battery) (energy))
  (:constraint limits :parameters () :condition (and (>= (v) 0) (<= (v) 2) (>= (battery) 0)))
  (:action take-off :parameters () :precondition (and (not (flying)) (not (landed))) :effect (flying))
  (:action faster :parameters () :precondition (and (flying) (< (v) 2)) :effect (increase (v) 1))
  (:action slower :parameters () :precondition (and (flying) (> (v) 0)) :effect (decrease (v) 1))
  (:action land :parameters () :precondition (and (flying) (= (v) 0) (>= (x) 4))
    :effect (and (landed) (not (flying))))
  (:process fly :parameters () :precondition (flying)
    :effect (and (increase (x) (* #t (v))) (decrease (battery) (* #t (* (v) (v))))
                 (increase (energy) (* #t (+ 1 (v)))))))
)";

inline const char* kDroneProblem = R"(
(define (problem hop) (:domain drone)
  (:init (= (x) 0) (= (v) 0) (= (battery) 6) (= (energy) 0))
  (:goal (landed))
  (:metric minimize (energy)))
)";

}  // namespace pddl::planner::testing
