// The tools as processes: limits that hold for the whole run (parsing
// included), signals that stop a search with its statistics, and a standard
// output that cannot be written. Each tool runs as a child; wait4() gives
// its peak resident memory. Timings are sanity bounds only (a 1 s limit
// must stop well before 15 s); bench/limits.sh measures them.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string ROOT = PDDL_SOURCE_DIR;
const std::string TANK_DOMAIN = ROOT + "/tests/bad/common/tank-domain.pddl";
const std::string TANK_PROBLEM = ROOT + "/tests/bad/common/tank-problem.pddl";
const std::string TANK_PLAN = ROOT + "/tests/bad/common/tank.plan";

struct Child {
  int code = -1;          // exit code, or -1 if killed by a signal
  double seconds = 0.0;   // wall clock
  long peak_mb = 0;       // ru_maxrss
  std::string err;        // stderr
};

struct Spawn {
  std::vector<std::string> args;
  std::string stdout_path = "/dev/null";  // "" = closed
  int signal = 0;                         // sent after signal_after seconds
  double signal_after = 0.0;
  long address_space_mb = 0;              // RLIMIT_AS of the child, 0 = none
  long file_size_bytes = 0;               // RLIMIT_FSIZE of the child (writes fail), 0 = none
};

fs::path work_dir() {
  fs::path d = fs::temp_directory_path() / ("limits_test_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

// The work folder (with its 50 MB problem) goes when the tests end.
struct RemoveWorkDir : ::testing::Environment {
  void TearDown() override { fs::remove_all(work_dir()); }
};
const ::testing::Environment* const kRemoveWorkDir = ::testing::AddGlobalTestEnvironment(new RemoveWorkDir);

Child run(const Spawn& s) {
  fs::path err_path = work_dir() / "stderr";
  auto start = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, 2);
    if (s.stdout_path.empty()) {
      close(1);
    } else {
      int out = open(s.stdout_path.c_str(), O_WRONLY);
      dup2(out, 1);
    }
    if (s.address_space_mb > 0) {
      rlimit r{static_cast<rlim_t>(s.address_space_mb) << 20, static_cast<rlim_t>(s.address_space_mb) << 20};
      setrlimit(RLIMIT_AS, &r);
    }
    if (s.file_size_bytes > 0) {
      signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
      rlimit r{static_cast<rlim_t>(s.file_size_bytes), static_cast<rlim_t>(s.file_size_bytes)};
      setrlimit(RLIMIT_FSIZE, &r);
    }
    std::vector<char*> argv;
    for (const std::string& a : s.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Child c;
  if (s.signal != 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s.signal_after));
    kill(pid, s.signal);
  }
  int status = 0;
  rusage usage{};
  // A hang is a failure, not a stuck test: kill after 120 s.
  for (int waited = 0; wait4(pid, &status, WNOHANG, &usage) == 0; ++waited) {
    if (waited == 12000) kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  c.peak_mb = usage.ru_maxrss / 1024;
  std::ifstream f(err_path);
  std::stringstream text;
  text << f.rdbuf();
  c.err = text.str();
  return c;
}

// A tank problem of about `mb` MB: the goal names one of a great many
// objects, so that reading, checking and grounding it is the slow part.
std::string big_problem(int mb) {
  fs::path p = work_dir() / ("big-" + std::to_string(mb) + ".pddl");
  if (fs::exists(p)) return p.string();
  std::ofstream f(p);
  f << "(define (problem big) (:domain tank)\n (:objects";
  const long count = static_cast<long>(mb) * (1 << 20) / 12;
  for (long i = 0; i < count; ++i) f << " object" << i;
  f << ")\n (:init (= (level) 0) (= (rate) 2) (= (target) 10) (= (capacity) 15))\n"
       " (:goal (and (closed-full) (not (spilled)))))\n";
  return p.string();
}

TEST(Limits, TimeLimitHoldsWhileReadingABigProblem) {
  Child c = run({{PLANNER_EXE, TANK_DOMAIN, big_problem(50), "--time-limit", "1"}});
  EXPECT_EQ(c.code, 5) << c.err;
  EXPECT_LT(c.seconds, 15.0) << c.err;
  EXPECT_NE(c.err.find("time limit of 1 s reached"), std::string::npos) << c.err;
}

TEST(Limits, MemoryLimitHoldsWhileReadingABigProblem) {
  Child c = run({{PLANNER_EXE, TANK_DOMAIN, big_problem(50), "--memory-limit", "100"}});
  EXPECT_EQ(c.code, 6) << c.err;
  EXPECT_LT(c.peak_mb, 110) << c.err;
  EXPECT_NE(c.err.find("memory limit of 100 MB reached"), std::string::npos) << c.err;
}

TEST(Limits, AFailedAllocationUnderAMemoryLimitIsThatLimit) {
  // The address space runs out (std::bad_alloc) before resident memory
  // reaches the limit.
  Spawn s{{PLANNER_EXE, TANK_DOMAIN, big_problem(50), "--memory-limit", "4000"}};
  s.address_space_mb = 400;
  Child c = run(s);
  EXPECT_EQ(c.code, 6) << c.err;
  EXPECT_NE(c.err.find("memory limit of 4000 MB reached (an allocation failed)"), std::string::npos) << c.err;
}

TEST(Limits, TheFirstLimitReachedGivesTheCode) {
  // The deadline comes while the problem is read, long before the memory
  // ceiling would (the whole problem takes about 2 GB; reading reaches
  // 150 MB in 0.7 s on an idle machine, so the ceiling is far above that).
  Child c = run({{PLANNER_EXE, TANK_DOMAIN, big_problem(50), "--time-limit", "1", "--memory-limit", "1200"}});
  EXPECT_EQ(c.code, 5) << c.err;
}

TEST(Limits, ValidatorTimeLimitHoldsDuringTheReplay) {
  // The heater's flow is not polynomial, and its plan lasts 1e6 s: 1e8
  // checks of the event that watches it.
  const std::string dir = ROOT + "/tests/bad/common/";
  Child c = run({{VALIDATE_EXE, dir + "heater-domain.pddl", dir + "heater-problem.pddl", dir + "heater-long.plan",
                  "--time-limit", "1"}});
  EXPECT_EQ(c.code, 5) << c.err;
  EXPECT_LT(c.seconds, 15.0) << c.err;
  EXPECT_NE(c.err.find("validate: time limit of 1 s reached"), std::string::npos) << c.err;
}

TEST(Limits, ValidatorMemoryLimitHoldsWhileReadingABigProblem) {
  Child c = run({{VALIDATE_EXE, TANK_DOMAIN, big_problem(50), TANK_PLAN, "--memory-limit", "80"}});
  EXPECT_EQ(c.code, 6) << c.err;
  EXPECT_LT(c.peak_mb, 88) << c.err;
}

TEST(Signals, SigintStopsTheSearchAndPrintsItsStatistics) {
  // Blind search expands from the start (the default heuristic spends its
  // first seconds on the root's estimate, where the backstop ends the run).
  Child c = run({{PLANNER_EXE, ROOT + "/domains/rover-domain.pddl", ROOT + "/problems/rover-10m.pddl",
                  "--heuristic", "blind"},
                 "/dev/null", SIGINT, 2.0});
  EXPECT_EQ(c.code, 8) << c.err;
  EXPECT_NE(c.err.find("[search] dt 1 s: interrupted; expanded"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("planner: interrupted by SIGINT"), std::string::npos) << c.err;
}

TEST(Signals, SigintPrintsTheBestPlanFoundSoFar) {
  // The rebate task's branch and bound finds a cheaper plan again and again.
  const std::string dir = ROOT + "/tests/bad/common/";
  fs::path out = work_dir() / "rebate.out";
  std::ofstream(out).close();
  Child c = run({{PLANNER_EXE, dir + "rebate-domain.pddl", dir + "rebate-problem.pddl"}, out.string(), SIGINT, 1.0});
  EXPECT_EQ(c.code, 8) << c.err;
  EXPECT_NE(c.err.find("planner: the best plan found so far (cost "), std::string::npos) << c.err;
  std::ifstream f(out);
  std::stringstream plan;
  plan << f.rdbuf();
  EXPECT_NE(plan.str().find(": (buy)"), std::string::npos) << plan.str().substr(0, 200);
}

TEST(Signals, SigtermWhileReadingEndsTheRun) {
  Child c = run({{PLANNER_EXE, TANK_DOMAIN, big_problem(50)}, "/dev/null", SIGTERM, 0.5});
  EXPECT_EQ(c.code, 8) << c.err;
  EXPECT_LT(c.seconds, 15.0) << c.err;
  EXPECT_NE(c.err.find("interrupted by SIGTERM"), std::string::npos) << c.err;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream text;
  text << f.rdbuf();
  return text.str();
}

TEST(Outputs, AWriteThatFailsHalfwayKeepsTheOldFileWhole) {
  // Files may not grow past 300 bytes: the JSON (about 1 KB) fails halfway.
  fs::path json = work_dir() / "stats.json";
  std::ofstream(json) << "{\"old\": true}\n";
  Spawn s{{PLANNER_EXE, TANK_DOMAIN, TANK_PROBLEM, "--quiet", "--json", json.string()}};
  s.file_size_bytes = 300;
  Child c = run(s);
  EXPECT_EQ(c.code, 9) << c.err;
  EXPECT_NE(c.err.find("planner: cannot write '" + json.string() + "': File too large"), std::string::npos) << c.err;
  EXPECT_EQ(read_file(json), "{\"old\": true}\n");
  for (const auto& entry : fs::directory_iterator(work_dir())) {
    EXPECT_EQ(entry.path().filename().string().find(".stats.json"), std::string::npos) << "left: " << entry.path();
  }
}

TEST(Stdout, AClosedStdoutIsAFailedWrite) {
  Child c = run({{PLANNER_EXE, TANK_DOMAIN, TANK_PROBLEM, "--quiet"}, ""});
  EXPECT_EQ(c.code, 9) << c.err;
  EXPECT_NE(c.err.find("planner: cannot write the standard output: it was closed"), std::string::npos)
      << c.err;
}

TEST(Stdout, AFullStdoutIsAFailedWrite) {
  Child p = run({{PLANNER_EXE, TANK_DOMAIN, TANK_PROBLEM, "--quiet"}, "/dev/full"});
  EXPECT_EQ(p.code, 9) << p.err;
  EXPECT_NE(p.err.find("planner: cannot write the standard output"), std::string::npos) << p.err;
  Child v = run({{VALIDATE_EXE, TANK_DOMAIN, TANK_PROBLEM, TANK_PLAN}, "/dev/full"});
  EXPECT_EQ(v.code, 9) << v.err;
}

}  // namespace
