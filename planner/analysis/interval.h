// Interval evaluation of compiled expressions and conditions, for the
// relaxation heuristic: given a box of possible fluent values, an interval
// that contains every value the expression can take on it (a sound
// over-approximation; unbounded where nothing better is known).
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "core/task/task.h"

namespace pddl::planner {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  static Interval point(double v) { return {v, v}; }
  static Interval everything() { return {}; }
  bool contains(double v) const { return lo <= v && v <= hi; }
  bool empty() const { return lo > hi; }
  bool operator==(const Interval&) const = default;
};

Interval hull(Interval a, Interval b);
Interval intersect(Interval a, Interval b);

struct IntervalContext {
  std::span<const Interval> values;  // by NumVarId
  Interval time;
  Interval duration;
  const std::vector<core::ExternalFunction>* externals = nullptr;
};

// Scratch space reused between calls (no allocation once grown).
struct IntervalScratch {
  struct Entry {
    Interval v;
    std::size_t begin;  // first instruction of the subexpression
  };
  std::vector<Entry> stack;
};

Interval evaluate_interval(const core::NumExpr& e, const IntervalContext& ctx,
                           IntervalScratch& scratch);

// Could `lhs op rhs` hold for some values in the intervals?
bool possibly(Interval lhs, core::CmpOp op, Interval rhs);

}  // namespace pddl::planner
