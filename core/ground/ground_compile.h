// Internal to the grounder: turning AST expressions and conditions, under a
// binding of variables to objects, into compiled NumExpr code and NNF
// Conditions. Static predicates and static fluents are evaluated away here,
// and constant sub-expressions are folded, so that what reaches the Task
// only reads what can change.
//
// Atoms and fluents get provisional ids (in order of first use) from a
// KeyTable; the grounder renumbers them in sorted order at the end.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/task/task.h"
#include "core/typecheck/typecheck.h"
#include "parser/ast.h"
#include "parser/diagnostics.h"

namespace pddl::core::grounding {

// A ground atom or ground fluent: the symbol's index and the object ids.
struct Key {
  int symbol = 0;
  std::vector<int> args;
  auto operator<=>(const Key&) const = default;
};

class KeyTable {
 public:
  int intern(const Key& key);
  std::optional<int> find(const Key& key) const;
  const Key& key(int id) const { return keys_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return keys_.size(); }

 private:
  std::map<Key, int> ids_;
  std::vector<Key> keys_;
};

// Variables bound to objects, innermost last.
struct Binding {
  std::vector<std::pair<std::string, int>> vars;
  std::optional<int> lookup(const std::string& name) const;
};

// What never changes: predicates and fluents that no effect touches, with
// their initial values.
struct StaticInfo {
  std::vector<bool> predicate_static;  // by predicate id
  std::vector<bool> function_static;   // by function id
  std::set<Key> init_atoms;            // every atom of :init (static or not)
  std::map<Key, double> init_values;   // every (= f v) of :init
};

Condition make_true();
Condition make_false();
Condition make_and(std::vector<Condition> kids);
Condition make_or(std::vector<Condition> kids);

// Builds `op` applied to `args` (already compiled), folding constants.
NumExpr combine(Op op, std::vector<NumExpr> args);
NumExpr constant(double v);
// The deepest stack the evaluator needs for `e`.
std::size_t stack_depth(const NumExpr& e);

// Where fluents are read, for the diagnostics about fluents that have no
// value (ground_values.h). Only the first read of each fluent is kept.
struct FluentReads {
  std::vector<ast::SourceLocation> first;   // by provisional fluent id; line 0 = none yet
  std::vector<bool> outside_metric;         // by provisional fluent id
  std::map<Key, ast::SourceLocation> unvalued_static;  // static fluents with no value in :init
  std::vector<Key> unvalued_in_metric;      // those of them the metric reads
  bool in_metric = false;                   // set while the metric is compiled
  void note(int var, const ast::SourceLocation& loc);
};

class Compiler {
 public:
  Compiler(const SymbolTable& symbols, const StaticInfo& statics, KeyTable& atoms,
           KeyTable& numvars, DiagnosticSink& sink)
      : symbols_(symbols), statics_(statics), atoms_(atoms), numvars_(numvars), sink_(sink) {}

  // An object term (NAME or VARIABLE); nullopt if it does not resolve.
  std::optional<int> term(const ast::Expr& e, const Binding& b) const;
  std::optional<Key> atom_key(const std::string& pred, const std::vector<ast::Expr>& args,
                              const Binding& b) const;
  // The ground fluent an assignment targets (APPLY or bare NAME); interned.
  std::optional<int> fluent_target(const ast::Expr& e, const Binding& b);

  // A numeric expression. #t outside a rate reads as 0 (the checker warned).
  NumExpr num(const ast::Expr& e, const Binding& b);
  // The coefficient of #t in `e`, which must be linear in #t with no
  // constant term; nullopt after reporting an error otherwise.
  std::optional<NumExpr> rate(const ast::Expr& e, const Binding& b, const std::string& where);

  // A condition in NNF; `positive` false compiles its negation. Time tags
  // are looked through (the grounder splits durative conditions first).
  Condition cond(const ast::Condition& c, Binding& b, bool positive = true);

  // The provisional id of a ground atom.
  AtomId intern_atom(const Key& key) { return AtomId(atoms_.intern(key)); }

  // Reports an error once per location and message: a mistake in an
  // operator would otherwise be reported for each of its ground instances.
  void error(const ast::SourceLocation& loc, const std::string& message);
  std::size_t error_count() const { return errors_; }

  FluentReads reads;

  // Expands (forall/exists (vars) ...) bindings: calls f once per tuple.
  template <class F>
  void for_each_tuple(const std::vector<ast::TypedName>& vars, Binding& b, F&& f);

 private:
  Condition atom(const ast::Condition& c, const Binding& b, bool positive);
  Condition compare(const ast::Condition& c, Binding& b, bool positive);
  bool is_object_term(const ast::Expr& e, const Binding& b) const;

  const SymbolTable& symbols_;
  const StaticInfo& statics_;
  KeyTable& atoms_;
  KeyTable& numvars_;
  DiagnosticSink& sink_;
  std::set<std::string> reported_;
  std::size_t errors_ = 0;
};

bool contains_hash_t(const ast::Expr& e);

template <class F>
void Compiler::for_each_tuple(const std::vector<ast::TypedName>& vars, Binding& b, F&& f) {
  std::vector<std::vector<int>> domains;
  for (const ast::TypedName& v : vars) {
    TypeSet types;
    for (const std::string& t : v.types) {
      if (auto id = symbols_.type_id(t)) types.push_back(*id);
    }
    if (types.empty()) types.push_back(SymbolTable::kObjectType);
    domains.push_back(symbols_.objects_of(types));
    if (domains.back().empty()) return;
  }
  std::size_t base = b.vars.size();
  for (const ast::TypedName& v : vars) b.vars.emplace_back(v.name, -1);
  std::vector<std::size_t> pos(vars.size(), 0);
  while (true) {
    for (std::size_t i = 0; i < vars.size(); ++i) b.vars[base + i].second = domains[i][pos[i]];
    f();
    std::size_t i = vars.size();
    while (i > 0) {
      --i;
      if (++pos[i] < domains[i].size()) break;
      pos[i] = 0;
      if (i == 0) {
        b.vars.resize(base);
        return;
      }
    }
    if (vars.empty()) {
      b.vars.resize(base);
      return;
    }
  }
}

}  // namespace pddl::core::grounding
