// A small rover for the planner tests: moving 3 m since the last cooling
// forces a stop and 2 s of cooling before the goal distance can be finished
// (a dwell landmark: planner/analysis/dwell_landmark.h). The energy rate grows with
// the clock (time-shift dominance: planner/analysis/time_shift.h), and the battery is
// a dominance fluent that becomes safe as the deadline nears
// (planner/analysis/safe_levels.h).
#pragma once

#include <string>

namespace pddl::planner::testing {

inline const char* kShuttleTemplate = R"(
(define (domain shuttle)
  (:requirements :fluents :processes :events :negative-preconditions)
  (:predicates (moving) (cooling) (parked) (done))
  (:functions (x) (s) (v) (tc) (clock) (battery) (energy))
  (:constraint range :parameters ()
    :condition (and (>= (v) 0) (<= (v) 2) (<= (s) 4) (>= (battery) 0)))
  (:action go :parameters () :precondition (and (parked) (not (done)))
    :effect (and (not (parked)) (moving)))
  (:action faster :parameters () :precondition (and (moving) (< (v) 2)) :effect (increase (v) 1))
  (:action slower :parameters () :precondition (and (moving) (> (v) 0)) :effect (decrease (v) 1))
  (:action finish :parameters ()
    :precondition (and (moving) (= (v) 0) (>= (x) GOAL) (<= (clock) DEADLINE))
    :effect (and (done) (not (moving)) (parked)))
  (:process time :parameters () :precondition () :effect (increase (clock) (* #t 1)))
  (:process move :parameters () :precondition (moving)
    :effect (and (increase (x) (* #t (v))) (increase (s) (* #t (v)))
                 (decrease (battery) (* #t (v)))
                 (increase (energy) (* #t (/ (+ 1 (* (v) (v))) (- 20 (clock)))))))
  (:process cool :parameters () :precondition (cooling)
    :effect (and (increase (tc) (* #t 1)) (increase (energy) (* #t (/ 3 (- 20 (clock)))))))
  (:event overheat :parameters () :precondition (and (moving) (>= (s) 3))
    :effect (and (not (moving)) (cooling) (assign (v) 0) (assign (tc) 0)))
  (:event cooled :parameters () :precondition (and (cooling) (>= (tc) 2))
    :effect (and (not (cooling)) (moving) COOLED)))
)";

inline const char* kShuttleProblem = R"(
(define (problem five) (:domain shuttle)
  (:init (parked) (= (x) 0) (= (s) 0) (= (v) 0) (= (tc) 0) (= (clock) 0)
         (= (battery) 20) (= (energy) 0))
  (:goal (done))
  (:metric minimize (energy)))
)";

// The domain with `finish` needing x >= goal and clock <= deadline, and the
// `cooled` event's reset effect (normally `(assign (s) 0)`).
inline std::string shuttle(const std::string& goal, const std::string& deadline = "14",
                           const std::string& cooled = "(assign (s) 0)") {
  std::string d = kShuttleTemplate;
  d.replace(d.find("GOAL"), 4, goal);
  d.replace(d.find("DEADLINE"), 8, deadline);
  d.replace(d.find("COOLED"), 6, cooled);
  return d;
}

}  // namespace pddl::planner::testing
