// One call from two file names to a grounded Task: parse, type-check,
// ground (and bind external functions). Also the summary that
// `planner --parse-only` prints.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/ground/grounder.h"
#include "core/task/task.h"
#include "parser/diagnostics.h"

namespace pddl::core {

struct LoadOptions {
  // Tolerated input (missing :requirements, bare fluent names, ...) becomes
  // an error. The sink passed to load_task must be built with the same flag;
  // load_task reports an error if they differ.
  bool strict = false;
  std::vector<std::string> external_path;  // --external-path directories
  bool use_environment = true;             // read PDDL_EXTERNAL_PATH
  // false (--no-external): a domain that needs compiled code is refused
  // with a located error naming the library; nothing is loaded.
  bool allow_external = true;
};

struct LoadStats {
  double parse_seconds = 0.0;
  double typecheck_seconds = 0.0;
  GroundingStats grounding;
};

// Reads the domain from `domain_path` and the problem from `problem_path`.
// Either file may hold both (ENHSP snippets do); if `problem_path` is empty
// or equal to `domain_path`, the problem is taken from the domain file.
// When a file holds several domains, the one the problem names is used.
// Only regular files are read, up to core::kMaxInputBytes (input_file.h).
// Also returns nullopt, without an error, when the run was asked to stop
// (run_limits.h) between two of its phases: callers check stop_requested().
std::optional<Task> load_task(const std::string& domain_path, const std::string& problem_path,
                              const LoadOptions& options, DiagnosticSink& sink,
                              LoadStats* stats = nullptr);

struct ParseSummary {
  std::string domain_name;
  std::string problem_name;
  std::size_t types = 0;    // declared types, `object` not counted
  std::size_t objects = 0;  // domain constants plus problem objects
  std::size_t actions = 0;
  std::size_t durative_actions = 0;
  std::size_t processes = 0;
  std::size_t events = 0;
};

// Parses and type-checks both files (no grounding, no libraries loaded).
// With an empty `problem_path` and a domain file that holds no problem, the
// domain alone is checked (problem_name is "(none)").
// Returns nullopt if anything was reported as an error.
std::optional<ParseSummary> parse_summary(const std::string& domain_path,
                                          const std::string& problem_path,
                                          const LoadOptions& options, DiagnosticSink& sink);

// "domain rover, problem p1: 3 types, 5 objects, 4 actions, 0 durative actions, 2 processes, 1 events"
std::string to_string(const ParseSummary& s);

}  // namespace pddl::core
