(define (problem p) (:domain pumps) (:objects t1 - tank) (:init) (:goal (full t1)))
