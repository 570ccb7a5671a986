# Used by the external-library cases' setup (run in $W, with D and W set):
# $W/dom/ holds a domain that calls `twice` from (:library "./ext.so"), its
# problem and plan, and the real ext.so; $W/ext.so is a planted copy whose
# constructor leaves $W/planted-ran (the real one leaves $W/real-ran). The
# tools run in $W, so a path resolved against the current folder finds the
# planted copy.
set -e
mkdir -p "$W/dom"
cat >"$W/dom/domain.pddl" <<'PDDL'
(define (domain ext)
  (:requirements :fluents)
  (:functions (x))
  (:external-functions (:library "./ext.so") (twice ?a - number))
  (:action bump :parameters () :precondition (< (twice (x)) 4) :effect (increase (x) 1)))
PDDL
cat >"$W/dom/problem.pddl" <<'PDDL'
(define (problem ext-1) (:domain ext) (:init (= (x) 0)) (:goal (>= (x) 2)))
PDDL
printf '0.000: (bump)\n0.001: (bump)\n' >"$W/dom/plan.txt"
lib() {  # lib MARKER OUTPUT
  cat >"$W/lib.c" <<C
#include <stdio.h>
__attribute__((constructor)) static void ran(void) { FILE* f = fopen("$1", "w"); if (f) fclose(f); }
double pddl_ext_twice(const double* args, int n) { return n == 1 ? 2 * args[0] : 0; }
C
  cc -shared -fPIC -o "$2" "$W/lib.c"
}
lib "$W/real-ran" "$W/dom/ext.so"
lib "$W/planted-ran" "$W/ext.so"
