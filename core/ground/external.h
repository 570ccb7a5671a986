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
// directory (PDDL_DEFAULT_EXTERNAL_DIR, when compiled in).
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

// Loads the libraries and fills task.externals (by the symbol table's
// external index, which is the ExternalId) and task.library_handles.
// Returns false after reporting the first problem of each function.
bool bind_externals(const SymbolTable& symbols, const ExternalSearch& search,
                    DiagnosticSink& sink, Task& task);

}  // namespace pddl::core
