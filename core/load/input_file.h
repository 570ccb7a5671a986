// Reading the tools' input files (domain, problem, plan) with the checks a
// hostile or mistaken path needs: only a regular file is read (a directory,
// /dev/zero, a FIFO or a socket is refused before a byte is read, so that
// nothing reads without bound or blocks), and no input larger than
// kMaxInputBytes is read at all (the parser holds the whole text and its
// AST in memory; 256 MB of PDDL is far beyond any real task).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "parser/diagnostics.h"

namespace pddl::core {

inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

// The contents of `path`, or nullopt after an error in `sink` located at the
// file ("plan.txt: error: it is a directory, not a plan file"). `what` names
// the kind of file in messages: "domain", "problem", "plan".
std::optional<std::string> read_input_file(const std::string& path, const std::string& what,
                                           DiagnosticSink& sink);

}  // namespace pddl::core
