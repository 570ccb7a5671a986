#include "core/typecheck/typecheck.h"

#include "parser/parse.h"

#include <algorithm>
#include <functional>
#include <set>
#include <utility>

namespace pddl::core {

namespace {

// How many arguments a built-in takes: {min, max}; max < 0 = unbounded.
std::pair<int, int> builtin_arity(const std::string& name) {
  if (name == "-") return {1, 2};
  if (name == "+" || name == "*") return {1, -1};
  if (name == "/" || name == "^" || name == "atan2") return {2, 2};
  if (name == "min" || name == "max") return {1, -1};
  return {1, 1};  // sqrt exp log sin cos tan abs
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

struct Var {
  std::string name;
  TypeSet types;
};

// Where an expression sits, for messages and for what it may contain.
struct Ctx {
  std::string where;          // "precondition of event 'fall'"
  bool durative = false;      // ?duration is a number here
  bool problem = false;       // problem objects are visible
};

class Checker {
 public:
  Checker(const ast::Domain& d, const ast::Problem* p, DiagnosticSink& sink)
      : domain_(d), problem_(p), sink_(sink) {}

  SymbolTable run() {
    // Requirement flags and a missing :requirements are the parser's to report.
    symbols_ = declare_symbols(domain_, problem_, sink_);
    if (problem_ != nullptr) {
      check_domain_name(domain_, *problem_, sink_);
      problem_reads_ = names_read_by_problem(*problem_);
    }
    check_domain_bodies();
    if (problem_ != nullptr) check_problem();
    return std::move(symbols_);
  }

 private:
  // Resolves a declared type list; unknown names are errors.
  TypeSet resolve_types(const std::vector<std::string>& names, const ast::SourceLocation& loc,
                        const std::string& where) {
    TypeSet out;
    for (const std::string& n : names) {
      auto id = symbols_.type_id(n);
      if (!id) {
        sink_.error(loc, "unknown type '" + n + "' in " + where);
        continue;
      }
      out.push_back(*id);
    }
    if (out.empty()) out.push_back(SymbolTable::kObjectType);
    return out;
  }

  // --- bodies --------------------------------------------------------------

  void check_domain_bodies() {
    std::set<std::string> op_names;
    for (const ast::Operator& op : domain_.operators) {
      std::string kind = ast::to_string(op.kind);
      if (!op_names.insert(op.name).second) {
        sink_.error(op.loc, "duplicate " + kind + " name '" + op.name + "'");
      }
      std::string who = kind + " '" + op.name + "'";
      scope_.clear();
      push_vars(op.params, "parameters of " + who);
      bool durative = op.kind == ast::OperatorKind::DURATIVE_ACTION;
      if (durative && op.duration) {
        check_condition(*op.duration, {"duration of " + who, true, false}, 2);
      }
      if (op.condition) {
        std::string part = durative ? "condition of " : "precondition of ";
        check_condition(*op.condition, {part + who, durative, false}, durative ? 1 : 0);
      }
      if (op.effect) check_effect(*op.effect, {"effect of " + who, durative, false}, op.kind, 0);
    }
    for (const ast::DerivedPredicate& d : domain_.derived) {
      scope_.clear();
      std::string who = "derived predicate '" + d.head.name + "'";
      push_vars(d.head.params, who);
      check_condition(d.condition, {who, false, false}, 0);
    }
    for (const ast::GlobalConstraint& g : domain_.global_constraints) {
      check_global_constraint(g, false);
    }
  }

  void check_global_constraint(const ast::GlobalConstraint& g, bool problem) {
    scope_.clear();
    std::string who = "constraint '" + g.name + "'";
    push_vars(g.params, who);
    check_condition(g.condition, {who, false, problem}, 0);
  }

  void check_problem() {
    scope_.clear();
    for (const ast::InitElement& e : problem_->init) check_init(e);
    if (problem_->goal) check_condition(*problem_->goal, {"goal", false, true}, 0);
    if (problem_->metric) check_num(problem_->metric->expr, {"metric", false, true}, false);
    for (const ast::GlobalConstraint& g : problem_->global_constraints) {
      check_global_constraint(g, true);
    }
  }

  void check_init(const ast::InitElement& e) {
    Ctx ctx{"init", false, true};
    switch (e.kind) {
      case ast::InitKind::ATOM:
      case ast::InitKind::NOT_ATOM:
        // Problems written for a sibling domain state facts it lacks;
        // nothing can read them, so they are dropped (the grounder skips them).
        // Unless the goal, metric or a constraint reads it: then the first
        // use declares it (check_atom).
        if (!symbols_.predicate_id(e.name)) {
          auto id = symbols_.alias_predicate(e.name);
          if (!id && !problem_reads_.count(e.name)) {
            sink_.tolerated(e.loc, "undeclared predicate '" + e.name + "' in init is ignored");
            break;
          }
          if (id) {
            sink_.tolerated(e.loc, "predicate '" + e.name + "' is declared as '" +
                                       symbols_.predicates[static_cast<std::size_t>(*id)].name + "'");
          }
        }
        check_atom(e.name, e.args, e.loc, ctx, false);
        break;
      case ast::InitKind::ASSIGN:
        if (e.args.size() == 2) {
          const ast::Expr& f = e.args[0];
          bool named = f.kind == ast::ExprKind::APPLY || f.kind == ast::ExprKind::NAME;
          if (named && !symbols_.function_id(f.name) && !resolve_function(f) &&
              !problem_reads_.count(f.name)) {
            sink_.tolerated(f.loc, "undeclared function '" + f.name + "' in init is ignored");
            break;
          }
          check_fluent_target(e.args[0], ctx);
          check_num(e.args[1], ctx, false);
        }
        break;
      case ast::InitKind::TIMED:
        if (e.time < 0) sink_.error(e.loc, "timed initial literal at negative time");
        for (const ast::InitElement& k : e.kids) check_init(k);
        break;
    }
  }

  void push_vars(const std::vector<ast::TypedName>& vars, const std::string& where) {
    for (const ast::TypedName& v : vars) {
      for (const Var& s : scope_) {
        if (s.name == v.name) sink_.error(v.loc, "duplicate variable '" + v.name + "' in " + where);
      }
      scope_.push_back({v.name, resolve_types(v.types, v.loc, where)});
    }
  }

  const Var* find_var(const std::string& name) const {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if (it->name == name) return &*it;
    }
    return nullptr;
  }

  // Untidy input that ENHSP reads: under --strict the error as it always
  // was, otherwise a warning that also says what was assumed.
  void tolerate(const ast::SourceLocation& loc, const std::string& error, const std::string& assumed) {
    if (sink_.strict()) {
      sink_.error(loc, error);
    } else {
      sink_.tolerated(loc, error + "; " + assumed + " (tolerated)");
    }
  }

  // The type(s) an argument has where it is used: a variable's, an object's,
  // else `object`.
  TypeSet use_types(const ast::Expr& a) const {
    if (a.kind == ast::ExprKind::VARIABLE) {
      if (const Var* v = find_var(a.name)) return v->types;
    } else if (a.kind == ast::ExprKind::NAME) {
      if (auto id = symbols_.object_id(a.name)) return symbols_.object_types[static_cast<std::size_t>(*id)];
    }
    return {SymbolTable::kObjectType};
  }

  // "(at rover waypoint)": the declaration a first use implies.
  std::vector<TypeSet> use_signature(const std::string& name, const std::vector<ast::Expr>& args,
                                     std::string& text) const {
    std::vector<TypeSet> params;
    text = "(";
    text += name;
    for (const ast::Expr& a : args) {
      params.push_back(use_types(a));
      text += ' ';
      text += symbols_.type_set_name(params.back());
    }
    text += ')';
    return params;
  }

  // A predicate used but never declared: declared from this first use (as
  // ENHSP reads it); it is false wherever nothing asserts it.
  std::optional<int> declare_predicate(const std::string& name, const std::vector<ast::Expr>& args,
                                       const ast::SourceLocation& loc, const Ctx& ctx) {
    const std::string error = "unknown predicate '" + name + "' in " + ctx.where;
    if (sink_.strict()) {
      sink_.error(loc, error);
      return std::nullopt;
    }
    std::string text;
    std::vector<TypeSet> params = use_signature(name, args, text);
    tolerate(loc, error, "declared from this use as " + text + ", false wherever nothing makes it true");
    return symbols_.add_predicate({name, std::move(params), false});
  }

  // The same for a function written `(f args)`. A bare unknown name stays an
  // error: it is as likely a misspelt object.
  std::optional<int> declare_function(const ast::Expr& e, const Ctx& ctx) {
    const std::string error = "unknown function '" + e.name + "' in " + ctx.where;
    if (sink_.strict() || e.kind != ast::ExprKind::APPLY) {
      sink_.error(e.loc, error);
      return std::nullopt;
    }
    std::string text;
    std::vector<TypeSet> params = use_signature(e.name, e.args, text);
    tolerate(e.loc, error, "declared from this use as " + text);
    return symbols_.add_function({e.name, std::move(params), true});
  }

  // An object-valued term (argument of a predicate or fluent, side of object equality).
  void check_term(const ast::Expr& e, const TypeSet* expected, const std::string& what,
                  const Ctx& ctx) {
    switch (e.kind) {
      case ast::ExprKind::VARIABLE: {
        const Var* v = find_var(e.name);
        if (v == nullptr) {
          if (e.name == "?duration" && ctx.durative) {
            sink_.error(e.loc, what + " must be an object, not ?duration, in " + ctx.where);
          } else {
            sink_.error(e.loc, "unknown variable '" + e.name + "' in " + ctx.where);
          }
          return;
        }
        if (expected != nullptr && !symbols_.types_overlap(v->types, *expected)) {
          tolerate(e.loc, what + " expects type '" + symbols_.type_set_name(*expected) +
                              "' but variable '" + e.name + "' has type '" +
                              symbols_.type_set_name(v->types) + "' in " + ctx.where,
                   "read as written");
        }
        return;
      }
      case ast::ExprKind::NAME: {
        auto id = symbols_.object_id(e.name);
        if (!id || (!ctx.problem && static_cast<std::size_t>(*id) >= symbols_.constant_count)) {
          sink_.error(e.loc, "unknown object '" + e.name + "' in " + ctx.where);
          return;
        }
        if (expected != nullptr && !symbols_.object_fits(*id, *expected)) {
          tolerate(e.loc, what + " expects type '" + symbols_.type_set_name(*expected) + "' but '" +
                              e.name + "' has type '" +
                              symbols_.type_set_name(symbols_.object_types[*id]) + "' in " + ctx.where,
                   "read as written");
        }
        return;
      }
      default:
        sink_.error(e.loc, what + " must be an object in " + ctx.where);
    }
  }

  void check_args(const std::string& kind, const std::string& name,
                  const std::vector<TypeSet>& params, const std::vector<ast::Expr>& args,
                  const ast::SourceLocation& loc, const Ctx& ctx) {
    if (params.size() != args.size()) {
      sink_.error(loc, kind + " '" + name + "' takes " + plural(params.size(), "argument") +
                           " but " + std::to_string(args.size()) + " given in " + ctx.where);
      return;
    }
    for (std::size_t i = 0; i < args.size(); ++i) {
      check_term(args[i], &params[i],
                 "argument " + std::to_string(i + 1) + " of " + kind + " '" + name + "'", ctx);
    }
  }

  void check_atom(const std::string& name, const std::vector<ast::Expr>& args,
                  const ast::SourceLocation& loc, const Ctx& ctx, bool in_effect) {
    auto id = symbols_.predicate_id(name);
    if (!id && (id = symbols_.alias_predicate(name))) {
      sink_.tolerated(loc, "predicate '" + name + "' is declared as '" +
                               symbols_.predicates[static_cast<std::size_t>(*id)].name + "'");
    }
    if (!id && !(id = declare_predicate(name, args, loc, ctx))) return;
    const PredicateSymbol& p = symbols_.predicates[static_cast<std::size_t>(*id)];
    if (in_effect && p.derived) {
      sink_.error(loc, "derived predicate '" + name + "' cannot be changed in " + ctx.where);
    }
    check_args("predicate", name, p.params, args, loc, ctx);
  }

  // The target of an assignment: a numeric fluent, parenthesised or bare.
  void check_fluent_target(const ast::Expr& e, const Ctx& ctx) {
    if (e.kind != ast::ExprKind::APPLY && e.kind != ast::ExprKind::NAME) {
      sink_.error(e.loc, "the target of an assignment must be a numeric fluent in " + ctx.where);
      return;
    }
    auto id = resolve_function(e);
    if (!id && !(id = declare_function(e, ctx))) return;
    const FunctionSymbol& fs = symbols_.functions[static_cast<std::size_t>(*id)];
    if (!fs.numeric) {
      sink_.error(e.loc, "object-valued function '" + e.name + "' is not supported in " +
                             ctx.where);
      return;
    }
    // A bare head `(decrease soc 1)` was already reported by the parser.
    check_args("function", e.name, fs.params, e.args, e.loc, ctx);
  }

  // A declared function, or one whose name differs only in '_' for '-'.
  std::optional<int> resolve_function(const ast::Expr& e) {
    auto id = symbols_.function_id(e.name);
    if (!id && (id = symbols_.alias_function(e.name))) {
      sink_.tolerated(e.loc, "function '" + e.name + "' is declared as '" +
                                 symbols_.functions[static_cast<std::size_t>(*id)].name + "'");
    }
    return id;
  }

  // A numeric expression. `rate` is true where #t may appear (a continuous effect).
  void check_num(const ast::Expr& e, const Ctx& ctx, bool rate) {
    switch (e.kind) {
      case ast::ExprKind::NUMBER: return;
      case ast::ExprKind::HASH_T:
        if (!rate) {
          sink_.tolerated(e.loc, "#t outside a continuous effect is read as 0 in " + ctx.where);
        }
        return;
      case ast::ExprKind::VARIABLE:
        if (e.name == "?duration" && ctx.durative) return;
        if (find_var(e.name) != nullptr) {
          sink_.error(e.loc, "variable '" + e.name + "' is an object, not a number, in " + ctx.where);
        } else {
          sink_.error(e.loc, "unknown variable '" + e.name + "' in " + ctx.where);
        }
        return;
      case ast::ExprKind::NAME: {
        if (e.name == "total-time") return;
        auto f = symbols_.object_id(e.name) ? symbols_.function_id(e.name) : resolve_function(e);
        if (f) {
          const FunctionSymbol& fs = symbols_.functions[static_cast<std::size_t>(*f)];
          if (!fs.params.empty()) {
            check_args("function", e.name, fs.params, e.args, e.loc, ctx);
          } else {
            sink_.tolerated(e.loc, "bare fluent name '" + e.name + "' (write '(" + e.name +
                                       ")') in " + ctx.where);
          }
          return;
        }
        if (symbols_.object_id(e.name)) {
          sink_.error(e.loc, "object '" + e.name + "' used as a number in " + ctx.where);
        } else {
          sink_.error(e.loc, "unknown function '" + e.name + "' in " + ctx.where);
        }
        return;
      }
      case ast::ExprKind::APPLY: break;
    }
    if (symbols_.classify_apply(e.name) == ApplyKind::UNKNOWN) resolve_function(e);
    switch (symbols_.classify_apply(e.name)) {
      case ApplyKind::FLUENT: {
        const FunctionSymbol& fs = symbols_.functions[*symbols_.function_id(e.name)];
        if (!fs.numeric) {
          sink_.error(e.loc, "object-valued function '" + e.name + "' is not supported in " +
                                 ctx.where);
          return;
        }
        check_args("function", e.name, fs.params, e.args, e.loc, ctx);
        return;
      }
      case ApplyKind::BUILTIN:
        check_builtin_arity(e, ctx);
        for (const ast::Expr& a : e.args) check_num(a, ctx, rate);
        return;
      case ApplyKind::EXTERNAL: {
        const ExternalSymbol& x = symbols_.externals[*symbols_.external_id(e.name)];
        if (static_cast<int>(e.args.size()) != x.arity) {
          sink_.error(e.loc, "external function '" + e.name + "' takes " +
                                 plural(static_cast<std::size_t>(x.arity), "argument") + " but " +
                                 std::to_string(e.args.size()) + " given in " + ctx.where);
        }
        for (const ast::Expr& a : e.args) check_num(a, ctx, false);
        return;
      }
      case ApplyKind::TOTAL_TIME:
        if (!e.args.empty()) sink_.error(e.loc, "'total-time' takes no arguments in " + ctx.where);
        return;
      case ApplyKind::UNKNOWN:
        if (declare_function(e, ctx)) check_num(e, ctx, rate);  // now a fluent
        return;
    }
  }

  void check_builtin_arity(const ast::Expr& e, const Ctx& ctx) {
    auto [lo, hi] = builtin_arity(e.name);
    int n = static_cast<int>(e.args.size());
    if (n >= lo && (hi < 0 || n <= hi)) return;
    std::string want = hi < 0    ? "at least " + plural(static_cast<std::size_t>(lo), "argument")
                       : lo == hi ? plural(static_cast<std::size_t>(lo), "argument")
                                  : std::to_string(lo) + " or " + std::to_string(hi) + " arguments";
    sink_.error(e.loc, "'" + e.name + "' takes " + want + " but " + std::to_string(n) + " given in " + ctx.where);
  }

  // True if `e` denotes an object (so `(= e other)` is object equality).
  bool is_object_term(const ast::Expr& e, const Ctx& ctx) const {
    if (e.kind == ast::ExprKind::VARIABLE) return !(e.name == "?duration" && ctx.durative);
    if (e.kind == ast::ExprKind::NAME) {
      return symbols_.object_id(e.name).has_value() && !symbols_.function_id(e.name);
    }
    return false;
  }

  // `tags`: 0 = no time tags allowed, 1 = tags expected here (durative
  // condition), 2 = inside a tag (or a duration constraint).
  void check_condition(const ast::Condition& c, const Ctx& ctx, int tags) {
    using K = ast::ConditionKind;
    switch (c.kind) {
      case K::TRUE: return;
      case K::AND:
        for (const ast::Condition& k : c.kids) check_condition(k, ctx, tags);
        return;
      case K::OR:
      case K::NOT:
      case K::IMPLY:
        for (const ast::Condition& k : c.kids) check_condition(k, ctx, tags == 1 ? 2 : tags);
        if (tags == 1) {
          sink_.tolerated(c.loc, "condition without 'at start', 'at end' or 'over all' is read as "
                                 "'at start' in " + ctx.where);
        }
        return;
      case K::EXISTS:
      case K::FORALL: {
        std::size_t mark = scope_.size();
        push_vars(c.vars, ctx.where);
        for (const ast::Condition& k : c.kids) check_condition(k, ctx, tags);
        scope_.resize(mark);
        return;
      }
      case K::ATOM:
        if (tags == 1) untimed(c, ctx);
        check_atom(c.name, c.args, c.loc, ctx, false);
        return;
      case K::COMPARE: {
        if (tags == 1) untimed(c, ctx);
        if (c.args.size() != 2) return;
        bool a = is_object_term(c.args[0], ctx), b = is_object_term(c.args[1], ctx);
        if (c.name == "=" && (a || b)) {
          if (a && b) {
            check_term(c.args[0], nullptr, "", ctx);
            check_term(c.args[1], nullptr, "", ctx);
          } else {
            sink_.error(c.loc, "'=' compares an object with a number in " + ctx.where);
          }
          return;
        }
        check_num(c.args[0], ctx, false);
        check_num(c.args[1], ctx, false);
        return;
      }
      case K::AT_START:
      case K::AT_END:
      case K::OVER_ALL:
        if (tags != 1) {
          const char* tag = c.kind == K::AT_START ? "at start"
                            : c.kind == K::AT_END ? "at end" : "over all";
          sink_.error(c.loc, std::string("'") + tag + "' is not allowed here, in " + ctx.where);
        }
        for (const ast::Condition& k : c.kids) check_condition(k, ctx, 2);
        return;
      case K::PREFERENCE:
        for (const ast::Condition& k : c.kids) check_condition(k, ctx, tags);
        return;
      case K::MODAL:
        sink_.error(c.loc, "'" + c.name + "' is only allowed in :constraints, not in " + ctx.where);
        return;
    }
  }

  void untimed(const ast::Condition& c, const Ctx& ctx) {
    sink_.tolerated(c.loc, "condition without 'at start', 'at end' or 'over all' is read as "
                           "'at start' in " + ctx.where);
  }

  // `tags`: 0 = outside any time tag, 1 = inside at start / at end.
  void check_effect(const ast::Effect& e, const Ctx& ctx, ast::OperatorKind kind, int tags) {
    using K = ast::EffectKind;
    bool durative = kind == ast::OperatorKind::DURATIVE_ACTION;
    switch (e.kind) {
      case K::AND:
        for (const ast::Effect& k : e.kids) check_effect(k, ctx, kind, tags);
        return;
      case K::ADD:
      case K::DELETE:
        check_atom(e.name, e.args, e.loc, ctx, true);
        return;
      case K::FORALL: {
        std::size_t mark = scope_.size();
        push_vars(e.vars, ctx.where);
        for (const ast::Effect& k : e.kids) check_effect(k, ctx, kind, tags);
        scope_.resize(mark);
        return;
      }
      case K::WHEN:
        for (const ast::Condition& c : e.condition) {
          check_condition(c, ctx, durative && tags == 0 ? 1 : (durative ? 2 : 0));
        }
        for (const ast::Effect& k : e.kids) check_effect(k, ctx, kind, tags);
        return;
      case K::ASSIGN:
      case K::INCREASE:
      case K::DECREASE:
      case K::SCALE_UP:
      case K::SCALE_DOWN: {
        if (e.args.size() != 2) return;
        check_fluent_target(e.args[0], ctx);
        bool rate = (e.kind == K::INCREASE || e.kind == K::DECREASE) && tags == 0 &&
                    (durative || kind == ast::OperatorKind::PROCESS);
        check_num(e.args[1], ctx, rate);
        return;
      }
      case K::AT_START:
      case K::AT_END:
        if (!durative || tags != 0) {
          sink_.error(e.loc, std::string("'") + (e.kind == K::AT_START ? "at start" : "at end") +
                                 "' is not allowed here, in " + ctx.where);
        }
        for (const ast::Effect& k : e.kids) check_effect(k, ctx, kind, 1);
        return;
    }
  }

  const ast::Domain& domain_;
  const ast::Problem* problem_;
  DiagnosticSink& sink_;
  SymbolTable symbols_;
  std::vector<Var> scope_;
  std::set<std::string> problem_reads_;  // names_read_by_problem()
};

}  // namespace

bool is_builtin_function(const std::string& name) {
  static const std::set<std::string> kBuiltins = {"+",   "-",   "*",   "/",   "^",   "sqrt",
                                                  "exp", "log", "sin", "cos", "tan", "atan2",
                                                  "abs", "min", "max"};
  return kBuiltins.count(name) > 0;
}

SymbolTable typecheck(const ast::Domain& domain, const ast::Problem* problem,
                      DiagnosticSink& sink) {
  return Checker(domain, problem, sink).run();
}

}  // namespace pddl::core
