; utc2--patty and descent--patty (delta) in miniature: (time) and (crashed)
; are used and never declared; ENHSP reads such files.
(define (domain landing)
  (:requirements :fluents :continuous-effects :negative-preconditions)
  (:predicates (descending) (landed))
  (:process fall :parameters () :precondition (descending)
    :effect (increase (time) (* #t 1)))
  (:action land :parameters () :precondition (and (descending) (>= (time) 2))
    :effect (and (landed) (not (descending)))))
