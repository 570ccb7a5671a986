(define (domain d)
  (:requirement :strips)
  (:predicates (p))
  (:action a :parameters () :precondtion (p) :effect (not (p))))
