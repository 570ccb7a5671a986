// Exact integration of polynomial flows by Taylor series (used by
// integrator.cc). A fluent whose rate is a polynomial in time and in fluents
// that are themselves polynomial in time (constant within the step
// otherwise) has a polynomial trajectory; its Taylor coefficients at t0 are
// found by Picard iteration on truncated power series, which terminates.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/sim/integrator.h"

namespace pddl::core {

inline constexpr int kNotPolynomial = std::numeric_limits<int>::max();

// degree[v] = degree of fluent v's trajectory as a polynomial in t over one
// step of `flow` (0 for fluents without a term), or kNotPolynomial when it is
// not a polynomial or its degree exceeds max_degree.
void polynomial_degrees(const Flow& flow, int max_degree, std::vector<int>& degree);

class TaylorPolynomials {
 public:
  // Coefficients for the fluents in `exact` (whose degree[] is finite) of the
  // trajectory from (t0, x0). False if a coefficient is not finite.
  bool expand(const Flow& flow, std::span<const double> x0, double t0,
              std::span<const std::size_t> exact, std::span<const int> degree);
  // Overwrites x[v], for the exact fluents only, with their value at t0 + s.
  void evaluate(double s, std::span<double> x) const;

 private:
  // Series of the expression on stack_ (length len_); returns a pointer into stack_.
  const double* series(const NumExpr& expr, std::span<const double> x0, double t0,
                       double duration);
  void multiply(double* a, const double* b);
  void divide(double* a, const double* b);
  void power(double* a, double e);
  double nary(const Instr& in, const double* first, std::size_t from, std::size_t to) const;
  std::size_t len_ = 0;  // max degree + 1
  std::vector<std::size_t> exact_;
  std::vector<int> row_;         // by fluent: row in coef_, -1 if not exact
  std::vector<double> coef_;     // exact_.size() rows of len_
  std::vector<double> next_;     // same shape, the next Picard iterate
  std::vector<double> stack_;
  std::vector<double> tmp_;
  std::vector<double> next_pow_;
  const std::vector<ExternalFunction>* externals_ = nullptr;
};

}  // namespace pddl::core
