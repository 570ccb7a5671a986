(define (problem p) (:domain landing)
  (:init (descending) (= (time) 0))
  (:goal (and (landed) (not (crashed)))))
