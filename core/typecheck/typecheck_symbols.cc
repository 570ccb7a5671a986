// SymbolTable: look-ups and the type hierarchy queries used by the checker
// and the grounder.
#include <algorithm>
#include <utility>

#include "core/typecheck/typecheck.h"

namespace pddl::core {

namespace {
template <class T>
std::optional<int> find_in(const std::unordered_map<std::string, int>& m, const T& key) {
  auto it = m.find(key);
  if (it == m.end()) return std::nullopt;
  return it->second;
}
}  // namespace

void SymbolTable::build_indexes() {
  type_index_.clear();
  object_index_.clear();
  predicate_index_.clear();
  function_index_.clear();
  external_index_.clear();
  for (std::size_t i = 0; i < type_names.size(); ++i) type_index_[type_names[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < object_names.size(); ++i) {
    object_index_[object_names[i]] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < predicates.size(); ++i) {
    predicate_index_[predicates[i].name] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < functions.size(); ++i) {
    function_index_[functions[i].name] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < externals.size(); ++i) {
    external_index_[externals[i].name] = static_cast<int>(i);
  }

  // Reflexive-transitive closure of the parent relation; a cycle is harmless.
  std::size_t n = type_names.size();
  subtype_.assign(n, std::vector<bool>(n, false));
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<int> stack = {static_cast<int>(t)};
    while (!stack.empty()) {
      int u = stack.back();
      stack.pop_back();
      if (subtype_[t][static_cast<std::size_t>(u)]) continue;
      subtype_[t][static_cast<std::size_t>(u)] = true;
      for (int p : type_parents[static_cast<std::size_t>(u)]) stack.push_back(p);
    }
    subtype_[t][kObjectType] = true;  // everything is an object
  }

  objects_of_type_.assign(n, {});
  for (std::size_t o = 0; o < object_names.size(); ++o) {
    for (std::size_t t = 0; t < n; ++t) {
      bool member = false;
      for (int declared : object_types[o]) {
        member = member || subtype_[static_cast<std::size_t>(declared)][t];
      }
      if (member) objects_of_type_[t].push_back(static_cast<int>(o));
    }
  }
}

std::optional<int> SymbolTable::type_id(const std::string& name) const {
  return find_in(type_index_, name);
}
std::optional<int> SymbolTable::object_id(const std::string& name) const {
  return find_in(object_index_, name);
}
std::optional<int> SymbolTable::predicate_id(const std::string& name) const {
  return find_in(predicate_index_, name);
}
std::optional<int> SymbolTable::function_id(const std::string& name) const {
  return find_in(function_index_, name);
}
std::optional<int> SymbolTable::external_id(const std::string& name) const {
  return find_in(external_index_, name);
}

namespace {
std::string dashed(std::string s) {
  for (char& c : s) {
    if (c == '_') c = '-';
  }
  return s;
}

template <class Symbols>
std::optional<int> find_alias(const std::string& name, const Symbols& symbols,
                              std::unordered_map<std::string, int>& index) {
  std::string key = dashed(name);
  std::optional<int> found;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (dashed(symbols[i].name) != key) continue;
    if (found) return std::nullopt;  // ambiguous
    found = static_cast<int>(i);
  }
  if (found) index[name] = *found;
  return found;
}
}  // namespace

std::optional<int> SymbolTable::alias_predicate(const std::string& name) {
  return find_alias(name, predicates, predicate_index_);
}

std::optional<int> SymbolTable::alias_function(const std::string& name) {
  return find_alias(name, functions, function_index_);
}

int SymbolTable::add_predicate(PredicateSymbol p) {
  const int id = static_cast<int>(predicates.size());
  predicate_index_[p.name] = id;
  predicates.push_back(std::move(p));
  return id;
}

int SymbolTable::add_function(FunctionSymbol f) {
  const int id = static_cast<int>(functions.size());
  function_index_[f.name] = id;
  functions.push_back(std::move(f));
  return id;
}

bool SymbolTable::is_subtype(int type, int ancestor) const {
  return subtype_[static_cast<std::size_t>(type)][static_cast<std::size_t>(ancestor)];
}

bool SymbolTable::object_fits(int object, const TypeSet& allowed) const {
  for (int declared : object_types[static_cast<std::size_t>(object)]) {
    for (int a : allowed) {
      if (is_subtype(declared, a)) return true;
    }
  }
  return false;
}

bool SymbolTable::types_overlap(const TypeSet& a, const TypeSet& b) const {
  for (int x : a) {
    for (int y : b) {
      if (is_subtype(x, y) || is_subtype(y, x)) return true;
      // Two unrelated types may still share a subtype (multiple parents).
      for (std::size_t t = 0; t < type_names.size(); ++t) {
        if (is_subtype(static_cast<int>(t), x) && is_subtype(static_cast<int>(t), y)) return true;
      }
    }
  }
  return false;
}

std::vector<int> SymbolTable::objects_of(const TypeSet& allowed) const {
  if (allowed.size() == 1) return objects_of_type_[static_cast<std::size_t>(allowed[0])];
  std::vector<int> out;
  for (int t : allowed) {
    const auto& v = objects_of_type_[static_cast<std::size_t>(t)];
    out.insert(out.end(), v.begin(), v.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

ApplyKind SymbolTable::classify_apply(const std::string& name) const {
  // Declared names win over built-in math names (a domain may call a fluent
  // `max`), but never over the arithmetic operators.
  bool op = name == "+" || name == "-" || name == "*" || name == "/" || name == "^";
  if (!op && function_id(name)) return ApplyKind::FLUENT;
  if (!op && external_id(name)) return ApplyKind::EXTERNAL;
  if (name == "total-time") return ApplyKind::TOTAL_TIME;
  if (is_builtin_function(name)) return ApplyKind::BUILTIN;
  return ApplyKind::UNKNOWN;
}

std::string SymbolTable::type_set_name(const TypeSet& types) const {
  if (types.size() == 1) return type_names[static_cast<std::size_t>(types[0])];
  std::string s = "(either";
  for (int t : types) s += " " + type_names[static_cast<std::size_t>(t)];
  return s + ")";
}

}  // namespace pddl::core
