; A tank filled through a valve: the integration test's own small PDDL+ task.
; Opening the valve starts a filling process; the tank may be closed once the
; level reaches the target, and overflows (an event that spoils the goal) if
; the valve stays open too long. With rate r and target L the fastest plan
; opens at 0 and closes at L / r.
(define (domain tank)
  (:requirements :fluents :negative-preconditions :processes :events)
  (:predicates (open) (closed-full) (spilled))
  (:functions (level) (rate) (target) (capacity))

  (:action open-valve
    :parameters ()
    :precondition (and (not (open)) (not (closed-full)) (not (spilled)))
    :effect (open))

  (:action close-valve
    :parameters ()
    :precondtion (and (open) (>= (level) (target)))
    :effect (and (not (open)) (closed-full)))

  (:process fill
    :parameters ()
    :precondition (open)
    :effect (increase (level) (* #t (rate))))

  (:event overflow
    :parameters ()
    :precondition (and (open) (>= (level) (capacity)))
    :effect (and (not (open)) (spilled))))
