#include "planner/analysis/interval.h"

#include <algorithm>
#include <cmath>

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

Interval evaluate_interval(const core::NumExpr& e, const IntervalContext& ctx,
                           IntervalScratch& scratch) {
  using core::Op;
  auto& st = scratch.stack;
  st.clear();
  const auto& code = e.code;
  for (std::size_t pc = 0; pc < code.size(); ++pc) {
    const core::Instr& in = code[pc];
    auto binary = [&](auto&& fn) {
      auto b = st.back();
      st.pop_back();
      auto& a = st.back();
      a.v = fn(a, b);
    };
    switch (in.op) {
      case Op::CONST: st.push_back({Interval::point(in.value), pc}); break;
      case Op::VAR: st.push_back({ctx.values[static_cast<std::size_t>(in.index)], pc}); break;
      case Op::TIME: st.push_back({ctx.time, pc}); break;
      case Op::DURATION: st.push_back({ctx.duration, pc}); break;
      case Op::ADD: binary([](auto& a, auto& b) { return Interval{a.v.lo + b.v.lo, a.v.hi + b.v.hi}; }); break;
      case Op::SUB: binary([](auto& a, auto& b) { return Interval{a.v.lo - b.v.hi, a.v.hi - b.v.lo}; }); break;
      case Op::MUL:
        binary([&](auto& a, auto& b) {
          // x * x: the same subexpression twice is a square, never negative.
          std::size_t len_a = b.begin - a.begin, len_b = pc - b.begin;
          if (len_a == len_b &&
              std::equal(code.begin() + static_cast<std::ptrdiff_t>(a.begin),
                         code.begin() + static_cast<std::ptrdiff_t>(b.begin),
                         code.begin() + static_cast<std::ptrdiff_t>(b.begin))) {
            return square(a.v);
          }
          return mul(a.v, b.v);
        });
        break;
      case Op::DIV: binary([](auto& a, auto& b) { return mul(a.v, reciprocal(b.v)); }); break;
      case Op::NEG: st.back().v = {-st.back().v.hi, -st.back().v.lo}; break;
      case Op::POW:
        binary([](auto& a, auto& b) {
          if (b.v.lo == b.v.hi && b.v.lo == 2.0) return square(a.v);
          if (b.v.lo == b.v.hi && a.v.lo >= 0.0 && b.v.lo > 0.0) {
            double p = b.v.lo;
            return monotone(a.v, [p](double x) { return std::pow(x, p); }, true);
          }
          return Interval::everything();
        });
        break;
      case Op::SQRT:
        st.back().v = st.back().v.hi < 0.0 ? Interval::everything()
                      : monotone({std::max(0.0, st.back().v.lo), st.back().v.hi},
                                 [](double x) { return std::sqrt(x); }, true);
        break;
      case Op::EXP: st.back().v = monotone(st.back().v, [](double x) { return std::exp(x); }, true); break;
      case Op::LOG:
        st.back().v = st.back().v.lo > 0.0
                      ? monotone(st.back().v, [](double x) { return std::log(x); }, true)
                      : Interval::everything();
        break;
      case Op::SIN: case Op::COS: st.back().v = {-1.0, 1.0}; break;
      case Op::ABS: {
        Interval a = st.back().v;
        if (a.lo >= 0) break;
        if (a.hi <= 0) { st.back().v = {-a.hi, -a.lo}; break; }
        st.back().v = {0.0, std::max(-a.lo, a.hi)};
        break;
      }
      case Op::MIN: case Op::MAX: {
        std::size_t n = in.arity;
        Interval r = st[st.size() - n].v;
        std::size_t begin = st[st.size() - n].begin;
        for (std::size_t i = st.size() - n + 1; i < st.size(); ++i) {
          const Interval& x = st[i].v;
          r = in.op == Op::MIN ? Interval{std::min(r.lo, x.lo), std::min(r.hi, x.hi)}
                               : Interval{std::max(r.lo, x.lo), std::max(r.hi, x.hi)};
        }
        st.resize(st.size() - n);
        st.push_back({r, begin});
        break;
      }
      case Op::EXTERNAL: {
        std::size_t n = in.arity;
        std::size_t begin = n ? st[st.size() - n].begin : pc;
        Interval r = Interval::everything();
        const core::ExternalFunction& f = (*ctx.externals)[static_cast<std::size_t>(in.index)];
        if (f.bounds != nullptr && n <= 16) {
          double lo[16], hi[16], out_lo = 0, out_hi = 0;
          for (std::size_t i = 0; i < n; ++i) {
            lo[i] = st[st.size() - n + i].v.lo;
            hi[i] = st[st.size() - n + i].v.hi;
          }
          if (f.bounds(lo, hi, static_cast<int>(n), &out_lo, &out_hi) == 0) r = {out_lo, out_hi};
        }
        st.resize(st.size() - n);
        st.push_back({r, begin});
        break;
      }
      default: {
        // tan, atan2: no useful bound here.
        std::size_t n = in.op == Op::ATAN2 ? 2 : 1;
        std::size_t begin = st[st.size() - n].begin;
        st.resize(st.size() - n);
        st.push_back({in.op == Op::ATAN2 ? Interval{-M_PI, M_PI} : Interval::everything(), begin});
      }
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
