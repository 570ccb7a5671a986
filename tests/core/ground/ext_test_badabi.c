/* An external library that claims a future ABI version: loading must fail. */
#include "core/ground/external_abi.h"

PDDL_EXT_EXPORT int pddl_ext_abi_version(void) { return 99; }
PDDL_EXT_EXPORT double pddl_ext_weighted_sum(const double* args, int n) {
  (void)args;
  return (double)n;
}
