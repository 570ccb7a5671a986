(define (problem p) (:domain switch) (:init) (:goal (on)))
