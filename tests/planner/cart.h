// A small rover with the rover's kinematics for the planner tests: speed
// commands change the acceleration by 1 at most once per second (a token
// that a clock tick gives), driving 3 m since the last cooling brakes
// automatically at jerk 1 and forces 2 s of cooling, and the goal must be
// reached at rest. The kinematic bound (planner/heuristics/kinematic_bound.h) applies,
// and the task is small enough to enumerate exhaustively.
#pragma once

#include <string>

namespace pddl::planner::testing {

inline const char* kCartTemplate = R"(
(define (domain cart)
  (:requirements :fluents :processes :events :negative-preconditions :disjunctive-preconditions)
  (:predicates (parked) (moving) (braking) (cooling) (ready) (done))
  (:functions (x) (s) (v) (a) (tc) (clock) (next-tick) (energy))
  (:constraint range :parameters ()
    :condition (and (>= (v) -0.01) (<= (v) 2) (<= (a) 1) (>= (a) -2.5) (<= (s) 6)))
  (:action go :parameters () :precondition (and (parked) (not (done)))
    :effect (and (not (parked)) (moving)))
  (:action faster :parameters () :precondition (and (moving) (ready) (<= (+ (a) 1) 1))
    :effect (and (increase (a) 1) (not (ready))))
  (:action slower :parameters () :precondition (and (moving) (ready) (>= (- (a) 1) -1))
    :effect (and (decrease (a) 1) (not (ready))))
  (:action finish :parameters ()
    :precondition (and (moving) (= (v) 0) (= (a) 0) (>= (x) GOAL) (<= (clock) DEADLINE))
    :effect (and (done) (not (moving)) (parked)))
  (:process time :parameters () :precondition () :effect (increase (clock) (* #t 1)))
  (:process idle :parameters () :precondition (parked)
    :effect (increase (energy) (* #t (/ 1 (- 20 (clock))))))
  (:process drive :parameters () :precondition (or (moving) (braking))
    :effect (and (increase (x) (* #t (v))) (increase (s) (* #t (v))) (increase (v) (* #t (a)))
                 (increase (energy) (* #t (/ (+ 1 (* (v) (v))) (- 20 (clock)))))))
  (:process brake :parameters () :precondition (braking) :effect (decrease (a) (* #t 1)))
  (:process cool :parameters () :precondition (cooling)
    :effect (and (increase (tc) (* #t 1)) (increase (energy) (* #t (/ 2 (- 20 (clock)))))))
  (:event overheat :parameters () :precondition (and (moving) (>= (s) 3))
    :effect (and (not (moving)) (braking) (assign (a) 0)))
  (:event stop :parameters () :precondition (and (braking) (<= (v) 0))
    :effect (and (not (braking)) (cooling) (assign (v) 0) (assign (a) 0) (assign (tc) 0)))
  (:event cooled :parameters () :precondition (and (cooling) (>= (tc) 2))
    :effect (and (not (cooling)) (moving) (assign (s) 0)))
  (:event halt :parameters () :precondition (and (moving) (<= (a) -0.5) (<= (v) 0))
    :effect (and (assign (v) 0) (assign (a) 0)))
  (:event tick :parameters () :precondition (>= (clock) (next-tick))
    :effect (and (ready) (increase (next-tick) 1))))
)";

inline const char* kCartProblem = R"(
(define (problem cart) (:domain cart)
  (:init (parked) (ready) (= (x) 0) (= (s) 0) (= (v) 0) (= (a) 0) (= (tc) 0)
         (= (clock) 0) (= (next-tick) 1) (= (energy) 0))
  (:goal (done))
  (:metric minimize (energy)))
)";

// The cart with `finish` needing x >= goal and clock <= deadline.
inline std::string cart(const std::string& goal, const std::string& deadline = "16") {
  std::string d = kCartTemplate;
  d.replace(d.find("GOAL"), 4, goal);
  d.replace(d.find("DEADLINE"), 8, deadline);
  return d;
}

}  // namespace pddl::planner::testing
