; A metric that decreases (buying earns a reward, each rebate a little more,
; one rebate a second before buying): the planner's search becomes a branch
; and bound that keeps finding cheaper plans for a long time. Used by the
; signal tests (the best plan found so far is printed).
(define (domain rebate)
  (:requirements :fluents :processes)
  (:predicates (running))
  (:functions (x) (y) (clock) (cost))
  (:action buy :parameters () :precondition (< (x) 1) :effect (and (increase (x) 1) (decrease (cost) 100)))
  (:action rebate :parameters () :precondition (and (< (x) 1) (< (y) (clock)))
    :effect (and (increase (y) 1) (decrease (cost) 1)))
  (:process tick :parameters () :precondition (running) :effect (increase (clock) (* #t 1))))
