; A tiny trip for the universal-plan tests: 16 cm with one cooling after 10 cm, by t = 22.
(define (problem rover-tiny)
  (:domain rover)
  (:init
    (stopped) (ready)
    (= (d) 0) (= (s) 0) (= (v) 0) (= (a) 0) (= (charge) 18000)
    (= (tc) 0) (= (clock) 0) (= (cost) 0) (= (next-tick) 1)
    (= (rho) 0.1) (= (g) 3.8) (= (m) 71.73) (= (crr) 0.8) (= (cd) 1.0) (= (area) 1.0)
    (= (volt) 28) (= (c-max) 18000) (= (c-min) 17000) (= (v-max) 10)
    (= (a-max) 4.5) (= (a-step) 1.5) (= (jerk) 1.5)
    (= (gs) 25) (= (gc) 10) (= (t-cool) 6)
    (= (d-max) 10) (= (d-final) 16) (= (tol) 1) (= (t-max) 22))
  (:goal (arrived))
  (:metric minimize (cost)))
