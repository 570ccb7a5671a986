// What the executables' main() functions share once their options are
// declared: parse the command line with CLI11 (help exits 0, a bad command
// line EXIT_USAGE), run, and report an exception that escaped as an
// internal error (EXIT_INTERNAL) under the program's name. Header-only; the
// including executable links CLI11, the core library does not.
#pragma once

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "core/load/exit_codes.h"

namespace pddl {

template <class Run>
int parse_and_run(CLI::App& app, int argc, char** argv, const char* program, Run&& run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : EXIT_USAGE;
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << '\n';
    return EXIT_INTERNAL;
  }
}

}  // namespace pddl
