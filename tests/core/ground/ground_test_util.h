// Helpers for the type-checking and grounding tests: parse inline PDDL,
// check it, ground it, and read diagnostics back as text.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/ground/grounder.h"
#include "core/typecheck/typecheck.h"
#include "parser/diagnostics.h"
#include "parser/parse.h"

namespace pddl::core::testing {

// The formatted diagnostics of `sink`, one string each.
inline std::vector<std::string> messages(const DiagnosticSink& sink) {
  std::vector<std::string> out;
  for (const Diagnostic& d : sink.diagnostics()) out.push_back(format_diagnostic(d));
  return out;
}

// Only the errors, without locations.
inline std::vector<std::string> errors(const DiagnosticSink& sink) {
  std::vector<std::string> out;
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == Severity::ERROR) out.push_back(d.message);
  }
  return out;
}

struct Loaded {
  ast::File domain_file;
  ast::File problem_file;
  DiagnosticSink sink;
  std::optional<Task> task;
  GroundingStats stats;
};

// Parses, checks and grounds; the sink holds everything reported.
inline Loaded ground_text(const std::string& domain, const std::string& problem,
                          GroundOptions options = {}) {
  Loaded l;
  l.domain_file = parse_text(domain, "domain.pddl", l.sink);
  l.problem_file = parse_text(problem, "problem.pddl", l.sink);
  if (l.sink.has_errors() || l.domain_file.domains.empty() || l.problem_file.problems.empty()) {
    return l;
  }
  const ast::Domain& d = l.domain_file.domains[0];
  const ast::Problem& p = l.problem_file.problems[0];
  SymbolTable symbols = typecheck(d, &p, l.sink);
  if (l.sink.has_errors()) return l;
  l.task = ground(d, p, symbols, options, l.sink, &l.stats);
  return l;
}

template <class V>
int index_of(const V& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

inline int atom_index(const Task& t, const std::string& name) {
  for (std::size_t i = 0; i < t.atom_names.size(); ++i) {
    if (t.atom_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

inline int var_index(const Task& t, const std::string& name) {
  for (std::size_t i = 0; i < t.numvar_names.size(); ++i) {
    if (t.numvar_names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace pddl::core::testing
