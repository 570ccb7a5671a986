/* A tiny external-function library for core_ground_external_test, written in
 * plain C to show that the ABI of core/ground/external_abi.h needs no C++. */
#include "core/ground/external_abi.h"

PDDL_EXT_ABI_VERSION_FUNCTION

/* (weighted-sum ?a ?b - number) = 2a + 3b */
PDDL_EXT_EXPORT double pddl_ext_weighted_sum(const double* args, int n) {
  return n == 2 ? 2.0 * args[0] + 3.0 * args[1] : 0.0;
}

/* (count-args ...) = n, to check the arity passed through */
PDDL_EXT_EXPORT double pddl_ext_count_args(const double* args, int n) {
  (void)args;
  return (double)n;
}
