(define (problem q) (:domain d) (:init (p)) (:goal (not (p))))
