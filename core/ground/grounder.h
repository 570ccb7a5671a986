// Grounding: from a type-checked domain and problem to the immutable Task.
//
// Every action, durative action, process, event, derived predicate and
// global constraint is instantiated over the objects of its parameter types.
// Predicates and fluents that no effect changes are static: they are
// evaluated away (static atoms become true/false, static fluents constants).
// A delete-relaxed reachability fixpoint over atoms then removes operators
// that can never apply. The order of everything is deterministic: operators
// in declaration order then parameter tuples in object order; atoms and
// fluents sorted by symbol declaration order then argument objects.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/task/task.h"
#include "core/typecheck/typecheck.h"
#include "parser/ast.h"
#include "parser/diagnostics.h"

namespace pddl::core {

struct GroundOptions {
  std::vector<std::string> external_dirs;  // --external-path, searched first
  std::string domain_dir;                  // the domain file's directory
  bool use_environment = true;             // read PDDL_EXTERNAL_PATH
  // A guard against domains whose grounding explodes: more ground operators
  // than this (before pruning) is an error, not an out-of-memory crash.
  std::size_t max_operators = 2'000'000;
};

struct GroundingStats {
  std::size_t atoms = 0;
  std::size_t numeric_variables = 0;
  std::size_t actions = 0;
  std::size_t events = 0;
  std::size_t processes = 0;
  std::size_t durative_actions = 0;
  std::size_t axioms = 0;
  std::size_t timed_effects = 0;
  std::size_t global_constraints = 0;
  std::size_t static_predicates = 0;
  std::size_t static_functions = 0;
  // Operators instantiated whose conditions were not statically false, and
  // how many of those the reachability analysis removed.
  std::size_t instantiated = 0;
  std::size_t pruned_unreachable = 0;
  double seconds = 0.0;
};

// Grounds `problem` over `domain`. `symbols` is typecheck()'s result for the
// same pair, checked without errors. Returns nullopt after reporting errors
// (a missing external library, a non-linear #t, ...).
std::optional<Task> ground(const ast::Domain& domain, const ast::Problem& problem,
                           const SymbolTable& symbols, const GroundOptions& options,
                           DiagnosticSink& sink, GroundingStats* stats = nullptr);

// "counts: 12 atoms, 3 numeric variables, ..." for logs.
std::string to_string(const GroundingStats& s);

}  // namespace pddl::core
