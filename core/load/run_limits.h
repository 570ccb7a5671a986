// The limits of one run of a tool: a wall-clock deadline and a ceiling on
// resident memory for the WHOLE process (parsing, grounding, heuristic
// set-up, search, refine rounds, plan checks, replay, writing outputs), and
// SIGINT/SIGTERM, which stop a run the same way.
//
// How they hold. A watchdog thread polls the clock and /proc/self/statm
// every 2 ms. When the deadline passes, resident memory reaches 95% of the
// ceiling, or a signal arrives, it raises one flag (the first reason wins).
// Long loops (the search) and the boundaries between phases read it with
// stop_requested(), one relaxed atomic load; the run then stops, reports
// what it has and exits with the reason's code. Where no check runs (inside
// the parser, the grounder, a heuristic's set-up, one plan replay) a
// backstop holds the limit anyway: if the process still runs grace_s after
// the flag went up, or resident memory reaches the ceiling itself, the
// watchdog prints one line (phase, time, memory) and ends the process with
// _exit and the reason's code. Nothing half-written is left behind: the
// output file being written, if any, is a temporary that the backstop
// removes (note_temporary_file).
//
// Process-wide state on purpose: a signal handler and a watchdog thread can
// reach nothing else, and a process runs one tool run.
#pragma once

#include <cstddef>
#include <string>

namespace pddl::core {

enum class StopReason : int { NONE = 0, TIME_LIMIT, MEMORY_LIMIT, SIGNAL };

// The backstop ends the process this long after the flag went up.
inline constexpr double kGraceSeconds = 0.1;

struct RunLimits {
  const char* program = "";    // names the tool in the backstop's message
  double time_limit_s = 0.0;   // 0 = none; wall clock since the process started
  double memory_limit_mb = 0;  // 0 = none; resident set size in MiB
  double grace_s = kGraceSeconds;  // tests that raise the flag lengthen it
};

// The flag goes up at this fraction of the memory ceiling, so that a run
// that stops at a check still has room to report.
inline constexpr double kSoftMemoryFraction = 0.95;

// Starts the watchdog and installs the SIGINT/SIGTERM handlers; main()
// calls it once, after reading the command line. Later calls do nothing.
void start_run_limits(const RunLimits& limits);
// Stops the watchdog and restores the default signal actions (main(), when
// the outputs are written). Does nothing if it was not started.
void stop_run_limits();

// The first limit reached, or SIGNAL, or NONE. Cheap: read it in loops.
StopReason stop_requested();
// For tests and for std::bad_alloc: raise the flag as the watchdog would.
// Returns the reason in force afterwards (the first one raised wins).
StopReason request_stop(StopReason why);

// What the run is doing, named in the backstop's message. `phase` must be a
// string literal (or live as long as the process).
void set_phase(const char* phase);

bool memory_limit_set();
int exit_code(StopReason why);  // EXIT_TIME_LIMIT, EXIT_MEMORY_LIMIT, EXIT_INTERRUPTED
// "time limit of 2 s reached", "memory limit of 200 MB reached",
// "interrupted by SIGINT"
std::string describe_stop(StopReason why);

// The output file being written, which the backstop deletes before it ends
// the process; forget_temporary_file() when it is renamed or removed.
// Only one at a time (outputs are written one after the other).
void note_temporary_file(const std::string& path);
void forget_temporary_file();

// Seconds since the process started (the deadline's origin).
double seconds_since_start();
// Seconds until the deadline (negative once it passed); infinity without
// a time limit.
double seconds_left();

}  // namespace pddl::core
