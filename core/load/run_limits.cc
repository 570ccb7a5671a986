#include "core/load/run_limits.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <thread>
#include <ctime>

#include "core/load/exit_codes.h"

namespace pddl::core {

namespace {

using Clock = std::chrono::steady_clock;

// How long the process ran before this file's static initialisation (exec,
// dynamic linking: tens of ms on a loaded machine): its start time from
// /proc/self/stat (field 22, in clock ticks since boot) against the boot
// clock now. 0 if unknown.
double seconds_before_static_init() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (f == nullptr) return 0.0;
  char buf[1024];
  std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  buf[n] = '\0';
  // The command name (field 2) may hold spaces: count fields after its ')'.
  const char* p = std::strrchr(buf, ')');
  unsigned long long start_ticks = 0;
  if (p == nullptr || std::sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %*u %*u %*d %*d %*d %*d %*d %*d %llu",
                                  &start_ticks) != 1) {
    return 0.0;
  }
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  double ran = static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9 -
               static_cast<double>(start_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
  return ran > 0.0 && ran < 10.0 ? ran : 0.0;
}

// The deadline's origin: the start of the process, so that the limit
// counts everything the user waits for.
const Clock::time_point kProcessStart =
    Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds_before_static_init()));
constexpr int kPollMs = 2;

// Everything below is reached from the signal handler or the watchdog
// thread, hence process-wide. Atomics of int and pointers are lock-free,
// and namespace-scope atomics are constant-initialised, so the handler may
// touch them at any moment.
std::atomic<int> g_reason{static_cast<int>(StopReason::NONE)};
std::atomic<int> g_signal{0};
std::atomic<const char*> g_phase{"start-up"};
std::atomic<bool> g_started{false};
std::atomic<bool> g_stopping{false};
// The pipe wakes the watchdog from a signal handler (write(2) is
// async-signal-safe; a condition variable is not).
int g_wake[2] = {-1, -1};
RunLimits g_limits;  // written before the thread starts, read-only after
std::thread g_watchdog;
// The temporary output file to delete before the backstop's _exit.
char g_temp_path[4096];
std::atomic<bool> g_temp_set{false};

long resident_kb(int statm_fd) {
  if (statm_fd < 0) return 0;
  char buf[128];
  ssize_t n = pread(statm_fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return 0;
  buf[n] = '\0';
  unsigned long pages = 0, resident = 0;
  if (std::sscanf(buf, "%lu %lu", &pages, &resident) != 2) return 0;
  return static_cast<long>(resident * (static_cast<unsigned long>(sysconf(_SC_PAGESIZE)) / 1024));
}

long peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

void write_stderr(const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    ssize_t n = write(2, text, left);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      return;
    }
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

// The reason's message into `buf` (no allocation: the backstop uses it).
void stop_text(StopReason why, char* buf, std::size_t size) {
  switch (why) {
    case StopReason::TIME_LIMIT:
      std::snprintf(buf, size, "time limit of %g s reached", g_limits.time_limit_s);
      break;
    case StopReason::MEMORY_LIMIT:
      std::snprintf(buf, size, "memory limit of %g MB reached", g_limits.memory_limit_mb);
      break;
    case StopReason::SIGNAL:
      std::snprintf(buf, size, "interrupted by %s", signal_name(g_signal.load()));
      break;
    case StopReason::NONE: std::snprintf(buf, size, "running"); break;
  }
}

// The backstop: one line with what is known, the half-written output
// removed, and the reason's exit code.
[[noreturn]] void end_process(long resident) {
  auto why = static_cast<StopReason>(g_reason.load());
  char reason[128], line[512];
  stop_text(why, reason, sizeof reason);
  std::snprintf(line, sizeof line,
                "%s: %s during %s; ended after %.2f s, resident memory %ld MB (peak %ld MB)\n",
                g_limits.program, reason, g_phase.load(), seconds_since_start(), resident / 1024,
                peak_kb() / 1024);
  write_stderr(line);
  if (g_temp_set.load()) unlink(g_temp_path);
  _exit(exit_code(why));
}

extern "C" void on_signal(int sig) {
  int saved = errno;
  int none = static_cast<int>(StopReason::NONE);
  if (g_reason.compare_exchange_strong(none, static_cast<int>(StopReason::SIGNAL))) {
    g_signal.store(sig);
    char byte = 1;
    if (write(g_wake[1], &byte, 1) < 0) {
      // The watchdog polls anyway when limits are set; nothing else to do.
    }
  } else {
    // A second signal, or one while the run already stops: the user wants
    // out now. The code stays that of the first reason.
    write_stderr("interrupted again: ending now\n");
    if (g_temp_set.load()) unlink(g_temp_path);
    _exit(exit_code(static_cast<StopReason>(g_reason.load())));
  }
  errno = saved;
}

void watchdog_loop() {
  int statm = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  const bool polling = g_limits.time_limit_s > 0 || g_limits.memory_limit_mb > 0;
  const Clock::time_point never = Clock::time_point::max();
  const Clock::time_point deadline =
      g_limits.time_limit_s > 0
          ? kProcessStart + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(g_limits.time_limit_s))
          : never;
  const long soft_kb = static_cast<long>(g_limits.memory_limit_mb * kSoftMemoryFraction * 1024);
  const long hard_kb = static_cast<long>(g_limits.memory_limit_mb * 1024);
  Clock::time_point backstop = never;
  while (!g_stopping.load()) {
    pollfd p{g_wake[0], POLLIN, 0};
    int timeout = polling || backstop != never ? kPollMs : -1;
    if (poll(&p, 1, timeout) > 0) {
      char drain[64];
      if (read(g_wake[0], drain, sizeof drain) < 0) continue;
    }
    if (g_stopping.load()) break;
    Clock::time_point now = Clock::now();
    if (now >= deadline) request_stop(StopReason::TIME_LIMIT);
    long resident = hard_kb > 0 ? resident_kb(statm) : 0;
    if (hard_kb > 0 && resident >= soft_kb) request_stop(StopReason::MEMORY_LIMIT);
    if (stop_requested() != StopReason::NONE && backstop == never) {
      backstop = now + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(g_limits.grace_s));
    }
    if (now >= backstop || (hard_kb > 0 && resident >= hard_kb)) {
      end_process(resident > 0 ? resident : resident_kb(statm));
    }
  }
  if (statm >= 0) close(statm);
}

}  // namespace

void start_run_limits(const RunLimits& limits) {
  if (g_started.exchange(true)) return;
  g_limits = limits;
  if (pipe2(g_wake, O_CLOEXEC | O_NONBLOCK) != 0) g_wake[0] = g_wake[1] = -1;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  g_watchdog = std::thread(watchdog_loop);
}

void stop_run_limits() {
  if (!g_started.load() || g_stopping.exchange(true)) return;
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  char byte = 0;
  if (write(g_wake[1], &byte, 1) < 0) {
    // The watchdog then wakes at its next poll (or never, without limits:
    // it is blocked in poll(-1) only when nothing is polled, and the pipe
    // write failing means it is full, so poll returns at once).
  }
  if (g_watchdog.joinable()) g_watchdog.join();
}

StopReason stop_requested() { return static_cast<StopReason>(g_reason.load(std::memory_order_relaxed)); }

StopReason request_stop(StopReason why) {
  int none = static_cast<int>(StopReason::NONE);
  g_reason.compare_exchange_strong(none, static_cast<int>(why));
  return stop_requested();
}

void set_phase(const char* phase) { g_phase.store(phase); }

bool memory_limit_set() { return g_limits.memory_limit_mb > 0; }

int exit_code(StopReason why) {
  switch (why) {
    case StopReason::TIME_LIMIT: return EXIT_TIME_LIMIT;
    case StopReason::MEMORY_LIMIT: return EXIT_MEMORY_LIMIT;
    case StopReason::SIGNAL: return EXIT_INTERRUPTED;
    case StopReason::NONE: break;
  }
  return EXIT_SOLVED;
}

std::string describe_stop(StopReason why) {
  char buf[128];
  stop_text(why, buf, sizeof buf);
  return buf;
}

void note_temporary_file(const std::string& path) {
  g_temp_set.store(false);
  if (path.size() >= sizeof g_temp_path) return;  // too long to note; left behind at worst
  std::memcpy(g_temp_path, path.c_str(), path.size() + 1);
  g_temp_set.store(true);
}

void forget_temporary_file() { g_temp_set.store(false); }

double seconds_since_start() {
  return std::chrono::duration<double>(Clock::now() - kProcessStart).count();
}

double seconds_left() {
  if (g_limits.time_limit_s <= 0) return std::numeric_limits<double>::infinity();
  return g_limits.time_limit_s - seconds_since_start();
}

}  // namespace pddl::core
