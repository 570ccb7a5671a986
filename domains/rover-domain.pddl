; The planetary rover of Della Penna et al. (2010), as pinned down by MODEL.md:
; a hybrid model whose engine power (Equation 1) is computed by an external
; C++ function (domains/rover_power.cc), as the paper did with UPMurphi's
; external C functions. Units: cm, cm/s, cm/s^2, s, C, W.
;
; The model in one paragraph: the planner starts the engine and gives at most
; one speed command per whole second (the control tick). After d-max cm the
; rover brakes automatically (deceleration building up at `jerk`), cools for
; t-cool seconds once stopped, then runs again. It must come to rest within
; tol of d-final and arrive. The cost accumulates power^2 / (t-max - clock).
(define (domain rover)
  (:requirements :typing :fluents :negative-preconditions :disjunctive-preconditions
                 :processes :events :continuous-effects)

  (:predicates (stopped) (running) (braking) (cooling) (ready) (arrived))

  (:functions
    ; state
    (d) (s) (v) (a) (charge) (tc) (clock) (cost) (next-tick)
    ; constants (MODEL.md, Table 1 plus fixes), set in the problem
    (rho) (g) (m) (crr) (cd) (area) (volt) (c-max) (c-min) (v-max)
    (a-max) (a-step) (jerk) (gs) (gc) (t-cool) (d-max) (d-final) (tol) (t-max))

  ; Equation 1: engine power in W for speed v (cm/s) and acceleration a (cm/s^2).
  (:external-functions
    (:library "rover_power")
    (engine-power ?v ?a ?rho ?cd ?area ?m ?g ?crr - number))

  ; Failures: the engine blows above v-max; the battery must keep c-min.
  (:constraint speed-limit :parameters () :condition (<= (v) (v-max)))
  (:constraint battery-reserve :parameters () :condition (>= (charge) (c-min)))
  ; Invariants the dynamics guarantee, stated so that the planner's relaxation
  ; heuristic can use them (a violation would mean the model is wrong): the
  ; rover never reverses (halt and arrest stop it at v = 0; -0.01 leaves room
  ; for the located crossing), commands keep a within a-max, and braking from
  ; at most v-max builds up at most sqrt(2 jerk v-max) ~ 5.5 cm/s^2.
  ; Braking starts at s = d-max with a = 0 and stops after sqrt(2 v / jerk)
  ; s, covering (2/3) v^1.5 sqrt(2 / jerk) <= 24.4 cm from v <= v-max, so
  ; s never exceeds d-max by more than that (0.667 rounds 2/3 up).
  (:constraint kinematics :parameters ()
    :condition (and (>= (v) -0.01) (<= (a) (a-max)) (>= (a) -6)
                    (<= (s) (+ (d-max) (* 0.667 (* (^ (v-max) 1.5) (^ (/ 2 (jerk)) 0.5)))))))

  ; ---------------------------------------------------------------- actions
  (:action start-engine
    :parameters ()
    :precondition (and (stopped) (not (arrived)))
    :effect (and (not (stopped)) (running)))

  (:action accelerate
    :parameters ()
    :precondition (and (running) (ready) (<= (+ (a) (a-step)) (a-max)))
    :effect (and (increase (a) (a-step)) (not (ready))))

  (:action decelerate
    :parameters ()
    :precondition (and (running) (ready) (>= (- (a) (a-step)) (- (a-max))))
    :effect (and (decrease (a) (a-step)) (not (ready))))

  (:action arrive
    :parameters ()
    :precondition (and (running) (= (v) 0) (= (a) 0)
                       (<= (- (d) (d-final)) (tol))
                       (>= (- (d) (d-final)) (- (tol)))
                       (<= (clock) (t-max)))
    :effect (and (arrived) (stopped) (not (running))))

  ; -------------------------------------------------------------- processes
  (:process time-passing
    :parameters ()
    :precondition ()
    :effect (increase (clock) (* #t 1)))

  (:process idle
    :parameters ()
    :precondition (stopped)
    :effect (and (decrease (charge) (* #t (/ (gs) (volt))))
                 (increase (cost) (* #t (/ (* (gs) (gs)) (- (t-max) (clock)))))))

  (:process drive
    :parameters ()
    :precondition (or (running) (braking))
    :effect (and
      (increase (d) (* #t (v)))
      (increase (s) (* #t (v)))
      (increase (v) (* #t (a)))
      (decrease (charge)
        (* #t (/ (+ (gs) (engine-power (v) (a) (rho) (cd) (area) (m) (g) (crr))) (volt))))
      (increase (cost)
        (* #t (/ (^ (+ (gs) (engine-power (v) (a) (rho) (cd) (area) (m) (g) (crr))) 2)
                 (- (t-max) (clock)))))))

  (:process automatic-braking
    :parameters ()
    :precondition (braking)
    :effect (decrease (a) (* #t (jerk))))

  (:process cool-down
    :parameters ()
    :precondition (cooling)
    :effect (and
      (increase (tc) (* #t 1))
      (decrease (charge) (* #t (/ (+ (gs) (gc)) (volt))))
      (increase (cost) (* #t (/ (* (+ (gs) (gc)) (+ (gs) (gc))) (- (t-max) (clock)))))))

  ; ----------------------------------------------------------------- events
  (:event max-distance
    :parameters ()
    :precondition (and (running) (>= (s) (d-max)))
    :effect (and (not (running)) (braking) (assign (a) 0)))

  (:event arrest
    :parameters ()
    :precondition (and (braking) (<= (v) 0))
    :effect (and (not (braking)) (cooling) (assign (v) 0) (assign (a) 0) (assign (tc) 0)))

  (:event restart
    :parameters ()
    :precondition (and (cooling) (>= (tc) (t-cool)))
    :effect (and (not (cooling)) (running) (assign (s) 0)))

  ; The rover never reverses. a moves in steps of a-step = 1.5, so a <= -0.75
  ; means a < 0 and survives VAL's fixed 1e-4 comparison slack.
  (:event halt
    :parameters ()
    :precondition (and (running) (<= (a) -0.75) (<= (v) 0))
    :effect (and (assign (v) 0) (assign (a) 0)))

  ; At every whole second of the mission clock a new speed command may be given.
  (:event control-tick
    :parameters ()
    :precondition (>= (clock) (next-tick))
    :effect (and (ready) (increase (next-tick) 1)))
)
