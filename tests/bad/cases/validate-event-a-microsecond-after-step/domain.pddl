; A coin dropped at 2.001 falls (d'' = 1) and reaches the tray, d = 2, at
; 2.001 + 2 = 4.001 exactly; `land` then opens the slot that `take` needs.
; In doubles the crossing is located a few 1e-16 s after 4.001: it counts
; at 4.001, before the step there (docs/semantics.md, [EventAtStep]).
(define (domain coin)
  (:requirements :fluents :continuous-effects :negative-preconditions)
  (:predicates (falling) (open) (taken))
  (:functions (d) (v))
  (:action drop :parameters () :precondition (not (falling)) :effect (falling))
  (:process fall :parameters () :precondition (falling)
    :effect (and (increase (d) (* #t (v))) (increase (v) (* #t 1))))
  (:event land :parameters () :precondition (and (falling) (>= (d) 2))
    :effect (and (not (falling)) (open) (assign (d) 0) (assign (v) 0)))
  (:action take :parameters () :precondition (open) :effect (and (not (open)) (taken))))
