(define (problem p) (:domain pump)
  (:init (= (cost) 0) (= (level) (sqrt (- 0 4))))
  (:goal (done))
  (:metric minimize (cost)))
