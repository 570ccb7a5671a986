// Reading simple numeric facts off conditions: a comparison that is affine in
// one fluent, solved for it (`x >= root` or `x <= root`). Used by the
// progress bound and the dwell landmarks to find thresholds such as the
// rover's d >= d-final - tol and s >= d-max.
#pragma once

#include <optional>
#include <vector>

#include "core/task/task.h"

namespace pddl::planner {

// f(x) = lhs - rhs when it reads only x (and constants) and is affine in x
// with a non-zero slope: f(x) = k x + c.
bool affine_in(const core::Comparison& cmp, std::int32_t x, std::size_t nvars, double& k, double& c);

struct Bound {
  bool lower;  // x >= root (true) or x <= root (false)
  double root;
};

// The bound a comparison puts on x, when it is affine in x alone (EQ and NE
// give none).
std::optional<Bound> bound_on(const core::Comparison& cmp, std::int32_t x, std::size_t nvars);

// The comparisons of a condition's top-level conjunction.
std::vector<const core::Comparison*> top_level_comparisons(const core::Condition& c);

}  // namespace pddl::planner
