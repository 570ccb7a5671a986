(define (problem p) (:domain pump)
  (:init (= (cost) 0) (= (level) 0))
  (:goal (done))
  (:metric minimize (/ 0 0)))
