// Diagnostics are data: every stage (scanner, grammar, type checker, grounder,
// plan reader) reports into a DiagnosticSink owned by its caller, and the
// caller decides how to print them. Messages follow LLVM's shape:
//   domain.pddl:12:5: error: unknown predicate 'at' in precondition of event 'fall'
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "parser/ast.h"

namespace pddl {

enum class Severity { NOTE, WARNING, ERROR };

struct Diagnostic {
  Severity severity = Severity::ERROR;
  ast::SourceLocation loc;
  std::string message;
  // True for warnings about untidy-but-common input (missing :requirements,
  // `? duration`, ...): `--strict` turns exactly these into errors.
  bool tolerated = false;
};

// A message is stored readable: control bytes are escaped (\x00), a quoted
// run of echoed input longer than 80 bytes is cut to 60 and "...", and the
// whole message to 1000 bytes.
class DiagnosticSink {
 public:
  explicit DiagnosticSink(bool strict = false) : strict_(strict) {}

  void error(const ast::SourceLocation& loc, std::string message);
  void warning(const ast::SourceLocation& loc, std::string message);
  // Input that the corpus shows people write and that we accept: a warning,
  // or an error under --strict.
  void tolerated(const ast::SourceLocation& loc, std::string message);
  void note(const ast::SourceLocation& loc, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }
  std::size_t warning_count() const { return warning_count_; }
  bool strict() const { return strict_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  // Prints every diagnostic, one per line, in the order reported.
  void print(std::ostream& out) const;

 private:
  void add(Diagnostic d);

  bool strict_;
  std::size_t error_count_ = 0;
  std::size_t warning_count_ = 0;
  std::vector<Diagnostic> diagnostics_;
};

// "file:line:col: error: message" (the location part is dropped when unknown).
std::string format_diagnostic(const Diagnostic& d);

}  // namespace pddl
