// Type checking, first half: the declarations (types, constants, objects,
// predicates, functions, external functions) become a SymbolTable.
#include <algorithm>
#include <set>

#include "core/typecheck/typecheck.h"

namespace pddl::core {

namespace {

class Declarer {
 public:
  Declarer(const ast::Domain& d, const ast::Problem* p, DiagnosticSink& sink)
      : domain_(d), problem_(p), sink_(sink) {}

  SymbolTable run() {
    declare_types();
    declare_objects(domain_.constants, "constant");
    symbols_.constant_count = symbols_.object_names.size();
    declare_predicates();
    declare_functions();
    declare_externals();
    if (problem_ != nullptr) declare_objects(problem_->objects, "object");
    symbols_.build_indexes();
    return std::move(symbols_);
  }

 private:
  int add_type(const std::string& name) {
    auto it = type_ids_.find(name);
    if (it != type_ids_.end()) return it->second;
    int id = static_cast<int>(symbols_.type_names.size());
    symbols_.type_names.push_back(name);
    symbols_.type_parents.emplace_back();
    type_ids_[name] = id;
    return id;
  }

  void declare_types() {
    add_type("object");
    // A parent named in :types is declared by being named (PDDL 1.2 onwards).
    std::set<std::string> declared;
    for (const ast::TypedName& t : domain_.types) {
      if (t.name == "object") continue;
      if (!declared.insert(t.name).second) {
        sink_.error(t.loc, "duplicate type '" + t.name + "'");
      }
      add_type(t.name);
    }
    std::vector<const ast::TypedName*> declared_at(symbols_.type_names.size(), nullptr);
    for (const ast::TypedName& t : domain_.types) {
      if (t.name == "object") continue;
      int id = type_ids_.at(t.name);
      if (declared_at[static_cast<std::size_t>(id)] == nullptr) declared_at[static_cast<std::size_t>(id)] = &t;
      std::vector<std::string> parents = t.types;
      if (parents.empty()) parents.push_back("object");
      for (const std::string& p : parents) {
        int pid = add_type(p);
        if (pid == id) {
          sink_.error(t.loc, "type '" + t.name + "' is declared as a subtype of itself");
          continue;
        }
        symbols_.type_parents[static_cast<std::size_t>(id)].push_back(pid);
      }
    }
    for (std::size_t i = 1; i < symbols_.type_parents.size(); ++i) {
      if (symbols_.type_parents[i].empty()) symbols_.type_parents[i].push_back(0);
    }
    report_type_cycles(declared_at);
  }

  // `tank - vessel vessel - tank`: a type that is its own ancestor has no
  // place in the hierarchy. Each cycle is reported once, at the declaration
  // of its first type in file order, with the whole loop.
  void report_type_cycles(const std::vector<const ast::TypedName*>& declared_at) {
    const std::size_t n = symbols_.type_parents.size();
    std::vector<bool> reported(n, false);
    for (const ast::TypedName& t : domain_.types) {
      if (t.name == "object") continue;
      const int start = type_ids_.at(t.name);
      if (reported[static_cast<std::size_t>(start)] || declared_at[static_cast<std::size_t>(start)] != &t) continue;
      std::vector<int> path = cycle_through(start);
      if (path.empty()) continue;
      std::string loop = t.name;
      for (int id : path) {
        reported[static_cast<std::size_t>(id)] = true;
        loop += " - " + symbols_.type_names[static_cast<std::size_t>(id)];
      }
      sink_.error(t.loc, "type '" + t.name + "' is its own ancestor: " + loop);
    }
  }

  // The parent chain from `start` back to `start` (ending with it), or empty.
  std::vector<int> cycle_through(int start) const {
    std::vector<int> parent_of(symbols_.type_parents.size(), -1);
    std::vector<int> stack = {start};
    std::vector<bool> seen(symbols_.type_parents.size(), false);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int p : symbols_.type_parents[static_cast<std::size_t>(u)]) {
        if (p == start) {
          std::vector<int> path = {start};
          for (int v = u; v != start; v = parent_of[static_cast<std::size_t>(v)]) path.push_back(v);
          std::reverse(path.begin() + 1, path.end());
          std::rotate(path.begin(), path.begin() + 1, path.end());
          return path;
        }
        if (seen[static_cast<std::size_t>(p)]) continue;
        seen[static_cast<std::size_t>(p)] = true;
        parent_of[static_cast<std::size_t>(p)] = u;
        stack.push_back(p);
      }
    }
    return {};
  }

  // Resolves a declared type list; unknown names are errors.
  TypeSet resolve_types(const std::vector<std::string>& names, const ast::SourceLocation& loc,
                        const std::string& where) {
    TypeSet out;
    if (names.empty()) return {SymbolTable::kObjectType};
    for (const std::string& n : names) {
      auto it = type_ids_.find(n);
      if (it == type_ids_.end()) {
        sink_.error(loc, "unknown type '" + n + "' in " + where);
        continue;
      }
      out.push_back(it->second);
    }
    if (out.empty()) out.push_back(SymbolTable::kObjectType);
    return out;
  }

  void declare_objects(const std::vector<ast::TypedName>& list, const std::string& what) {
    for (const ast::TypedName& o : list) {
      TypeSet types = resolve_types(o.types, o.loc, what + " '" + o.name + "'");
      auto it = object_ids_.find(o.name);
      if (it != object_ids_.end()) {
        TypeSet& known = symbols_.object_types[static_cast<std::size_t>(it->second)];
        bool new_type = std::any_of(types.begin(), types.end(), [&](int t) {
          return std::find(known.begin(), known.end(), t) == known.end();
        });
        if (new_type && !o.types.empty()) {
          // IPC-2011 machine shop declares `kiln0 - kiln8 kiln0 - kiln20`:
          // one object of two types.
          known.insert(known.end(), types.begin(), types.end());
          sink_.tolerated(o.loc, what + " '" + o.name + "' is declared again with another type; "
                                 "it has both");
        } else if (what == "object" &&
                   static_cast<std::size_t>(it->second) < symbols_.constant_count) {
          sink_.tolerated(o.loc, "object '" + o.name + "' is already a constant of the domain");
        } else {
          sink_.error(o.loc, "duplicate " + what + " '" + o.name + "'");
        }
        continue;
      }
      object_ids_[o.name] = static_cast<int>(symbols_.object_names.size());
      symbols_.object_names.push_back(o.name);
      symbols_.object_types.push_back(types);
    }
  }

  std::vector<TypeSet> param_types(const std::vector<ast::TypedName>& params,
                                   const std::string& where) {
    std::vector<TypeSet> out;
    for (const ast::TypedName& p : params) out.push_back(resolve_types(p.types, p.loc, where));
    return out;
  }

  // [DuplicateDeclaration] Names are lower-cased (PDDL is case-insensitive),
  // so linear-car-simple--patty's (d) and (D) are one function declared
  // twice. With the same signature the second declaration adds nothing: it
  // is tolerated and the first one kept (VAL reads them as one too); with
  // another signature it is an error.
  void redeclared(const ast::SourceLocation& loc, const std::string& kind, const std::string& name,
                  const ast::SourceLocation& first, bool same_signature) {
    const std::string where = first.line > 0 ? " (first at line " + std::to_string(first.line) + ")" : "";
    if (!same_signature) {
      sink_.error(loc, "duplicate " + kind + " '" + name + "' with another signature" + where);
      return;
    }
    const std::string error = "duplicate " + kind + " '" + name + "'" + where;
    if (sink_.strict()) {
      sink_.error(loc, error);
    } else {
      sink_.tolerated(loc, error + ": names are case-insensitive, so this declares the same " + kind +
                               " again; read as one (tolerated)");
    }
  }

  static bool same_types(const std::vector<ast::TypedName>& a, const std::vector<ast::TypedName>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].types != b[i].types) return false;
    }
    return true;
  }

  void declare_predicates() {
    std::unordered_map<std::string, const ast::PredicateDecl*> first;
    for (const ast::PredicateDecl& p : domain_.predicates) {
      auto [it, fresh] = first.emplace(p.name, &p);
      if (!fresh) {
        redeclared(p.loc, "predicate", p.name, it->second->loc,
                   same_types(p.params, it->second->params));
        continue;
      }
      symbols_.predicates.push_back({p.name, param_types(p.params, "predicate '" + p.name + "'"),
                                     false});
    }
    for (const ast::DerivedPredicate& d : domain_.derived) {
      auto it = std::find_if(symbols_.predicates.begin(), symbols_.predicates.end(),
                             [&](const PredicateSymbol& s) { return s.name == d.head.name; });
      if (it == symbols_.predicates.end()) {
        sink_.error(d.head.loc.line > 0 ? d.head.loc : d.loc,
                    "derived predicate '" + d.head.name + "' is not declared in :predicates");
        continue;
      }
      it->derived = true;
    }
  }

  void declare_functions() {
    std::unordered_map<std::string, const ast::FunctionDecl*> first;
    for (const ast::FunctionDecl& f : domain_.functions) {
      auto [it, fresh] = first.emplace(f.name, &f);
      if (!fresh) {
        redeclared(f.loc, "function", f.name, it->second->loc,
                   same_types(f.params, it->second->params) &&
                       f.result_type == it->second->result_type);
        continue;
      }
      bool numeric = f.result_type == "number" || f.result_type.empty();
      if (!numeric) resolve_types({f.result_type}, f.loc, "function '" + f.name + "'");
      symbols_.functions.push_back(
          {f.name, param_types(f.params, "function '" + f.name + "'"), numeric});
    }
  }

  void declare_externals() {
    std::set<std::string> names;
    for (const ast::FunctionDecl& f : domain_.functions) names.insert(f.name);
    for (const ast::ExternalFunctionDecl& e : domain_.external_functions) {
      if (!names.insert(e.name).second) {
        sink_.error(e.loc, "duplicate function '" + e.name + "' (external function)");
        continue;
      }
      symbols_.externals.push_back(
          {e.name, static_cast<int>(e.params.size()), e.library, e.loc});
    }
  }

  const ast::Domain& domain_;
  const ast::Problem* problem_;
  DiagnosticSink& sink_;
  SymbolTable symbols_;
  std::unordered_map<std::string, int> type_ids_;
  std::unordered_map<std::string, int> object_ids_;
};

}  // namespace

SymbolTable declare_symbols(const ast::Domain& domain, const ast::Problem* problem,
                            DiagnosticSink& sink) {
  return Declarer(domain, problem, sink).run();
}

}  // namespace pddl::core
