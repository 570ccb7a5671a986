; A heater whose warming slows as it heats (a flow that is not polynomial,
; so the validator integrates it numerically), watched by an event: a long
; plan on it makes a long replay. Used by the limit tests and bench/limits.sh.
(define (domain heater)
  (:requirements :fluents :negative-preconditions :processes :events)
  (:predicates (on) (tripped))
  (:functions (temp))
  (:action switch-on :parameters () :precondition (and (not (on)) (not (tripped))) :effect (on))
  (:action switch-off :parameters () :precondition (on) :effect (not (on)))
  (:process warm :parameters () :precondition (on)
    :effect (increase (temp) (* #t (/ 1 (+ 1 (temp))))))
  (:event trip :parameters () :precondition (and (on) (>= (temp) 1000000))
    :effect (and (not (on)) (tripped))))
