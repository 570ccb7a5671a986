; Fill to 10 at 2 per second before the level reaches 15: fastest plan 5 s.
(define (problem tank-fill)
  (:domain tank)
  (:init (= (level) 0) (= (rate) 2) (= (target) 10) (= (capacity) 15))
  (:goal (and (closed-full) (not (spilled))))
  (:metric minimize (total-time)))
