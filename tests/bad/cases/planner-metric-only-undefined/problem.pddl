(define (problem p) (:domain pump)
  (:init (= (cost) 0))
  (:goal (done))
  (:metric minimize (* 2 (level))))
