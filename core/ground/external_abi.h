/* The C ABI between the planner and a library of external numeric functions.
 *
 * A domain declares
 *     (:external-functions (:library "rover_power") (engine-power ?v ?a - number))
 * and the library (plain C or C++, built as a shared object) defines, for each
 * declared function, a symbol named pddl_ext_ followed by the function's name
 * with every character other than a letter or digit replaced by '_':
 *
 *     #include "core/ground/external_abi.h"
 *     PDDL_EXT_ABI_VERSION_FUNCTION
 *     PDDL_EXT_EXPORT double pddl_ext_engine_power(const double* args, int n) { ... }
 *
 * `args` holds the n numeric arguments in declaration order; the result is the
 * function's value. Functions must be pure (same arguments, same value): the
 * planner may call them in any order, any number of times. The optional
 * pddl_ext_abi_version() lets a library state which ABI it was written for;
 * when present it must return PDDL_EXT_ABI_VERSION.
 *
 * Optionally, a function may also export its interval extension,
 *
 *     PDDL_EXT_EXPORT int pddl_ext_engine_power_bounds(const double* lo, const double* hi,
 *                                                      int n, double* out_lo, double* out_hi);
 *
 * which, given argument ranges [lo[i], hi[i]] (infinite ends allowed), writes
 * bounds that contain every value the function takes on them and returns 0
 * (non-zero: no bounds known). The planner's relaxation heuristic uses it;
 * without it an external function is unbounded there, which is sound but
 * uninformative. Bounds that are too tight make the planner's optimality
 * claim wrong: when unsure, leave the function out.
 */
#ifndef PDDL_CORE_EXTERNAL_ABI_H
#define PDDL_CORE_EXTERNAL_ABI_H

#define PDDL_EXT_ABI_VERSION 1

#ifdef __cplusplus
#define PDDL_EXT_EXPORT extern "C" __attribute__((visibility("default")))
#else
#define PDDL_EXT_EXPORT __attribute__((visibility("default")))
#endif

/* The type of every external function. */
typedef double (*pddl_ext_function)(const double* args, int n);

/* The type of the optional interval extension. */
typedef int (*pddl_ext_bounds_function)(const double* lo, const double* hi, int n,
                                        double* out_lo, double* out_hi);

/* Expands to a definition of pddl_ext_abi_version() returning this ABI's version. */
#define PDDL_EXT_ABI_VERSION_FUNCTION \
  PDDL_EXT_EXPORT int pddl_ext_abi_version(void) { return PDDL_EXT_ABI_VERSION; }

#endif /* PDDL_CORE_EXTERNAL_ABI_H */
