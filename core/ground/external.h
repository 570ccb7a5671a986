// Loading external numeric functions from shared libraries.
//
// A domain's (:external-functions (:library "NAME") (f ?a ?b - number) ...)
// block names a library and the functions it provides. At load time (never
// at search time) we find the library, dlopen it, and bind every declared
// function through the C ABI of core/ground/external_abi.h. Anything missing is a
// located error then, so a planner never crashes later on a missing symbol.
#pragma once

#include <string>
#include <vector>

#include "core/task/task.h"
#include "core/typecheck/typecheck.h"
#include "parser/diagnostics.h"

namespace pddl::core {

// Where libraries named without a '/' are looked for, in this order: `dirs`
// (the --external-path flag), `domain_dir`, the PDDL_EXTERNAL_PATH environment
// variable (colon-separated) when `use_environment`, then the build's default
// directory (PDDL_DEFAULT_EXTERNAL_DIR, when compiled in). A name with a '/'
// is a path: an absolute one is used as written, a relative one is resolved
// against `domain_dir` only, never the current folder (a copy planted in the
// folder the tool runs from must not be loaded instead of the domain's).
struct ExternalSearch {
  std::vector<std::string> dirs;
  std::string domain_dir;
  bool use_environment = true;
};

// The directories searched, in order (empty entries dropped).
std::vector<std::string> external_search_dirs(const ExternalSearch& search);

// The file names tried for library `name` in one directory: libNAME.so,
// NAME.so, NAME.
std::vector<std::string> external_library_file_names(const std::string& name);

// "engine-power" -> "pddl_ext_engine_power": every character that cannot be
// part of a C name ('-', and the '.' of VAL's Class.f) becomes '_'.
std::string external_symbol_name(const std::string& function);

// For --no-external: reports, at the first function declared from each
// library, that the library would have to be loaded and is not. Returns
// true when the domain needs no external code.
bool refuse_external_code(const SymbolTable& symbols, DiagnosticSink& sink);

// Loads the libraries and fills task.externals (by the symbol table's
// external index, which is the ExternalId) and task.library_handles.
// Returns false after reporting the first problem of each function.
bool bind_externals(const SymbolTable& symbols, const ExternalSearch& search,
                    DiagnosticSink& sink, Task& task);

}  // namespace pddl::core
