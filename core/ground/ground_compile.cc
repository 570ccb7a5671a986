#include "core/ground/ground_compile.h"

#include <cmath>
#include <limits>

#include "core/task/expression.h"

namespace pddl::core::grounding {

int KeyTable::intern(const Key& key) {
  auto [it, inserted] = ids_.emplace(key, static_cast<int>(keys_.size()));
  if (inserted) keys_.push_back(key);
  return it->second;
}

std::optional<int> KeyTable::find(const Key& key) const {
  auto it = ids_.find(key);
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

void FluentReads::note(int var, const ast::SourceLocation& loc) {
  const auto i = static_cast<std::size_t>(var);
  if (first.size() <= i) {
    first.resize(i + 1);
    outside_metric.resize(i + 1, false);
  }
  if (first[i].line == 0) first[i] = loc;
  if (!in_metric) outside_metric[i] = true;
}

std::optional<int> Binding::lookup(const std::string& name) const {
  for (auto it = vars.rbegin(); it != vars.rend(); ++it) {
    if (it->first == name) return it->second;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Condition construction with simplification.

Condition make_true() { return Condition{}; }

Condition make_false() {
  Condition c;
  c.kind = Condition::Kind::FALSE;
  return c;
}

namespace {
Condition make_junction(std::vector<Condition> kids, Condition::Kind kind) {
  using K = Condition::Kind;
  K absorbing = kind == K::AND ? K::FALSE : K::TRUE;
  K neutral = kind == K::AND ? K::TRUE : K::FALSE;
  Condition out;
  out.kind = kind;
  for (Condition& k : kids) {
    if (k.kind == absorbing) return k;
    if (k.kind == neutral) continue;
    if (k.kind == kind) {
      for (Condition& g : k.kids) out.kids.push_back(std::move(g));
    } else {
      out.kids.push_back(std::move(k));
    }
  }
  if (out.kids.empty()) {
    Condition n;
    n.kind = neutral;
    return n;
  }
  if (out.kids.size() == 1) return std::move(out.kids[0]);
  return out;
}

CmpOp negate(CmpOp op) {
  switch (op) {
    case CmpOp::LT: return CmpOp::GE;
    case CmpOp::LE: return CmpOp::GT;
    case CmpOp::EQ: return CmpOp::NE;
    case CmpOp::NE: return CmpOp::EQ;
    case CmpOp::GE: return CmpOp::LT;
    case CmpOp::GT: return CmpOp::LE;
  }
  return op;
}

std::optional<CmpOp> parse_cmp(const std::string& s) {
  if (s == "<") return CmpOp::LT;
  if (s == "<=") return CmpOp::LE;
  if (s == "=") return CmpOp::EQ;
  if (s == ">=") return CmpOp::GE;
  if (s == ">") return CmpOp::GT;
  return std::nullopt;
}

std::optional<Op> unary_builtin(const std::string& n) {
  if (n == "sqrt") return Op::SQRT;
  if (n == "exp") return Op::EXP;
  if (n == "log") return Op::LOG;
  if (n == "sin") return Op::SIN;
  if (n == "cos") return Op::COS;
  if (n == "tan") return Op::TAN;
  if (n == "abs") return Op::ABS;
  return std::nullopt;
}

bool foldable(const std::vector<NumExpr>& args) {
  for (const NumExpr& a : args) {
    if (!a.is_constant()) return false;
  }
  return true;
}
}  // namespace

Condition make_and(std::vector<Condition> kids) {
  return make_junction(std::move(kids), Condition::Kind::AND);
}
Condition make_or(std::vector<Condition> kids) {
  return make_junction(std::move(kids), Condition::Kind::OR);
}

// ---------------------------------------------------------------------------
// Numeric code.

NumExpr constant(double v) {
  NumExpr e;
  e.code.push_back({Op::CONST, 0, -1, v});
  return e;
}

NumExpr combine(Op op, std::vector<NumExpr> args) {
  NumExpr out;
  for (NumExpr& a : args) out.code.insert(out.code.end(), a.code.begin(), a.code.end());
  Instr in;
  in.op = op;
  if (op == Op::MIN || op == Op::MAX || op == Op::EXTERNAL) {
    in.arity = static_cast<std::uint16_t>(args.size());
  }
  out.code.push_back(in);
  // Fold: every operand constant and the operator pure (externals are not
  // assumed pure enough to be called at grounding time).
  if (op != Op::EXTERNAL && foldable(args)) {
    EvalContext ctx;
    return constant(evaluate(out, ctx));
  }
  return out;
}

std::size_t stack_depth(const NumExpr& e) {
  std::size_t depth = 0, max = 0;
  for (const Instr& in : e.code) {
    switch (in.op) {
      case Op::CONST: case Op::VAR: case Op::TIME: case Op::DURATION: ++depth; break;
      case Op::ADD: case Op::SUB: case Op::MUL: case Op::DIV: case Op::POW: case Op::ATAN2:
        --depth;
        break;
      case Op::MIN: case Op::MAX: case Op::EXTERNAL:
        depth = depth + 1 - in.arity;
        break;
      default: break;  // unary
    }
    if (depth > max) max = depth;
  }
  return max;
}

bool contains_hash_t(const ast::Expr& e) {
  if (e.kind == ast::ExprKind::HASH_T) return true;
  for (const ast::Expr& a : e.args) {
    if (contains_hash_t(a)) return true;
  }
  return false;
}

void Compiler::error(const ast::SourceLocation& loc, const std::string& message) {
  std::string key = loc.file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) +
                    " " + message;
  if (reported_.insert(key).second) sink_.error(loc, message);
  ++errors_;
}

std::optional<int> Compiler::term(const ast::Expr& e, const Binding& b) const {
  if (e.kind == ast::ExprKind::VARIABLE) return b.lookup(e.name);
  if (e.kind == ast::ExprKind::NAME) return symbols_.object_id(e.name);
  return std::nullopt;
}

std::optional<Key> Compiler::atom_key(const std::string& pred, const std::vector<ast::Expr>& args,
                                      const Binding& b) const {
  auto p = symbols_.predicate_id(pred);
  if (!p) return std::nullopt;
  Key k{*p, {}};
  for (const ast::Expr& a : args) {
    auto o = term(a, b);
    if (!o) return std::nullopt;
    k.args.push_back(*o);
  }
  return k;
}

std::optional<int> Compiler::fluent_target(const ast::Expr& e, const Binding& b) {
  auto f = symbols_.function_id(e.name);
  if (!f) return std::nullopt;
  Key k{*f, {}};
  for (const ast::Expr& a : e.args) {
    auto o = term(a, b);
    if (!o) return std::nullopt;
    k.args.push_back(*o);
  }
  return numvars_.intern(k);
}

NumExpr Compiler::num(const ast::Expr& e, const Binding& b) {
  switch (e.kind) {
    case ast::ExprKind::NUMBER: return constant(e.number);
    case ast::ExprKind::HASH_T: return constant(0.0);
    case ast::ExprKind::VARIABLE: {
      NumExpr d;
      d.code.push_back({Op::DURATION, 0, -1, 0.0});
      return d;  // the checker allowed only ?duration here
    }
    case ast::ExprKind::NAME:
    case ast::ExprKind::APPLY: break;
  }
  ApplyKind kind = e.kind == ast::ExprKind::NAME
                       ? (symbols_.function_id(e.name) ? ApplyKind::FLUENT
                                                       : ApplyKind::TOTAL_TIME)
                       : symbols_.classify_apply(e.name);
  switch (kind) {
    case ApplyKind::TOTAL_TIME: {
      NumExpr t;
      t.code.push_back({Op::TIME, 0, -1, 0.0});
      return t;
    }
    case ApplyKind::FLUENT: {
      int f = *symbols_.function_id(e.name);
      Key k{f, {}};
      for (const ast::Expr& a : e.args) {
        auto o = term(a, b);
        if (!o) return constant(std::numeric_limits<double>::quiet_NaN());
        k.args.push_back(*o);
      }
      if (statics_.function_static[static_cast<std::size_t>(f)]) {
        auto it = statics_.init_values.find(k);
        if (it != statics_.init_values.end()) return constant(it->second);
        reads.unvalued_static.emplace(k, e.loc);  // undefined for good
        if (reads.in_metric) reads.unvalued_in_metric.push_back(k);
        return constant(std::numeric_limits<double>::quiet_NaN());
      }
      NumExpr v;
      v.code.push_back({Op::VAR, 0, numvars_.intern(k), 0.0});
      reads.note(v.code[0].index, e.loc);
      return v;
    }
    case ApplyKind::EXTERNAL: {
      std::vector<NumExpr> args;
      for (const ast::Expr& a : e.args) args.push_back(num(a, b));
      NumExpr out = combine(Op::EXTERNAL, std::move(args));
      out.code.back().index = *symbols_.external_id(e.name);
      return out;
    }
    case ApplyKind::BUILTIN: break;
    case ApplyKind::UNKNOWN: return constant(std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<NumExpr> args;
  for (const ast::Expr& a : e.args) args.push_back(num(a, b));
  const std::string& n = e.name;
  if (auto u = unary_builtin(n)) return combine(*u, std::move(args));
  if (n == "-" && args.size() == 1) return combine(Op::NEG, std::move(args));
  if (n == "min" || n == "max") return combine(n == "min" ? Op::MIN : Op::MAX, std::move(args));
  if (n == "^") return combine(Op::POW, std::move(args));
  if (n == "atan2") return combine(Op::ATAN2, std::move(args));
  Op op = n == "+" ? Op::ADD : n == "-" ? Op::SUB : n == "*" ? Op::MUL : Op::DIV;
  // n-ary + and * associate to the left; the checker ensured at least one operand.
  NumExpr acc = std::move(args[0]);
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::vector<NumExpr> pair;
    pair.push_back(std::move(acc));
    pair.push_back(std::move(args[i]));
    acc = combine(op, std::move(pair));
  }
  return acc;
}

std::optional<NumExpr> Compiler::rate(const ast::Expr& e, const Binding& b,
                                      const std::string& where) {
  auto fail = [&]() -> std::optional<NumExpr> {
    error(e.loc, "continuous effect must be linear in #t (a rate times #t) in " + where);
    return std::nullopt;
  };
  if (e.kind == ast::ExprKind::HASH_T) return constant(1.0);
  if (e.kind != ast::ExprKind::APPLY || symbols_.classify_apply(e.name) != ApplyKind::BUILTIN) {
    return fail();
  }
  const std::string& n = e.name;
  std::vector<bool> has_t;
  std::size_t count = 0;
  for (const ast::Expr& a : e.args) {
    has_t.push_back(contains_hash_t(a));
    if (has_t.back()) ++count;
  }
  if (n == "*") {
    if (count != 1) return fail();
    std::vector<NumExpr> factors;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      if (has_t[i]) {
        auto r = rate(e.args[i], b, where);
        if (!r) return std::nullopt;
        // #t itself leaves a factor 1: not multiplied into every evaluation
        // of the rate (1 * x is x exactly, so no value changes).
        if (r->is_constant() && r->code[0].value == 1.0) continue;
        factors.push_back(std::move(*r));
      } else {
        factors.push_back(num(e.args[i], b));
      }
    }
    if (factors.empty()) return constant(1.0);
    NumExpr acc = std::move(factors[0]);
    for (std::size_t i = 1; i < factors.size(); ++i) {
      std::vector<NumExpr> pair;
      pair.push_back(std::move(acc));
      pair.push_back(std::move(factors[i]));
      acc = combine(Op::MUL, std::move(pair));
    }
    return acc;
  }
  if (n == "/" && e.args.size() == 2 && has_t[0] && !has_t[1]) {
    auto r = rate(e.args[0], b, where);
    if (!r) return std::nullopt;
    std::vector<NumExpr> pair;
    pair.push_back(std::move(*r));
    pair.push_back(num(e.args[1], b));
    return combine(Op::DIV, std::move(pair));
  }
  if ((n == "+" || n == "-") && count == e.args.size()) {
    std::vector<NumExpr> terms;
    for (const ast::Expr& a : e.args) {
      auto r = rate(a, b, where);
      if (!r) return std::nullopt;
      terms.push_back(std::move(*r));
    }
    if (n == "-" && terms.size() == 1) return combine(Op::NEG, std::move(terms));
    NumExpr acc = std::move(terms[0]);
    for (std::size_t i = 1; i < terms.size(); ++i) {
      std::vector<NumExpr> pair;
      pair.push_back(std::move(acc));
      pair.push_back(std::move(terms[i]));
      acc = combine(n == "+" ? Op::ADD : Op::SUB, std::move(pair));
    }
    return acc;
  }
  return fail();
}

// ---------------------------------------------------------------------------
// Conditions.

Condition Compiler::atom(const ast::Condition& c, const Binding& b, bool positive) {
  auto key = atom_key(c.name, c.args, b);
  if (!key) return make_false();
  if (statics_.predicate_static[static_cast<std::size_t>(key->symbol)]) {
    bool value = statics_.init_atoms.count(*key) > 0;
    return value == positive ? make_true() : make_false();
  }
  Condition out;
  out.kind = positive ? Condition::Kind::ATOM : Condition::Kind::NOT_ATOM;
  out.atom = AtomId(atoms_.intern(*key));
  return out;
}

bool Compiler::is_object_term(const ast::Expr& e, const Binding& b) const {
  if (e.kind == ast::ExprKind::VARIABLE) return b.lookup(e.name).has_value();
  if (e.kind == ast::ExprKind::NAME) {
    return symbols_.object_id(e.name).has_value() && !symbols_.function_id(e.name);
  }
  return false;
}

Condition Compiler::compare(const ast::Condition& c, Binding& b, bool positive) {
  if (c.args.size() != 2) return make_false();
  if (c.name == "=" && is_object_term(c.args[0], b) && is_object_term(c.args[1], b)) {
    bool equal = term(c.args[0], b) == term(c.args[1], b);
    return equal == positive ? make_true() : make_false();
  }
  auto op = parse_cmp(c.name);
  if (!op) return make_false();
  Condition out;
  out.kind = Condition::Kind::COMPARE;
  out.comparison.lhs = num(c.args[0], b);
  out.comparison.op = positive ? *op : negate(*op);
  out.comparison.rhs = num(c.args[1], b);
  if (out.comparison.lhs.is_constant() && out.comparison.rhs.is_constant()) {
    bool v = core::compare(out.comparison.lhs.code[0].value, out.comparison.op,
                           out.comparison.rhs.code[0].value);
    return v ? make_true() : make_false();
  }
  return out;
}

Condition Compiler::cond(const ast::Condition& c, Binding& b, bool positive) {
  using K = ast::ConditionKind;
  switch (c.kind) {
    case K::TRUE: return positive ? make_true() : make_false();
    case K::AND:
    case K::OR: {
      std::vector<Condition> kids;
      for (const ast::Condition& k : c.kids) kids.push_back(cond(k, b, positive));
      // De Morgan: a negated AND is an OR of negations.
      return (c.kind == K::AND) == positive ? make_and(std::move(kids)) : make_or(std::move(kids));
    }
    case K::NOT: return cond(c.kids[0], b, !positive);
    case K::IMPLY: {
      // a -> b  ==  (not a) or b;  not (a -> b)  ==  a and (not b)
      std::vector<Condition> kids;
      kids.push_back(cond(c.kids[0], b, !positive));
      kids.push_back(cond(c.kids[1], b, positive));
      return positive ? make_or(std::move(kids)) : make_and(std::move(kids));
    }
    case K::EXISTS:
    case K::FORALL: {
      std::vector<Condition> kids;
      for_each_tuple(c.vars, b, [&]() { kids.push_back(cond(c.kids[0], b, positive)); });
      return (c.kind == K::FORALL) == positive ? make_and(std::move(kids))
                                               : make_or(std::move(kids));
    }
    case K::ATOM: return atom(c, b, positive);
    case K::COMPARE: return compare(c, b, positive);
    case K::AT_START:
    case K::AT_END:
    case K::OVER_ALL:
      return c.kids.empty() ? make_true() : cond(c.kids[0], b, positive);
    case K::PREFERENCE:  // soft: never required (the grounder warns)
    case K::MODAL: return make_true();
  }
  return make_true();
}

}  // namespace pddl::core::grounding
