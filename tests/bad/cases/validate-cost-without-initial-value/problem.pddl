(define (problem p) (:domain pump)
  (:init (= (level) 0))
  (:goal (done))
  (:metric minimize (cost)))
