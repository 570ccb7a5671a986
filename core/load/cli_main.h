// What the executables' main() functions share once their options are
// declared: parse the command line with CLI11 (help exits 0, a bad command
// line EXIT_USAGE), start the run's limits (run_limits.h), run, and report
// an exception that escaped as an internal error (EXIT_INTERNAL) under the
// program's name; std::bad_alloc under a memory limit is that limit
// (EXIT_MEMORY_LIMIT). Last, stdout is flushed and closed and checked: a
// plan that never reached its reader is a failed write (EXIT_WRITE_FAILED),
// not a success. Header-only; the including executable links CLI11, the
// core library does not.
#pragma once

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>

#include "core/load/exit_codes.h"
#include "core/load/run_limits.h"

namespace pddl {

// A tool started with stdin, stdout or stderr closed would hand that number
// to the first file it opens (an output's temporary file would receive the
// plan meant for stdout). Each closed one is held by /dev/null opened
// read-only, so that writing to it still fails and is reported. Returns
// whether stdout was closed.
inline bool hold_closed_standard_streams() {
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    stdout_closed = stdout_closed || fd == 1;
    int held = open("/dev/null", O_RDONLY);
    if (held >= 0 && held != fd) {
      dup2(held, fd);
      close(held);
    }
  }
  return stdout_closed;
}

// Flushes and closes stdout; a failure turns `code` into EXIT_WRITE_FAILED.
inline int finish_stdout(const char* program, int code, bool stdout_closed) {
  errno = 0;
  std::cout.flush();
  int error = !std::cout ? errno : 0;
  bool failed = !std::cout;
  if (!failed && std::fflush(stdout) != 0) {
    failed = true;
    error = errno;
  }
  // A write that failed earlier (std::cerr flushes std::cout before each
  // message) leaves the stream's error flag, not its errno.
  failed = failed || std::ferror(stdout);
  // Closing reports a delayed write error (NFS, a full disk); EBADF means
  // there was nothing to write to a closed stdout, which loses nothing.
  if (!failed && std::fclose(stdout) != 0 && errno != EBADF) {
    failed = true;
    error = errno;
  }
  if (!failed) return code;
  std::cerr << program << ": cannot write the standard output"
            << (stdout_closed ? ": it was closed" : error != 0 ? std::string(": ") + std::strerror(error) : "")
            << '\n';
  return EXIT_WRITE_FAILED;
}

// `limits` is filled by the options of `app`; it takes effect after parsing.
template <class Run>
int parse_and_run(CLI::App& app, int argc, char** argv, const char* program,
                  core::RunLimits& limits, Run&& run) {
  const bool stdout_closed = hold_closed_standard_streams();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return finish_stdout(program, code == 0 ? 0 : EXIT_USAGE, stdout_closed);
  }
  limits.program = program;
  core::start_run_limits(limits);
  int code = EXIT_INTERNAL;
  try {
    code = run();
  } catch (const std::bad_alloc&) {
    if (core::memory_limit_set()) {
      core::StopReason why = core::request_stop(core::StopReason::MEMORY_LIMIT);
      std::cerr << program << ": " << core::describe_stop(why) << " (an allocation failed)\n";
      code = core::exit_code(why);
    } else {
      std::cerr << program << ": internal error: out of memory (std::bad_alloc)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << '\n';
  }
  code = finish_stdout(program, code, stdout_closed);
  core::stop_run_limits();
  return code;
}

}  // namespace pddl
