// Input files: only regular files are read, and only up to the size cap.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/load/input_file.h"

namespace pddl::core {
namespace {

namespace fs = std::filesystem;

std::string only_message(const DiagnosticSink& sink) {
  return sink.diagnostics().size() == 1 ? format_diagnostic(sink.diagnostics()[0]) : "(several or none)";
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("input_file_test_" + std::to_string(getpid()) + "_" + name);
}

TEST(InputFile, ReadsARegularFile) {
  fs::path p = temp("ok.pddl");
  std::ofstream(p) << "(define (domain d))";
  DiagnosticSink sink;
  EXPECT_EQ(read_input_file(p.string(), "domain", sink), "(define (domain d))");
  EXPECT_FALSE(sink.has_errors());
  fs::remove(p);
}

TEST(InputFile, RefusesADirectory) {
  DiagnosticSink sink;
  EXPECT_FALSE(read_input_file("/tmp", "plan", sink));
  EXPECT_EQ(only_message(sink), "/tmp: error: cannot read plan file: it is a directory, not a regular file");
}

TEST(InputFile, RefusesADeviceBeforeReadingIt) {
  DiagnosticSink sink;
  EXPECT_FALSE(read_input_file("/dev/zero", "domain", sink));
  EXPECT_EQ(only_message(sink),
            "/dev/zero: error: cannot read domain file: it is a character device, not a regular file");
}

TEST(InputFile, RefusesAFifoWithoutBlocking) {
  fs::path p = temp("fifo");
  ASSERT_EQ(mkfifo(p.c_str(), 0600), 0);
  DiagnosticSink sink;
  EXPECT_FALSE(read_input_file(p.string(), "problem", sink));
  EXPECT_NE(only_message(sink).find("it is a FIFO (named pipe), not a regular file"), std::string::npos);
  fs::remove(p);
}

TEST(InputFile, RefusesAFileOverTheCap) {
  fs::path p = temp("big");
  std::ofstream(p).close();
  fs::resize_file(p, kMaxInputBytes + 1);  // sparse: no disk used
  DiagnosticSink sink;
  EXPECT_FALSE(read_input_file(p.string(), "domain", sink));
  EXPECT_EQ(only_message(sink), p.string() + ": error: domain file is larger than the input limit of 256 MB (268435457 bytes)");
  fs::remove(p);
}

TEST(InputFile, AMissingFileSaysWhy) {
  DiagnosticSink sink;
  EXPECT_FALSE(read_input_file("/nonexistent/x.pddl", "domain", sink));
  EXPECT_EQ(only_message(sink), "/nonexistent/x.pddl: error: cannot open domain file: No such file or directory");
}

}  // namespace
}  // namespace pddl::core
