(define (problem p) (:domain tanks) (:objects t1 - tank) (:init) (:goal (full t1)))
