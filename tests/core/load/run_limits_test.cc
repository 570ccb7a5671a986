// The run's stop flag: the first reason wins, a signal raises it (the
// handler only sets the flag and wakes the watchdog), and the watchdog
// raises it at the deadline. One process-wide start for the whole binary,
// as in the tools.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "core/load/exit_codes.h"
#include "core/load/run_limits.h"

namespace pddl::core {
namespace {

TEST(RunLimits, SignalDeadlineAndFirstReasonWins) {
  EXPECT_EQ(stop_requested(), StopReason::NONE);
  // A deadline far enough that the signal comes first, and a backstop that
  // does not end this process before stop_run_limits().
  start_run_limits({"test", 60.0, 0.0, 600.0});
  std::raise(SIGTERM);
  EXPECT_EQ(stop_requested(), StopReason::SIGNAL);
  EXPECT_EQ(describe_stop(StopReason::SIGNAL), "interrupted by SIGTERM");
  EXPECT_EQ(exit_code(StopReason::SIGNAL), EXIT_INTERRUPTED);
  // Later reasons do not replace the first.
  EXPECT_EQ(request_stop(StopReason::MEMORY_LIMIT), StopReason::SIGNAL);
  stop_run_limits();
  EXPECT_EQ(describe_stop(StopReason::TIME_LIMIT), "time limit of 60 s reached");
  EXPECT_EQ(exit_code(StopReason::TIME_LIMIT), EXIT_TIME_LIMIT);
  EXPECT_EQ(exit_code(StopReason::MEMORY_LIMIT), EXIT_MEMORY_LIMIT);
}

}  // namespace
}  // namespace pddl::core
