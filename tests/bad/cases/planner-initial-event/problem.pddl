(define (problem p) (:domain alarm) (:init) (:goal (awake)))
