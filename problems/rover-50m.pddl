; A long journey: 50 m (at least 32 coolings: a stretch covers 130 cm and its braking,
; at most 24 cm from v-max), with t-max 30 s a metre as the family has
; it. The charge is raised too, 1,000 C above the reserve c-min for every 10 m (the
; shorter journeys have 1,000 C and need less): over t-max the steady drain alone takes
; 0.89 C a second, and the reserve must not be what makes a long journey unsolvable.
(define (problem rover-50m)
  (:domain rover)
  (:init
    (stopped) (ready)
    (= (d) 0) (= (s) 0) (= (v) 0) (= (a) 0) (= (charge) 22000)
    (= (tc) 0) (= (clock) 0) (= (cost) 0) (= (next-tick) 1)
    (= (rho) 0.1) (= (g) 3.8) (= (m) 71.73) (= (crr) 0.8) (= (cd) 1.0) (= (area) 1.0)
    (= (volt) 28) (= (c-max) 22000) (= (c-min) 17000) (= (v-max) 10)
    (= (a-max) 4.5) (= (a-step) 1.5) (= (jerk) 1.5)
    (= (gs) 25) (= (gc) 10) (= (t-cool) 6)
    (= (d-max) 130) (= (d-final) 5000) (= (tol) 1) (= (t-max) 1500))
  (:goal (arrived))
  (:metric minimize (cost)))
