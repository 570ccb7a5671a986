(define (problem p) (:domain coin) (:init (= (d) 0) (= (v) 0)) (:goal (taken)))
