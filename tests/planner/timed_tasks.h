// Small tasks about time (shared by the search tests): a durative action
// with a duration range, a goal that waiting reaches, a long forced wait.
// Each is small enough to enumerate exhaustively (planner_test_util.h).
#pragma once

namespace pddl::planner::testing {

// A heater with a duration range: it must run long enough to reach the
// window and end before it overshoots [TwoDecisionDurations].
inline constexpr const char* kHeaterDomain = R"(
(define (domain heater)
  (:requirements :fluents :durative-actions :duration-inequalities :negative-preconditions)
  (:predicates (heating) (done))
  (:functions (temp))
  (:durative-action heat :parameters ()
    :duration (and (>= ?duration 2) (<= ?duration 6))
    :condition (at start (not (heating)))
    :effect (and (at start (heating)) (increase (temp) (* #t 2)) (at end (not (heating)))))
  (:action seal :parameters () :precondition (and (not (heating)) (>= (temp) 7) (<= (temp) 9))
    :effect (done)))
)";

inline constexpr const char* kHeaterProblem = R"(
(define (problem warm) (:domain heater)
  (:init (= (temp) 0))
  (:goal (done))
  (:metric minimize (total-time)))
)";

// The goal holds only after waiting past the last action: the valve opens
// at once and the level reaches 5 later, by the process alone.
inline constexpr const char* kValveDomain = R"(
(define (domain valve)
  (:requirements :fluents :negative-preconditions :processes)
  (:predicates (open))
  (:functions (level))
  (:action open-valve :parameters () :precondition (not (open)) :effect (open))
  (:process flow :parameters () :precondition (open) :effect (increase (level) (* #t 1))))
)";

inline constexpr const char* kValveProblem = R"(
(define (problem fill) (:domain valve)
  (:init (= (level) 0))
  (:goal (>= (level) 5))
  (:metric minimize (total-time)))
)";

// A long forced wait: the door opens at t = 7 (a timed literal) and only
// then can the robot go through; the detour (dearer) can be taken only
// before t = 1, so from 1 to 7 no action applies [WaitJumps].
inline constexpr const char* kDoorDomain = R"(
(define (domain door)
  (:requirements :fluents :timed-initial-literals :negative-preconditions :action-costs)
  (:predicates (door-open) (through) (detour) (early))
  (:functions (total-cost))
  (:action go :parameters () :precondition (and (door-open) (not (through)))
    :effect (and (through) (increase (total-cost) 1)))
  (:action take-detour :parameters () :precondition (and (early) (not (detour)))
    :effect (and (detour) (increase (total-cost) 20)))
  (:action climb :parameters () :precondition (and (detour) (not (through)))
    :effect (and (through) (increase (total-cost) 1))))
)";

inline constexpr const char* kDoorProblem = R"(
(define (problem pass) (:domain door)
  (:init (= (total-cost) 0) (early) (at 0.5 (not (early))) (at 7 (door-open)))
  (:goal (through))
  (:metric minimize (total-cost)))
)";

// A car that must stop within a band of position (Patty's linear car, small):
// d' = v, v' = a, a changed in steps of 1 within [-1, 1]; from rest to 4 m
// and at rest again takes 4 s at least [KinematicTime].
inline constexpr const char* kCarDomain = R"(
(define (domain car)
  (:requirements :fluents :processes :events :negative-preconditions)
  (:predicates (running) (stopped))
  (:functions (d) (v) (a))
  (:process displacement :parameters () :precondition (running) :effect (increase (d) (* #t (v))))
  (:process moving :parameters () :precondition (running) :effect (increase (v) (* #t (a))))
  (:action accelerate :parameters () :precondition (and (< (a) 1) (running)) :effect (increase (a) 1))
  (:action decelerate :parameters () :precondition (and (> (a) -1) (running)) :effect (decrease (a) 1))
  (:action stop-car :parameters ()
    :precondition (and (> (v) -0.1) (< (v) 0.1) (= (a) 0) (running))
    :effect (and (assign (v) 0) (stopped) (not (running))))
  (:event idle :parameters () :precondition (and (running) (< (a) 0) (<= (v) 0.1))
    :effect (and (assign (v) 0) (assign (a) 0)))
  (:action start-car :parameters () :precondition (and (stopped) (not (running)))
    :effect (and (running) (not (stopped)))))
)";

inline constexpr const char* kCarProblem = R"(
(define (problem reach) (:domain car)
  (:init (= (d) 0) (= (v) 0) (= (a) 0) (stopped))
  (:goal (and (>= (d) 3.5) (<= (d) 4.5) (stopped)))
  (:metric minimize (total-time)))
)";

}  // namespace pddl::planner::testing
