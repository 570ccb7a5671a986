#include "core/task/expression.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pddl::core {

namespace {
// Deep enough for any expression a person writes; checked when compiled.
constexpr std::size_t kMaxStack = 256;
}  // namespace

double evaluate(const NumExpr& expr, const EvalContext& ctx) {
  std::array<double, kMaxStack> stack;
  std::size_t top = 0;
  auto pop = [&]() { return stack[--top]; };
  for (const Instr& in : expr.code) {
    switch (in.op) {
      case Op::CONST: stack[top++] = in.value; break;
      case Op::VAR: stack[top++] = ctx.values[static_cast<std::size_t>(in.index)]; break;
      case Op::TIME: stack[top++] = ctx.time; break;
      case Op::DURATION: stack[top++] = ctx.duration; break;
      case Op::ADD: { double b = pop(); stack[top - 1] += b; break; }
      case Op::SUB: { double b = pop(); stack[top - 1] -= b; break; }
      case Op::MUL: { double b = pop(); stack[top - 1] *= b; break; }
      case Op::DIV: { double b = pop(); stack[top - 1] /= b; break; }
      case Op::NEG: stack[top - 1] = -stack[top - 1]; break;
      case Op::POW: {
        // x^2 is common (the rover's power squared) and pow is slow; both
        // are correctly rounded, so x * x gives the same bits.
        double b = pop();
        double& a = stack[top - 1];
        a = b == 2.0 ? a * a : std::pow(a, b);
        break;
      }
      case Op::SQRT: stack[top - 1] = std::sqrt(stack[top - 1]); break;
      case Op::EXP: stack[top - 1] = std::exp(stack[top - 1]); break;
      case Op::LOG: stack[top - 1] = std::log(stack[top - 1]); break;
      case Op::SIN: stack[top - 1] = std::sin(stack[top - 1]); break;
      case Op::COS: stack[top - 1] = std::cos(stack[top - 1]); break;
      case Op::TAN: stack[top - 1] = std::tan(stack[top - 1]); break;
      case Op::ATAN2: { double x = pop(); stack[top - 1] = std::atan2(stack[top - 1], x); break; }
      case Op::ABS: stack[top - 1] = std::fabs(stack[top - 1]); break;
      case Op::MIN:
      case Op::MAX: {
        std::size_t n = in.arity;
        double r = stack[top - n];
        for (std::size_t i = top - n + 1; i < top; ++i) {
          r = in.op == Op::MIN ? std::min(r, stack[i]) : std::max(r, stack[i]);
        }
        top -= n;
        stack[top++] = r;
        break;
      }
      case Op::EXTERNAL: {
        const ExternalFunction& f = (*ctx.externals)[static_cast<std::size_t>(in.index)];
        top -= in.arity;
        double r = f.fn(stack.data() + top, static_cast<int>(in.arity));
        stack[top++] = r;
        break;
      }
    }
  }
  assert(top == 1);
  return stack[0];
}

bool compare(double lhs, CmpOp op, double rhs) {
  switch (op) {
    case CmpOp::LT: return lhs < rhs;
    case CmpOp::LE: return lhs <= rhs;
    case CmpOp::EQ: return lhs == rhs;
    case CmpOp::NE: return lhs != rhs;
    case CmpOp::GE: return lhs >= rhs;
    case CmpOp::GT: return lhs > rhs;
  }
  return false;
}

bool holds(const Condition& c, const std::vector<bool>& atoms, const EvalContext& ctx) {
  return holds_with(c, atoms, ctx, compare);
}

const char* to_string(CmpOp op) {
  switch (op) {
    case CmpOp::LT: return "<";
    case CmpOp::LE: return "<=";
    case CmpOp::EQ: return "=";
    case CmpOp::NE: return "!=";
    case CmpOp::GE: return ">=";
    case CmpOp::GT: return ">";
  }
  return "?";
}

}  // namespace pddl::core
