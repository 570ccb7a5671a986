(define (domain switch)
  (:requirements :strips)
  (:predicates (on))
  (:action flip :parameters () :precondition () :effect (on)))
