#include "core/ground/grounder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/ground/external.h"
#include "core/ground/ground_compile.h"
#include "core/ground/ground_effects.h"
#include "core/ground/ground_reach.h"
#include "core/ground/ground_values.h"
#include "parser/printer.h"

namespace pddl::core {

namespace {

using grounding::Binding;
using grounding::Compiler;
using grounding::Key;
using grounding::KeyTable;
using grounding::StaticInfo;

// Marks the predicates and functions that some effect (or timed initial
// literal) changes; the rest are static.
void mark_changed(const ast::Effect& e, const SymbolTable& s, std::vector<bool>& preds,
                  std::vector<bool>& funcs) {
  switch (e.kind) {
    case ast::EffectKind::ADD:
    case ast::EffectKind::DELETE:
      if (auto p = s.predicate_id(e.name)) preds[static_cast<std::size_t>(*p)] = true;
      break;
    case ast::EffectKind::ASSIGN:
    case ast::EffectKind::INCREASE:
    case ast::EffectKind::DECREASE:
    case ast::EffectKind::SCALE_UP:
    case ast::EffectKind::SCALE_DOWN:
      if (!e.args.empty()) {
        if (auto f = s.function_id(e.args[0].name)) funcs[static_cast<std::size_t>(*f)] = true;
      }
      break;
    default: break;
  }
  for (const ast::Effect& k : e.kids) mark_changed(k, s, preds, funcs);
}

void mark_timed(const ast::InitElement& e, const SymbolTable& s, std::vector<bool>& preds,
                std::vector<bool>& funcs) {
  for (const ast::InitElement& k : e.kids) {
    if (k.kind == ast::InitKind::ATOM || k.kind == ast::InitKind::NOT_ATOM) {
      if (auto p = s.predicate_id(k.name)) preds[static_cast<std::size_t>(*p)] = true;
    } else if (k.kind == ast::InitKind::ASSIGN && !k.args.empty()) {
      if (auto f = s.function_id(k.args[0].name)) funcs[static_cast<std::size_t>(*f)] = true;
    }
  }
}

CmpOp flip(CmpOp op) {  // a op b  ==  b flip(op) a
  switch (op) {
    case CmpOp::LT: return CmpOp::GT;
    case CmpOp::LE: return CmpOp::GE;
    case CmpOp::GT: return CmpOp::LT;
    case CmpOp::GE: return CmpOp::LE;
    default: return op;
  }
}

std::optional<CmpOp> cmp_of(const std::string& s) {
  if (s == "<") return CmpOp::LT;
  if (s == "<=") return CmpOp::LE;
  if (s == "=") return CmpOp::EQ;
  if (s == ">=") return CmpOp::GE;
  if (s == ">") return CmpOp::GT;
  return std::nullopt;
}

bool is_duration(const ast::Expr& e) {
  return e.kind == ast::ExprKind::VARIABLE && e.name == "?duration";
}

class Grounder {
 public:
  Grounder(const ast::Domain& d, const ast::Problem& p, const SymbolTable& s,
           const GroundOptions& o, DiagnosticSink& sink)
      : domain_(d), problem_(p), symbols_(s), options_(o), sink_(sink),
        compiler_(s, statics_, atoms_, numvars_, sink) {}

  std::optional<Task> run(GroundingStats& stats) {
    auto t0 = std::chrono::steady_clock::now();
    task_.domain_name = domain_.name;
    task_.problem_name = problem_.name;
    ExternalSearch search{options_.external_dirs, options_.domain_dir, options_.use_environment};
    if (!bind_externals(symbols_, search, sink_, task_)) return std::nullopt;
    compute_statics();
    warn_ignored();
    for (const ast::Operator& op : domain_.operators) {
      ground_operator(op);
      if (failed_) return std::nullopt;
    }
    ground_axioms();
    ground_problem();
    if (failed_ || compiler_.error_count() > 0) return std::nullopt;
    if (!grounding::check_unvalued_fluents({task_, numvars_, compiler_.reads, symbols_, problem_.metric},
                                           initial_values_, sink_)) {
      return std::nullopt;
    }
    stats.instantiated = task_.actions.size() + task_.events.size() + task_.processes.size() +
                         task_.durative_actions.size();

    std::vector<bool> initial(atoms_.size(), false);
    for (const Key& k : statics_.init_atoms) {
      if (auto id = atoms_.find(k)) initial[static_cast<std::size_t>(*id)] = true;
    }
    std::vector<bool> reached = grounding::relaxed_reachable(task_, initial);
    stats.pruned_unreachable = grounding::prune_unreachable(task_, reached);
    renumber(initial);

    stats.atoms = task_.atom_names.size();
    stats.numeric_variables = task_.numvar_names.size();
    stats.actions = task_.actions.size();
    stats.events = task_.events.size();
    stats.processes = task_.processes.size();
    stats.durative_actions = task_.durative_actions.size();
    stats.axioms = task_.axioms.size();
    stats.timed_effects = task_.timed_effects.size();
    stats.global_constraints = task_.global_constraints.size();
    stats.static_predicates = static_cast<std::size_t>(
        std::count(statics_.predicate_static.begin(), statics_.predicate_static.end(), true));
    stats.static_functions = static_cast<std::size_t>(
        std::count(statics_.function_static.begin(), statics_.function_static.end(), true));
    stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(task_);
  }

 private:
  void error(const ast::SourceLocation& loc, const std::string& msg) { compiler_.error(loc, msg); }

  void compute_statics() {
    std::vector<bool> preds(symbols_.predicates.size(), false);
    std::vector<bool> funcs(symbols_.functions.size(), false);
    for (const ast::Operator& op : domain_.operators) {
      if (op.effect) mark_changed(*op.effect, symbols_, preds, funcs);
    }
    for (const ast::InitElement& e : problem_.init) {
      if (e.kind == ast::InitKind::TIMED) mark_timed(e, symbols_, preds, funcs);
    }
    for (std::size_t i = 0; i < preds.size(); ++i) {
      if (symbols_.predicates[i].derived) preds[i] = true;
    }
    statics_.predicate_static.resize(preds.size());
    statics_.function_static.resize(funcs.size());
    for (std::size_t i = 0; i < preds.size(); ++i) statics_.predicate_static[i] = !preds[i];
    for (std::size_t i = 0; i < funcs.size(); ++i) statics_.function_static[i] = !funcs[i];

    Binding none;
    std::map<Key, ast::SourceLocation> given_at;
    for (const ast::InitElement& e : problem_.init) {
      if (e.kind == ast::InitKind::ATOM) {
        if (auto k = compiler_.atom_key(e.name, e.args, none)) statics_.init_atoms.insert(*k);
      } else if (e.kind == ast::InitKind::ASSIGN && e.args.size() == 2) {
        auto f = symbols_.function_id(e.args[0].name);
        if (!f) continue;
        Key k{*f, {}};
        for (const ast::Expr& a : e.args[0].args) k.args.push_back(compiler_.term(a, none).value_or(-1));
        NumExpr v = compiler_.num(e.args[1], none);
        if (!v.is_constant()) {
          error(e.loc, "the value of an initial fluent must be a constant");
          continue;
        }
        const std::string name = grounding::fluent_text(symbols_, k);
        if (!grounding::check_finite_init(compiler_, e.args[1], name, sink_)) {
          failed_ = true;
          continue;
        }
        init_value(k, v.code[0].value, e.loc, name, given_at);
      }
    }
  }

  // A second value for a fluent in :init: the last one counts, as in VAL;
  // worth a warning when the two differ.
  void init_value(const Key& k, double value, const ast::SourceLocation& loc, const std::string& name,
                  std::map<Key, ast::SourceLocation>& given_at) {
    auto it = statics_.init_values.find(k);
    if (it != statics_.init_values.end() && it->second != value) {
      const ast::SourceLocation& first = given_at[k];
      sink_.warning(loc, name + " is given a value twice in :init: " + format_number(it->second) +
                             " at line " + std::to_string(first.line) + ", then " +
                             format_number(value) + "; the last one counts, as in VAL");
    }
    statics_.init_values[k] = value;
    given_at[k] = loc;
  }

  void warn_ignored() {
    if (domain_.constraints || problem_.constraints) {
      sink_.warning(domain_.constraints ? domain_.constraints->loc : problem_.constraints->loc,
                    "PDDL3 :constraints are not enforced and are ignored");
    }
    if (problem_.goal && has_preference(*problem_.goal)) {
      sink_.warning(problem_.goal->loc, "preferences in the goal are soft and are ignored");
    }
  }

  static bool has_preference(const ast::Condition& c) {
    if (c.kind == ast::ConditionKind::PREFERENCE) return true;
    return std::any_of(c.kids.begin(), c.kids.end(), has_preference);
  }

  // --- operators -----------------------------------------------------------

  struct Filter {
    const ast::Condition* cond;
    bool positive;
    std::size_t depth;  // how many parameters must be bound to evaluate it
  };

  // Top-level conjuncts that can be decided as soon as their parameters are
  // bound: static atoms and object (in)equalities.
  void collect_filters(const ast::Condition& c, bool positive,
                       const std::vector<ast::TypedName>& params, std::vector<Filter>& out) {
    using K = ast::ConditionKind;
    if (positive && (c.kind == K::AND || c.kind == K::AT_START || c.kind == K::AT_END ||
                     c.kind == K::OVER_ALL)) {
      for (const ast::Condition& k : c.kids) collect_filters(k, true, params, out);
      return;
    }
    if (c.kind == K::NOT && !c.kids.empty()) {
      const ast::Condition& k = c.kids[0];
      if (k.kind == K::ATOM || k.kind == K::COMPARE) collect_filters(k, !positive, params, out);
      return;
    }
    bool decidable = false;
    if (c.kind == K::ATOM) {
      auto p = symbols_.predicate_id(c.name);
      decidable = p && statics_.predicate_static[static_cast<std::size_t>(*p)];
    } else if (c.kind == K::COMPARE && c.name == "=" && c.args.size() == 2) {
      decidable = true;
      for (const ast::Expr& a : c.args) {
        bool object = a.kind == ast::ExprKind::VARIABLE ? !is_duration(a)
                      : a.kind == ast::ExprKind::NAME
                          ? symbols_.object_id(a.name) && !symbols_.function_id(a.name)
                          : false;
        decidable = decidable && object;
      }
    }
    if (!decidable) return;
    std::size_t depth = 0;
    for (const ast::Expr& a : c.args) {
      if (a.kind != ast::ExprKind::VARIABLE) continue;
      auto it = std::find_if(params.begin(), params.end(),
                             [&](const ast::TypedName& p) { return p.name == a.name; });
      if (it == params.end()) return;  // not a parameter: leave it to the full check
      depth = std::max(depth, static_cast<std::size_t>(it - params.begin()) + 1);
    }
    out.push_back({&c, positive, depth});
  }

  void ground_operator(const ast::Operator& op) {
    std::vector<Filter> filters;
    if (op.condition) collect_filters(*op.condition, true, op.params, filters);
    std::vector<std::vector<int>> domains;
    for (const ast::TypedName& p : op.params) {
      TypeSet types;
      for (const std::string& t : p.types) types.push_back(*symbols_.type_id(t));
      if (types.empty()) types.push_back(SymbolTable::kObjectType);
      domains.push_back(symbols_.objects_of(types));
    }
    Binding b;
    enumerate(op, domains, filters, b);
  }

  void enumerate(const ast::Operator& op, const std::vector<std::vector<int>>& domains,
                 const std::vector<Filter>& filters, Binding& b) {
    std::size_t k = b.vars.size();
    for (const Filter& f : filters) {
      if (f.depth != k) continue;
      if (compiler_.cond(*f.cond, b, f.positive).kind == Condition::Kind::FALSE) return;
    }
    if (k == op.params.size()) {
      if (++instances_ > options_.max_operators) {
        sink_.error(op.loc, "grounding produces more than " +
                                std::to_string(options_.max_operators) + " operators");
        failed_ = true;
        return;
      }
      instantiate(op, b);
      return;
    }
    for (int obj : domains[k]) {
      b.vars.emplace_back(op.params[k].name, obj);
      enumerate(op, domains, filters, b);
      b.vars.pop_back();
      if (failed_) return;
    }
  }

  std::string ground_name(const std::string& name, const Binding& b) const {
    std::string s = name;
    for (const auto& v : b.vars) s += " " + symbols_.object_names[static_cast<std::size_t>(v.second)];
    return s;
  }

  Condition compile_optional(const std::optional<ast::Condition>& c, Binding& b) {
    return c ? compiler_.cond(*c, b) : grounding::make_true();
  }

  void instantiate(const ast::Operator& op, Binding& b) {
    std::string who = std::string(ast::to_string(op.kind)) + " '" + op.name + "'";
    std::string name = ground_name(op.name, b);
    if (op.kind != ast::OperatorKind::DURATIVE_ACTION) {
      Condition pre = compile_optional(op.condition, b);
      if (pre.kind == Condition::Kind::FALSE) return;
      grounding::EffectOut out;
      if (op.effect) {
        grounding::collect_effects(*op.effect, b, op.kind, compiler_, out, "effect of " + who);
      }
      switch (op.kind) {
        case ast::OperatorKind::ACTION:
          task_.actions.push_back({name, std::move(pre), std::move(out.instant)});
          break;
        case ast::OperatorKind::EVENT:
          task_.events.push_back({name, std::move(pre), std::move(out.instant)});
          break;
        default:
          task_.processes.push_back({name, std::move(pre), std::move(out.continuous)});
          break;
      }
      return;
    }
    DurativeAction d;
    d.name = name;
    std::vector<const ast::Condition*> parts[3];
    if (op.condition) split_timed(*op.condition, parts);
    Condition* targets[3] = {&d.at_start, &d.over_all, &d.at_end};
    for (int i = 0; i < 3; ++i) {
      std::vector<Condition> kids;
      for (const ast::Condition* c : parts[i]) kids.push_back(compiler_.cond(*c, b));
      *targets[i] = grounding::make_and(std::move(kids));
      if (targets[i]->kind == Condition::Kind::FALSE) return;
    }
    if (op.duration) durations(*op.duration, b, d.duration, "duration of " + who);
    grounding::EffectOut out;
    if (op.effect) {
      grounding::collect_effects(*op.effect, b, op.kind, compiler_, out, "effect of " + who);
    }
    d.start_effects = std::move(out.start);
    d.end_effects = std::move(out.end);
    d.continuous = std::move(out.continuous);
    task_.durative_actions.push_back(std::move(d));
  }

  // parts[0] = at start (and untimed conditions), [1] = over all, [2] = at end.
  static void split_timed(const ast::Condition& c, std::vector<const ast::Condition*> parts[3]) {
    using K = ast::ConditionKind;
    switch (c.kind) {
      case K::AND:
        for (const ast::Condition& k : c.kids) split_timed(k, parts);
        return;
      case K::AT_START: parts[0].push_back(&c.kids[0]); return;
      case K::OVER_ALL: parts[1].push_back(&c.kids[0]); return;
      case K::AT_END: parts[2].push_back(&c.kids[0]); return;
      case K::TRUE: return;
      default: parts[0].push_back(&c); return;
    }
  }

  void durations(const ast::Condition& c, Binding& b, std::vector<DurationConstraint>& out,
                 const std::string& where) {
    using K = ast::ConditionKind;
    switch (c.kind) {
      case K::TRUE: return;
      case K::AND:
      case K::AT_START:
      case K::AT_END:
        for (const ast::Condition& k : c.kids) durations(k, b, out, where);
        return;
      case K::COMPARE: {
        auto op = cmp_of(c.name);
        if (op && c.args.size() == 2) {
          if (is_duration(c.args[0]) && !is_duration(c.args[1])) {
            out.push_back({*op, compiler_.num(c.args[1], b)});
            return;
          }
          if (is_duration(c.args[1]) && !is_duration(c.args[0])) {
            out.push_back({flip(*op), compiler_.num(c.args[0], b)});
            return;
          }
        }
        break;
      }
      default: break;
    }
    error(c.loc, "a duration constraint must compare ?duration with a value, in " + where);
  }

  // --- axioms, constraints, problem -----------------------------------------

  void ground_axioms() {
    for (const ast::DerivedPredicate& d : domain_.derived) {
      Binding b;
      compiler_.for_each_tuple(d.head.params, b, [&]() {
        std::vector<ast::Expr> args;
        for (const auto& v : b.vars) {
          ast::Expr x;
          x.kind = ast::ExprKind::NAME;
          x.name = symbols_.object_names[static_cast<std::size_t>(v.second)];
          args.push_back(x);
        }
        auto key = compiler_.atom_key(d.head.name, args, b);
        if (!key) return;
        Condition body = compiler_.cond(d.condition, b);
        if (body.kind == Condition::Kind::FALSE) return;
        task_.axioms.push_back({compiler_.intern_atom(*key), std::move(body)});
      });
    }
  }

  void ground_constraints(const std::vector<ast::GlobalConstraint>& list) {
    for (const ast::GlobalConstraint& g : list) {
      Binding b;
      compiler_.for_each_tuple(g.params, b, [&]() {
        Condition c = compiler_.cond(g.condition, b);
        if (c.kind != Condition::Kind::TRUE) {
          task_.global_constraints.push_back(std::move(c));
          task_.global_constraint_names.push_back(g.name);
        }
      });
    }
  }

  void timed_element(const ast::InitElement& k, EffectSet& s) {
    Binding none;
    if (k.kind == ast::InitKind::ATOM || k.kind == ast::InitKind::NOT_ATOM) {
      if (auto key = compiler_.atom_key(k.name, k.args, none)) {
        AtomId a = compiler_.intern_atom(*key);
        (k.kind == ast::InitKind::ATOM ? s.adds : s.dels).push_back(a);
      }
    } else if (k.kind == ast::InitKind::ASSIGN && k.args.size() == 2) {
      if (auto var = compiler_.fluent_target(k.args[0], none)) {
        s.numeric.push_back({NumVarId(*var), AssignOp::ASSIGN, compiler_.num(k.args[1], none)});
      }
    }
  }

  void ground_problem() {
    ground_constraints(domain_.global_constraints);
    ground_constraints(problem_.global_constraints);
    std::map<double, EffectSet> timed;  // happenings at one time apply together
    for (const ast::InitElement& e : problem_.init) {
      if (e.kind != ast::InitKind::TIMED) continue;
      for (const ast::InitElement& k : e.kids) timed_element(k, timed[e.time]);
    }
    for (auto& [time, set] : timed) task_.timed_effects.push_back({time, std::move(set)});
    Binding none;
    task_.goal = problem_.goal ? compiler_.cond(*problem_.goal, none) : grounding::make_true();
    if (problem_.metric) {
      compiler_.reads.in_metric = true;
      task_.metric = Metric{problem_.metric->minimize, compiler_.num(problem_.metric->expr, none)};
      compiler_.reads.in_metric = false;
    }
    // Changing fluents with a value in :init start there; the others are undefined.
    for (const auto& [key, value] : statics_.init_values) {
      if (!statics_.function_static[static_cast<std::size_t>(key.symbol)]) {
        int id = numvars_.intern(key);
        if (initial_values_.size() <= static_cast<std::size_t>(id)) {
          initial_values_.resize(static_cast<std::size_t>(id) + 1,
                                 std::numeric_limits<double>::quiet_NaN());
        }
        initial_values_[static_cast<std::size_t>(id)] = value;
      }
    }
    for (const Key& k : statics_.init_atoms) {
      if (!statics_.predicate_static[static_cast<std::size_t>(k.symbol)]) atoms_.intern(k);
    }
  }

  // Gives atoms and fluents their final ids, in sorted key order, keeping
  // the ones that something still mentions (and every initially true atom).
  void renumber(const std::vector<bool>& initial) {
    std::vector<bool> atom_used(atoms_.size(), false), var_used(numvars_.size(), false);
    for (std::size_t i = 0; i < initial.size(); ++i) atom_used[i] = atom_used[i] || initial[i];
    for (std::size_t i = 0; i < initial_values_.size(); ++i) {
      if (!std::isnan(initial_values_[i])) var_used[i] = true;
    }
    grounding::visit_ids(
        task_, [&](AtomId& a) { atom_used[a.index()] = true; },
        [&](NumVarId& v) { var_used[v.index()] = true; });
    auto order = [](const KeyTable& table, const std::vector<bool>& used) {
      std::vector<int> ids;
      for (std::size_t i = 0; i < used.size(); ++i) {
        if (used[i]) ids.push_back(static_cast<int>(i));
      }
      std::sort(ids.begin(), ids.end(), [&](int x, int y) { return table.key(x) < table.key(y); });
      std::vector<int> remap(used.size(), -1);
      for (std::size_t i = 0; i < ids.size(); ++i) remap[static_cast<std::size_t>(ids[i])] = static_cast<int>(i);
      return std::make_pair(ids, remap);
    };
    auto [atom_ids, atom_map] = order(atoms_, atom_used);
    auto [var_ids, var_map] = order(numvars_, var_used);
    // Named references: clang 14 (the fuzz build) cannot capture structured bindings.
    const std::vector<int>& atom_remap = atom_map;
    const std::vector<int>& var_remap = var_map;
    grounding::visit_ids(
        task_, [&](AtomId& a) { a = AtomId(atom_remap[a.index()]); },
        [&](NumVarId& v) { v = NumVarId(var_remap[v.index()]); });
    for (int id : atom_ids) {
      const Key& k = atoms_.key(id);
      task_.atom_names.push_back(name_of(symbols_.predicates[static_cast<std::size_t>(k.symbol)].name, k));
      task_.atom_is_derived.push_back(symbols_.predicates[static_cast<std::size_t>(k.symbol)].derived);
      task_.initial_atoms.push_back(static_cast<std::size_t>(id) < initial.size() &&
                                    initial[static_cast<std::size_t>(id)]);
    }
    for (int id : var_ids) {
      const Key& k = numvars_.key(id);
      task_.numvar_names.push_back(name_of(symbols_.functions[static_cast<std::size_t>(k.symbol)].name, k));
      task_.initial_values.push_back(static_cast<std::size_t>(id) < initial_values_.size()
                                         ? initial_values_[static_cast<std::size_t>(id)]
                                         : std::numeric_limits<double>::quiet_NaN());
    }
  }

  std::string name_of(const std::string& symbol, const Key& k) const {
    std::string s = symbol;
    for (int o : k.args) s += " " + symbols_.object_names[static_cast<std::size_t>(o)];
    return s;
  }

  const ast::Domain& domain_;
  const ast::Problem& problem_;
  const SymbolTable& symbols_;
  const GroundOptions& options_;
  DiagnosticSink& sink_;
  StaticInfo statics_;
  KeyTable atoms_;
  KeyTable numvars_;
  Compiler compiler_;
  Task task_;
  std::vector<double> initial_values_;  // by provisional NumVarId
  std::size_t instances_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<Task> ground(const ast::Domain& domain, const ast::Problem& problem,
                           const SymbolTable& symbols, const GroundOptions& options,
                           DiagnosticSink& sink, GroundingStats* stats) {
  GroundingStats local;
  std::optional<Task> t = Grounder(domain, problem, symbols, options, sink).run(local);
  if (stats != nullptr) *stats = local;
  return t;
}

std::string to_string(const GroundingStats& s) {
  return std::to_string(s.atoms) + " atoms, " + std::to_string(s.numeric_variables) +
         " numeric variables, " + std::to_string(s.actions) + " actions, " +
         std::to_string(s.durative_actions) + " durative actions, " +
         std::to_string(s.processes) + " processes, " + std::to_string(s.events) + " events, " +
         std::to_string(s.axioms) + " axioms (" + std::to_string(s.instantiated) +
         " operators instantiated, " + std::to_string(s.pruned_unreachable) +
         " unreachable; " + std::to_string(s.static_predicates) + " static predicates, " +
         std::to_string(s.static_functions) + " static functions; " +
         std::to_string(s.seconds) + " s)";
}

}  // namespace pddl::core
