// Type checking of a parsed domain and problem, and the symbol table it
// produces.
//
// The AST leaves names unresolved (parser/ast.h): `(f a b)` may be a fluent,
// a built-in, an external function or total-time, and a bare name may be an
// object or a 0-ary fluent. The checker decides, reports every mistake it
// finds as a located diagnostic (several per file), and hands the grounder a
// SymbolTable in which every type, object, predicate, function and external
// function has a dense index. The grounder relies on the checker: it only
// runs on input that checked without errors.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "parser/ast.h"
#include "parser/diagnostics.h"

namespace pddl::core {

// A set of admissible types: one entry for `- t`, several for `- (either ...)`.
using TypeSet = std::vector<int>;

struct PredicateSymbol {
  std::string name;
  std::vector<TypeSet> params;
  bool derived = false;  // the head of a (:derived ...) rule
};

struct FunctionSymbol {
  std::string name;
  std::vector<TypeSet> params;
  bool numeric = true;  // false for an object-valued fluent (not supported by the grounder)
};

struct ExternalSymbol {
  std::string name;
  int arity = 0;
  std::string library;  // "" when no (:library ...) came before it
  ast::SourceLocation loc;
};

// What a parenthesised application `(name args...)` in a numeric context is.
enum class ApplyKind { FLUENT, BUILTIN, EXTERNAL, TOTAL_TIME, UNKNOWN };

class SymbolTable {
 public:
  static constexpr int kObjectType = 0;  // the root type `object`

  std::vector<std::string> type_names;          // by type id; 0 = object
  std::vector<std::vector<int>> type_parents;   // direct parents, by type id
  std::vector<std::string> object_names;        // constants first, then problem objects
  std::vector<TypeSet> object_types;            // declared type(s), by object id
  std::size_t constant_count = 0;               // object ids below this are domain constants
  std::vector<PredicateSymbol> predicates;
  std::vector<FunctionSymbol> functions;
  std::vector<ExternalSymbol> externals;

  std::optional<int> type_id(const std::string& name) const;
  std::optional<int> object_id(const std::string& name) const;
  std::optional<int> predicate_id(const std::string& name) const;
  std::optional<int> function_id(const std::string& name) const;
  std::optional<int> external_id(const std::string& name) const;

  // True if `type` is `ancestor` or below it in the hierarchy.
  bool is_subtype(int type, int ancestor) const;
  // True if an object declared with `types` belongs to one of `allowed`.
  bool object_fits(int object, const TypeSet& allowed) const;
  // True if some object could belong to both sets (used for variables, whose
  // declared type may be wider than a predicate's parameter type).
  bool types_overlap(const TypeSet& a, const TypeSet& b) const;
  // The objects that belong to one of `allowed`, in object order.
  std::vector<int> objects_of(const TypeSet& allowed) const;
  // Classifies `(name ...)` in a numeric context.
  ApplyKind classify_apply(const std::string& name) const;
  // "t" or "(either t1 t2)".
  std::string type_set_name(const TypeSet& types) const;

  // Filled by build_indexes(); the maps above are looked up through them.
  void build_indexes();

  // The lenient reading declares a predicate or function that is used
  // without a declaration from its first use (ENHSP reads such files).
  // Appends it, indexes it and returns its id.
  int add_predicate(PredicateSymbol p);
  int add_function(FunctionSymbol f);

  // Corpus files declare `air-flow` and write `air_flow` (ENHSP reads both
  // as one name). If `name` is unknown but equals exactly one declared
  // predicate (function) once '_' is read as '-', records `name` as an alias
  // of it and returns its id.
  std::optional<int> alias_predicate(const std::string& name);
  std::optional<int> alias_function(const std::string& name);

 private:
  std::unordered_map<std::string, int> type_index_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> predicate_index_;
  std::unordered_map<std::string, int> function_index_;
  std::unordered_map<std::string, int> external_index_;
  std::vector<std::vector<bool>> subtype_;  // subtype_[t][a]: t is a or below a
  std::vector<std::vector<int>> objects_of_type_;
};

// True for the built-in numeric operators and math functions.
bool is_builtin_function(const std::string& name);

// The declarations only: types, objects, predicates, functions and
// external functions, with duplicates and unknown types reported. typecheck()
// starts with this.
SymbolTable declare_symbols(const ast::Domain& domain, const ast::Problem* problem,
                            DiagnosticSink& sink);

// The predicates and functions that the problem's goal, metric and
// constraints mention (the lenient reading keeps an undeclared fact of :init
// when one of them reads it, and drops it otherwise).
std::set<std::string> names_read_by_problem(const ast::Problem& problem);

// Checks `domain` and, when given, `problem` against it. Reports into `sink`
// and returns the symbol table (complete as far as the input allowed; use it
// only when the sink has no errors).
SymbolTable typecheck(const ast::Domain& domain, const ast::Problem* problem, DiagnosticSink& sink);

}  // namespace pddl::core
