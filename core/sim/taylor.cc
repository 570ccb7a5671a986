#include "core/sim/taylor.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pddl::core {

namespace {

constexpr std::size_t kMaxStack = 256;

int add_degrees(int a, int b) {
  if (a == kNotPolynomial || b == kNotPolynomial) return kNotPolynomial;
  return a + b;
}

// Degree in t of an expression over one step, given the fluents' degrees.
// A non-polynomial operation is harmless on arguments constant over the step.
int expression_degree(const NumExpr& expr, const std::vector<int>& degree) {
  std::array<int, kMaxStack> st;
  std::size_t top = 0;
  for (std::size_t i = 0; i < expr.code.size(); ++i) {
    const Instr& in = expr.code[i];
    switch (in.op) {
      case Op::CONST:
      case Op::DURATION: st[top++] = 0; break;
      case Op::VAR: st[top++] = degree[static_cast<std::size_t>(in.index)]; break;
      case Op::TIME: st[top++] = 1; break;
      case Op::ADD:
      case Op::SUB: {
        int b = st[--top];
        st[top - 1] = std::max(st[top - 1], b);
        break;
      }
      case Op::MUL: {
        int b = st[--top];
        st[top - 1] = add_degrees(st[top - 1], b);
        break;
      }
      case Op::DIV: {
        int b = st[--top];
        if (b != 0) st[top - 1] = kNotPolynomial;  // only division by a constant
        break;
      }
      case Op::NEG: break;
      case Op::POW: {
        int e = st[--top];
        int& base = st[top - 1];
        if (base == 0 && e == 0) break;
        // A constant non-negative integer exponent written literally.
        const Instr& prev = expr.code[i - 1];
        double n = prev.value;
        if (e == 0 && prev.op == Op::CONST && n >= 0 && n <= 64 && n == std::floor(n)) {
          int d = 0;
          for (int k = 0; k < static_cast<int>(n); ++k) d = add_degrees(d, base);
          base = d;
        } else {
          base = kNotPolynomial;
        }
        break;
      }
      case Op::ATAN2: {
        int b = st[--top];
        st[top - 1] = (st[top - 1] == 0 && b == 0) ? 0 : kNotPolynomial;
        break;
      }
      case Op::MIN:
      case Op::MAX:
      case Op::EXTERNAL: {
        int r = 0;
        for (std::size_t k = 0; k < in.arity; ++k) {
          if (st[top - 1 - k] != 0) r = kNotPolynomial;
        }
        top -= in.arity;
        st[top++] = r;
        break;
      }
      default:  // unary math
        if (st[top - 1] != 0) st[top - 1] = kNotPolynomial;
        break;
    }
  }
  return top == 1 ? st[0] : kNotPolynomial;
}

double scalar_unary(Op op, double a) {
  switch (op) {
    case Op::SQRT: return std::sqrt(a);
    case Op::EXP: return std::exp(a);
    case Op::LOG: return std::log(a);
    case Op::SIN: return std::sin(a);
    case Op::COS: return std::cos(a);
    case Op::TAN: return std::tan(a);
    case Op::ABS: return std::fabs(a);
    default: return a;
  }
}

}  // namespace

void polynomial_degrees(const Flow& flow, int max_degree, std::vector<int>& degree) {
  degree.assign(flow.num_vars, 0);
  std::vector<char> flowing(flow.num_vars, 0);
  for (const FlowTerm& t : flow.terms) flowing[t.var.index()] = 1;
  for (std::size_t v = 0; v < flow.num_vars; ++v) {
    if (flowing[v]) degree[v] = 1;
  }
  // Degrees only grow; a cycle through a fluent's own rate (dx/dt = k x)
  // grows past max_degree and is marked not polynomial.
  bool changed = true;
  while (changed) {
    changed = false;
    std::vector<int> next(flow.num_vars, 0);
    for (const FlowTerm& t : flow.terms) {
      int d = add_degrees(expression_degree(*t.rate, degree), 1);
      int& slot = next[t.var.index()];
      slot = std::max(slot, d);
    }
    for (std::size_t v = 0; v < flow.num_vars; ++v) {
      if (!flowing[v]) continue;
      int d = next[v] > max_degree ? kNotPolynomial : next[v];
      if (d > degree[v]) {
        degree[v] = d;
        changed = true;
      }
    }
  }
}

bool TaylorPolynomials::expand(const Flow& flow, std::span<const double> x0, double t0,
                               std::span<const std::size_t> exact, std::span<const int> degree) {
  externals_ = flow.externals;
  exact_.assign(exact.begin(), exact.end());
  int max_degree = 0;
  for (std::size_t v : exact_) max_degree = std::max(max_degree, degree[v]);
  len_ = static_cast<std::size_t>(max_degree) + 1;
  row_.assign(flow.num_vars, -1);
  for (std::size_t r = 0; r < exact_.size(); ++r) row_[exact_[r]] = static_cast<int>(r);
  coef_.assign(exact_.size() * len_, 0.0);
  for (std::size_t r = 0; r < exact_.size(); ++r) coef_[r * len_] = x0[exact_[r]];
  // Each Picard sweep makes one more coefficient exact; max_degree sweeps
  // give the whole polynomial.
  for (int sweep = 0; sweep < max_degree; ++sweep) {
    next_.assign(coef_.size(), 0.0);
    for (std::size_t r = 0; r < exact_.size(); ++r) next_[r * len_] = x0[exact_[r]];
    for (const FlowTerm& term : flow.terms) {
      int r = row_[term.var.index()];
      if (r < 0) continue;
      const double* s = series(*term.rate, x0, t0, term.duration);
      double* out = next_.data() + static_cast<std::size_t>(r) * len_;
      for (std::size_t k = 0; k + 1 < len_; ++k) out[k + 1] += s[k] / static_cast<double>(k + 1);
    }
    coef_.swap(next_);
  }
  for (double c : coef_) {
    if (!std::isfinite(c)) return false;
  }
  return true;
}

void TaylorPolynomials::evaluate(double s, std::span<double> x) const {
  for (std::size_t r = 0; r < exact_.size(); ++r) {
    const double* c = coef_.data() + r * len_;
    double acc = c[len_ - 1];
    for (std::size_t k = len_ - 1; k-- > 0;) acc = acc * s + c[k];
    x[exact_[r]] = acc;
  }
}

// a := a * b, truncated to len_ coefficients.
void TaylorPolynomials::multiply(double* a, const double* b) {
  for (std::size_t k = 0; k < len_; ++k) {
    double acc = 0.0;
    for (std::size_t j = 0; j <= k; ++j) acc += a[j] * b[k - j];
    tmp_[k] = acc;
  }
  std::copy_n(tmp_.data(), len_, a);
}

// a := a / b, power-series division (the degree analysis allows only a
// divisor that is constant over the stretch).
void TaylorPolynomials::divide(double* a, const double* b) {
  for (std::size_t k = 0; k < len_; ++k) {
    double acc = a[k];
    for (std::size_t j = 1; j <= k; ++j) acc -= b[j] * tmp_[k - j];
    tmp_[k] = acc / b[0];
  }
  std::copy_n(tmp_.data(), len_, a);
}

// a := a ^ e: a constant base, or an integer exponent (checked by the degree
// analysis) by repeated products.
void TaylorPolynomials::power(double* a, double e) {
  if (std::all_of(a + 1, a + len_, [](double c) { return c == 0.0; })) {
    a[0] = std::pow(a[0], e);
    return;
  }
  const int n = static_cast<int>(e);
  std::vector<double>& base = next_pow_;
  base.assign(a, a + len_);
  std::fill(a, a + len_, 0.0);
  a[0] = 1.0;
  for (int m = 0; m < n; ++m) multiply(a, base.data());
}

// min, max or an external function of the constant series at stack entries
// [from, to) (the degree analysis allows them only of constants), whose
// first one starts at `first`.
double TaylorPolynomials::nary(const Instr& in, const double* first, std::size_t from, std::size_t to) const {
  const std::size_t n = to - from;
  if (in.op == Op::MIN || in.op == Op::MAX) {
    double r = first[0];
    for (std::size_t k = 1; k < n; ++k) {
      const double v = first[k * len_];
      r = in.op == Op::MIN ? std::min(r, v) : std::max(r, v);
    }
    return r;
  }
  std::array<double, 32> args{};
  for (std::size_t k = 0; k < n && k < args.size(); ++k) args[k] = first[k * len_];
  const ExternalFunction& f = (*externals_)[static_cast<std::size_t>(in.index)];
  return f.fn(args.data(), static_cast<int>(n));
}

const double* TaylorPolynomials::series(const NumExpr& expr, std::span<const double> x0,
                                        double t0, double duration) {
  const std::size_t L = len_;
  if (stack_.size() < (expr.code.size() + 1) * L) stack_.resize((expr.code.size() + 1) * L);
  if (tmp_.size() < L) tmp_.resize(L);
  std::size_t top = 0;  // number of series on the stack
  auto at = [&](std::size_t i) { return stack_.data() + i * L; };
  auto push_const = [&](double c) {
    double* s = at(top++);
    std::fill(s, s + L, 0.0);
    s[0] = c;
  };
  for (std::size_t i = 0; i < expr.code.size(); ++i) {
    const Instr& in = expr.code[i];
    switch (in.op) {
      case Op::CONST: push_const(in.value); break;
      case Op::DURATION: push_const(duration); break;
      case Op::TIME:
        push_const(t0);
        if (L > 1) at(top - 1)[1] = 1.0;
        break;
      case Op::VAR: {
        const std::size_t v = static_cast<std::size_t>(in.index);
        if (row_[v] >= 0) {
          std::copy_n(coef_.data() + static_cast<std::size_t>(row_[v]) * L, L, at(top++));
        } else {
          push_const(x0[v]);
        }
        break;
      }
      case Op::ADD:
      case Op::SUB: {
        double* b = at(--top);
        double* a = at(top - 1);
        for (std::size_t k = 0; k < L; ++k) a[k] = in.op == Op::ADD ? a[k] + b[k] : a[k] - b[k];
        break;
      }
      case Op::NEG: {
        double* a = at(top - 1);
        for (std::size_t k = 0; k < L; ++k) a[k] = -a[k];
        break;
      }
      case Op::MUL: {
        double* b = at(--top);
        multiply(at(top - 1), b);
        break;
      }
      case Op::DIV: {
        double* b = at(--top);
        divide(at(top - 1), b);
        break;
      }
      case Op::POW: {
        double* e = at(--top);
        power(at(top - 1), e[0]);
        break;
      }
      case Op::ATAN2: {
        double* b = at(--top);
        double* a = at(top - 1);
        a[0] = std::atan2(a[0], b[0]);
        break;
      }
      case Op::MIN:
      case Op::MAX:
      case Op::EXTERNAL: {
        const double r = nary(in, at(top - in.arity), top - in.arity, top);
        top -= in.arity;
        push_const(r);
        break;
      }
      default: {
        double* a = at(top - 1);
        a[0] = scalar_unary(in.op, a[0]);
        break;
      }
    }
  }
  return at(0);
}

}  // namespace pddl::core
