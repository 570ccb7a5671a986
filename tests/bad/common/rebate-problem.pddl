(define (problem rebate-1) (:domain rebate)
  (:init (running) (= (x) 0) (= (y) 0) (= (clock) 0) (= (cost) 0))
  (:goal (>= (x) 1))
  (:metric minimize (cost)))
