#include "planner/analysis/interval.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace pddl::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// inf * 0 is NaN in IEEE arithmetic; in interval bounds it means 0.
double mul_bound(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  return a * b;
}

Interval mul(Interval a, Interval b) {
  double c[4] = {mul_bound(a.lo, b.lo), mul_bound(a.lo, b.hi), mul_bound(a.hi, b.lo),
                 mul_bound(a.hi, b.hi)};
  return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
}

Interval square(Interval a) {
  double l = mul_bound(a.lo, a.lo), h = mul_bound(a.hi, a.hi);
  if (a.lo <= 0.0 && a.hi >= 0.0) return {0.0, std::max(l, h)};
  return {std::min(l, h), std::max(l, h)};
}

Interval reciprocal(Interval b) {
  if (b.lo > 0.0 || b.hi < 0.0) {
    return {1.0 / b.hi, 1.0 / b.lo};  // 1/inf = 0 works out
  }
  // One end at zero: the reciprocal is unbounded on that side only.
  if (b.lo == 0.0 && b.hi > 0.0) return {1.0 / b.hi, kInf};
  if (b.hi == 0.0 && b.lo < 0.0) return {-kInf, 1.0 / b.lo};
  return Interval::everything();
}

// A monotone function applied to an interval.
template <class F>
Interval monotone(Interval a, F f, bool increasing) {
  double l = f(a.lo), h = f(a.hi);
  if (std::isnan(l) || std::isnan(h)) return Interval::everything();
  return increasing ? Interval{l, h} : Interval{h, l};
}

}  // namespace

Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

namespace {

using Entry = decltype(IntervalScratch::stack)::value_type;

// One-operand functions, on the interval of their operand.
Interval unary(core::Op op, Interval a) {
  using core::Op;
  switch (op) {
    case Op::NEG: return {-a.hi, -a.lo};
    case Op::SQRT:
      return a.hi < 0.0 ? Interval::everything()
                        : monotone({std::max(0.0, a.lo), a.hi}, [](double x) { return std::sqrt(x); }, true);
    case Op::EXP: return monotone(a, [](double x) { return std::exp(x); }, true);
    case Op::LOG:
      return a.lo > 0.0 ? monotone(a, [](double x) { return std::log(x); }, true) : Interval::everything();
    case Op::SIN: case Op::COS: return {-1.0, 1.0};
    case Op::ABS:
      if (a.lo >= 0) return a;
      if (a.hi <= 0) return {-a.hi, -a.lo};
      return {0.0, std::max(-a.lo, a.hi)};
    default: return Interval::everything();  // tan: no useful bound here
  }
}

// Two-operand operators; `same` when both operands are the same
// subexpression (x * x is a square, never negative).
Interval binary(core::Op op, Interval a, Interval b, bool same) {
  using core::Op;
  switch (op) {
    case Op::ADD: return {a.lo + b.lo, a.hi + b.hi};
    case Op::SUB: return {a.lo - b.hi, a.hi - b.lo};
    case Op::MUL: return same ? square(a) : mul(a, b);
    case Op::DIV: return mul(a, reciprocal(b));
    case Op::POW:
      if (b.lo == b.hi && b.lo == 2.0) return square(a);
      if (b.lo == b.hi && a.lo >= 0.0 && b.lo > 0.0) {
        const double p = b.lo;
        return monotone(a, [p](double x) { return std::pow(x, p); }, true);
      }
      return Interval::everything();
    case Op::ATAN2: return {-M_PI, M_PI};
    default: return Interval::everything();
  }
}

// min, max and external functions of n operands (the top n entries).
Interval nary(const core::Instr& in, std::span<const Entry> args, const IntervalContext& ctx) {
  using core::Op;
  const std::size_t n = args.size();
  if (in.op == Op::MIN || in.op == Op::MAX) {
    Interval r = args[0].v;
    for (std::size_t i = 1; i < n; ++i) {
      const Interval& x = args[i].v;
      r = in.op == Op::MIN ? Interval{std::min(r.lo, x.lo), std::min(r.hi, x.hi)}
                           : Interval{std::max(r.lo, x.lo), std::max(r.hi, x.hi)};
    }
    return r;
  }
  const core::ExternalFunction& f = (*ctx.externals)[static_cast<std::size_t>(in.index)];
  if (f.bounds == nullptr || n > 16) return Interval::everything();
  double lo[16], hi[16], out_lo = 0, out_hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = args[i].v.lo;
    hi[i] = args[i].v.hi;
  }
  if (f.bounds(lo, hi, static_cast<int>(n), &out_lo, &out_hi) == 0) return {out_lo, out_hi};
  return Interval::everything();
}

}  // namespace

Interval evaluate_interval(const core::NumExpr& e, const IntervalContext& ctx,
                           IntervalScratch& scratch) {
  using core::Op;
  const auto& code = e.code;
  if (code.size() == 1 && (code[0].op == Op::CONST || code[0].op == Op::VAR)) {  // most operands: no stack
    const Interval v = code[0].op == Op::CONST ? Interval::point(code[0].value)
                                               : ctx.values[static_cast<std::size_t>(code[0].index)];
    return std::isnan(v.lo) || std::isnan(v.hi) ? Interval::everything() : v;
  }
  auto& st = scratch.stack;
  st.clear();
  for (std::size_t pc = 0; pc < code.size(); ++pc) {
    const core::Instr& in = code[pc];
    switch (in.op) {
      case Op::CONST: st.push_back({Interval::point(in.value), pc}); break;
      case Op::VAR: st.push_back({ctx.values[static_cast<std::size_t>(in.index)], pc}); break;
      case Op::TIME: st.push_back({ctx.time, pc}); break;
      case Op::DURATION: st.push_back({ctx.duration, pc}); break;
      case Op::ADD: case Op::SUB: case Op::MUL: case Op::DIV: case Op::POW: case Op::ATAN2: {
        const Entry b = st.back();
        st.pop_back();
        Entry& a = st.back();
        const std::size_t len_a = b.begin - a.begin, len_b = pc - b.begin;
        const bool same = in.op == Op::MUL && len_a == len_b &&
                          std::equal(code.begin() + static_cast<std::ptrdiff_t>(a.begin),
                                     code.begin() + static_cast<std::ptrdiff_t>(b.begin),
                                     code.begin() + static_cast<std::ptrdiff_t>(b.begin));
        a.v = binary(in.op, a.v, b.v, same);
        break;
      }
      case Op::MIN: case Op::MAX: case Op::EXTERNAL: {
        const std::size_t n = in.arity;
        const std::size_t begin = n ? st[st.size() - n].begin : pc;
        const Interval r = nary(in, std::span<const Entry>(st.data() + st.size() - n, n), ctx);
        st.resize(st.size() - n);
        st.push_back({r, begin});
        break;
      }
      default: st.back().v = unary(in.op, st.back().v);
    }
    if (std::isnan(st.back().v.lo) || std::isnan(st.back().v.hi)) st.back().v = Interval::everything();
  }
  return st.empty() ? Interval::everything() : st.back().v;
}

bool possibly(Interval l, core::CmpOp op, Interval r) {
  switch (op) {
    case core::CmpOp::LT: return l.lo < r.hi;
    case core::CmpOp::LE: return l.lo <= r.hi;
    case core::CmpOp::EQ: return l.lo <= r.hi && r.lo <= l.hi;
    case core::CmpOp::NE: return !(l.lo == l.hi && r.lo == r.hi && l.lo == r.lo);
    case core::CmpOp::GE: return l.hi >= r.lo;
    case core::CmpOp::GT: return l.hi > r.lo;
  }
  return true;
}

}  // namespace pddl::planner
