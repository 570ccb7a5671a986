#include "planner/analysis/affine.h"

#include <cmath>

#include "core/task/expression.h"

namespace pddl::planner {

namespace {

bool reads_only(const core::NumExpr& e, std::int32_t x) {
  for (const core::Instr& in : e.code) {
    if (in.op == core::Op::VAR && in.index != x) return false;
    if (in.op == core::Op::TIME || in.op == core::Op::DURATION || in.op == core::Op::EXTERNAL) return false;
  }
  return true;
}

}  // namespace

bool affine_in(const core::Comparison& cmp, std::int32_t x, std::size_t nvars, double& k, double& c) {
  if (!reads_only(cmp.lhs, x) || !reads_only(cmp.rhs, x)) return false;
  std::vector<double> vals(nvars, 0.0);
  auto f = [&](double v) {
    vals[static_cast<std::size_t>(x)] = v;
    core::EvalContext ctx{vals, 0.0, 0.0, nullptr};
    return core::evaluate(cmp.lhs, ctx) - core::evaluate(cmp.rhs, ctx);
  };
  double f0 = f(0.0), f1 = f(1.0), f2 = f(2.0);
  k = f1 - f0;
  c = f0;
  if (!std::isfinite(k) || !std::isfinite(c) || k == 0.0) return false;
  return std::fabs(f2 - (c + 2 * k)) <= 1e-9 * (1 + std::fabs(f2));
}

std::optional<Bound> bound_on(const core::Comparison& cmp, std::int32_t x, std::size_t nvars) {
  double k = 0, c = 0;
  if (!affine_in(cmp, x, nvars, k, c)) return std::nullopt;
  bool ge = cmp.op == core::CmpOp::GE || cmp.op == core::CmpOp::GT;
  bool le = cmp.op == core::CmpOp::LE || cmp.op == core::CmpOp::LT;
  if (!ge && !le) return std::nullopt;
  // k x + c >= 0 is x >= -c/k for k > 0 and x <= -c/k for k < 0.
  return Bound{ge == (k > 0), -c / k};
}

std::vector<const core::Comparison*> top_level_comparisons(const core::Condition& c) {
  std::vector<const core::Comparison*> out;
  if (c.kind == core::Condition::Kind::COMPARE) out.push_back(&c.comparison);
  if (c.kind == core::Condition::Kind::AND) {
    for (const core::Condition& k : c.kids) {
      if (k.kind == core::Condition::Kind::COMPARE) out.push_back(&k.comparison);
    }
  }
  return out;
}

}  // namespace pddl::planner
