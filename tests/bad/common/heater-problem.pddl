(define (problem heater-1) (:domain heater) (:init (= (temp) 0)) (:goal (and (not (on)) (>= (temp) 10))))
