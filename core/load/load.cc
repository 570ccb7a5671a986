#include "core/load/load.h"

#include <chrono>
#include <filesystem>

#include "core/ground/external.h"
#include "core/load/input_file.h"
#include "core/load/run_limits.h"
#include "core/typecheck/typecheck.h"
#include "parser/parse.h"

namespace pddl::core {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The parsed files and the domain/problem chosen from them.
struct Parsed {
  ast::File domain_file;
  ast::File problem_file;
  const ast::Domain* domain = nullptr;
  const ast::Problem* problem = nullptr;
};

// Reads (regular files only, capped in size: input_file.h) and parses.
ast::File parse_input(const std::string& path, const std::string& what, DiagnosticSink& sink) {
  std::optional<std::string> text = read_input_file(path, what, sink);
  if (!text) return {};
  return parse_text(*text, path, sink);
}

// `problem_optional`: a lone domain file with no problem is fine (parse
// summaries of domain files).
bool read_pair(const std::string& domain_path, const std::string& problem_path,
               DiagnosticSink& sink, Parsed& out, bool problem_optional = false) {
  set_phase("parsing");
  out.domain_file = parse_input(domain_path, "domain", sink);
  bool same = problem_path.empty() || problem_path == domain_path;
  if (!same && stop_requested() == StopReason::NONE) out.problem_file = parse_input(problem_path, "problem", sink);
  if (sink.has_errors()) return false;
  const ast::File& pf = same ? out.domain_file : out.problem_file;
  ast::SourceLocation dloc, ploc;
  dloc.file = domain_path;
  ploc.file = same ? domain_path : problem_path;
  if (pf.problems.empty()) {
    if (problem_optional && same && !out.domain_file.domains.empty()) {
      out.domain = &out.domain_file.domains.front();
      return true;
    }
    sink.error(ploc, "no (define (problem ...)) in this file");
    return false;
  }
  out.problem = &pf.problems.front();
  // A problem file may carry its own domain; the domain file's comes first.
  std::vector<const ast::Domain*> candidates;
  for (const ast::Domain& d : out.domain_file.domains) candidates.push_back(&d);
  if (!same) {
    for (const ast::Domain& d : out.problem_file.domains) candidates.push_back(&d);
  }
  if (candidates.empty()) {
    sink.error(dloc, "no (define (domain ...)) in this file");
    return false;
  }
  out.domain = candidates.front();
  for (const ast::Domain* d : candidates) {
    if (d->name == out.problem->domain_name) {
      out.domain = d;
      break;
    }
  }
  return true;
}

bool check_strict(const LoadOptions& options, DiagnosticSink& sink) {
  if (options.strict == sink.strict()) return true;
  sink.error({}, "internal error: LoadOptions::strict differs from the diagnostic sink's");
  return false;
}

}  // namespace

std::optional<Task> load_task(const std::string& domain_path, const std::string& problem_path,
                              const LoadOptions& options, DiagnosticSink& sink,
                              LoadStats* stats) {
  if (!check_strict(options, sink)) return std::nullopt;
  LoadStats local;
  auto t0 = Clock::now();
  Parsed parsed;
  bool ok = read_pair(domain_path, problem_path, sink, parsed);
  local.parse_seconds = since(t0);
  if (!ok || stop_requested() != StopReason::NONE) return std::nullopt;
  set_phase("type checking");
  t0 = Clock::now();
  SymbolTable symbols = typecheck(*parsed.domain, parsed.problem, sink);
  local.typecheck_seconds = since(t0);
  if (sink.has_errors() || stop_requested() != StopReason::NONE) return std::nullopt;
  if (!options.allow_external && !refuse_external_code(symbols, sink)) return std::nullopt;
  set_phase("grounding");
  GroundOptions g;
  g.external_dirs = options.external_path;
  std::filesystem::path dir = std::filesystem::path(domain_path).parent_path();
  g.domain_dir = (dir.empty() ? std::filesystem::path(".") : dir).string();
  g.use_environment = options.use_environment;
  std::optional<Task> task = ground(*parsed.domain, *parsed.problem, symbols, g, sink,
                                    &local.grounding);
  if (stats != nullptr) *stats = local;
  if (sink.has_errors()) return std::nullopt;
  return task;
}

std::optional<ParseSummary> parse_summary(const std::string& domain_path,
                                          const std::string& problem_path,
                                          const LoadOptions& options, DiagnosticSink& sink) {
  if (!check_strict(options, sink)) return std::nullopt;
  Parsed parsed;
  if (!read_pair(domain_path, problem_path, sink, parsed, /*problem_optional=*/true)) return std::nullopt;
  SymbolTable symbols = typecheck(*parsed.domain, parsed.problem, sink);
  if (sink.has_errors()) return std::nullopt;
  ParseSummary s;
  s.domain_name = parsed.domain->name;
  s.problem_name = parsed.problem ? parsed.problem->name : "(none)";
  s.types = symbols.type_names.size() - 1;
  s.objects = symbols.object_names.size();
  for (const ast::Operator& op : parsed.domain->operators) {
    switch (op.kind) {
      case ast::OperatorKind::ACTION: ++s.actions; break;
      case ast::OperatorKind::DURATIVE_ACTION: ++s.durative_actions; break;
      case ast::OperatorKind::PROCESS: ++s.processes; break;
      case ast::OperatorKind::EVENT: ++s.events; break;
    }
  }
  return s;
}

std::string to_string(const ParseSummary& s) {
  return "domain " + s.domain_name + ", problem " + s.problem_name + ": " +
         std::to_string(s.types) + " types, " + std::to_string(s.objects) + " objects, " +
         std::to_string(s.actions) + " actions, " + std::to_string(s.durative_actions) +
         " durative actions, " + std::to_string(s.processes) + " processes, " +
         std::to_string(s.events) + " events";
}

}  // namespace pddl::core
