// planner-mpi under mpirun (planner/search/mpi/mpi_search.h): on 2 and 3
// ranks, the small tasks of the search tests and the rover base problem
// have the serial planner's optimal cost and exit code (the same rounds), a
// plan called valid holds under `validate`, and the work is spread over the
// ranks; a time limit on a long search, or a signal to one rank, stops
// every rank with that limit's exit code (no hang). Without MPI in the
// build, or without mpirun, every test says so and is skipped.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/planner/small_tasks.h"

namespace pddl::planner::testing {
namespace {

namespace fs = std::filesystem;
const std::string ROOT = PDDL_SOURCE_DIR;
const std::string MPIRUN = MPIRUN_EXE;  // "" when CMake found none

struct Child {
  int code = -1;  // exit code, -1 if killed
  double seconds = 0.0;
  std::string err;
};

fs::path work_dir() {
  fs::path d = fs::temp_directory_path() / ("mpi_test_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

struct RemoveWorkDir : ::testing::Environment {
  void TearDown() override { fs::remove_all(work_dir()); }
};
const ::testing::Environment* const kRemoveWorkDir = ::testing::AddGlobalTestEnvironment(new RemoveWorkDir);

// Runs args with stdout to /dev/null and stderr kept; killed after 120 s
// (a hang is a failure, not a stuck test). `signal_one_rank`: SIGTERM to
// one child of mpirun (a rank) after that many seconds.
Child run(const std::vector<std::string>& args, double signal_one_rank = 0.0) {
  const fs::path err_path = work_dir() / ("stderr." + std::to_string(std::rand()));
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, 2);
    int out = open("/dev/null", O_WRONLY);
    dup2(out, 1);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (signal_one_rank > 0.0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(signal_one_rank));
    std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
    pid_t rank = 0, last = 0;
    while (children >> rank) last = rank;
    if (last > 0) kill(last, SIGTERM);
  }
  int status = 0;
  for (int waited = 0; waitpid(pid, &status, WNOHANG) == 0; ++waited) {
    if (waited == 12000) kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  Child c;
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream f(err_path);
  std::stringstream text;
  text << f.rdbuf();
  c.err = text.str();
  return c;
}

// mpirun as root, on more ranks than cores, in a container.
std::vector<std::string> mpirun(int ranks) {
  return {MPIRUN, "--allow-run-as-root", "--oversubscribe", "--mca", "btl_vader_single_copy_mechanism", "none",
          "-np", std::to_string(ranks), PLANNER_MPI_EXE};
}

// Why these tests cannot run here, or "" (GTEST_SKIP must be in the test's
// own body: it returns from the function it is in).
std::string mpi_missing() {
  if (!HAVE_MPI) return "this build has no MPI (CMake found none): planner-mpi was not built";
  if (MPIRUN.empty() || !fs::exists(MPIRUN)) return "mpirun not found: apt-get install openmpi-bin";
  return "";
}
#define SKIP_WITHOUT_MPI()                                        \
  if (const std::string why = mpi_missing(); !why.empty()) {      \
    GTEST_SKIP() << why;                                          \
  }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f, nullptr, false);
}

struct Solved {
  int code = -1;
  double cost = NAN;
  std::vector<std::int64_t> by_rank;
};

// One run that finds a plan: its exit code (0, or 7 where the planner's own
// continuous-time check rejects the discretised plan), the cost of its last
// round from --json; a plan it calls valid must be valid for `validate`.
Solved solve(std::vector<std::string> args, const std::string& domain, const std::string& problem,
             const std::vector<std::string>& extra, const std::vector<std::string>& check_extra,
             const std::string& tag) {
  const fs::path json = work_dir() / (tag + ".json"), plan = work_dir() / (tag + ".plan");
  args.insert(args.end(), {domain, problem, "--optimal", "--json", json.string(), "--plan-out", plan.string()});
  args.insert(args.end(), extra.begin(), extra.end());
  const Child c = run(args);
  Solved s;
  s.code = c.code;
  EXPECT_TRUE(c.code == 0 || c.code == 7) << tag << "\n" << c.err;
  const nlohmann::json j = read_json(json);
  if (j.is_discarded()) return s;
  const nlohmann::json& round = j["rounds"].back();
  s.cost = round.value("cost", NAN);
  if (round.contains("expanded_by_rank")) s.by_rank = round["expanded_by_rank"].get<std::vector<std::int64_t>>();
  if (c.code != 0) return s;
  std::vector<std::string> check = {VALIDATE_EXE, domain, problem, plan.string()};
  check.insert(check.end(), check_extra.begin(), check_extra.end());
  const Child v = run(check);
  EXPECT_EQ(v.code, 0) << tag << ": validate\n" << v.err;
  return s;
}

class Mpi : public ::testing::TestWithParam<Case> {};

TEST_P(Mpi, TwoAndThreeRanksFindTheSerialOptimumAndAPlanThatValidates) {
  SKIP_WITHOUT_MPI();
  const Case& c = GetParam();
  const fs::path domain = work_dir() / (std::string(c.name) + "-domain.pddl");
  const fs::path problem = work_dir() / (std::string(c.name) + "-problem.pddl");
  std::ofstream(domain) << c.domain;
  std::ofstream(problem) << c.problem;
  std::ostringstream horizon;
  horizon << c.horizon;
  const std::vector<std::string> extra = {"--horizon", horizon.str()};
  const Solved serial = solve({PLANNER_EXE}, domain, problem, extra, {}, std::string(c.name) + ".serial");
  for (int ranks : {2, 3}) {
    const std::string tag = std::string(c.name) + ".np" + std::to_string(ranks);
    const Solved s = solve(mpirun(ranks), domain, problem, extra, {}, tag);
    EXPECT_EQ(s.code, serial.code) << tag;  // the same rounds, the same verdict
    EXPECT_NEAR(s.cost, serial.cost, 1e-9 * std::max(1.0, std::fabs(serial.cost))) << tag;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, Mpi, small_tasks(), case_name);

const std::string ROVER_DOMAIN = ROOT + "/domains/rover-domain.pddl";
const std::string ROVER_PROBLEM = ROOT + "/problems/rover-problem.pddl";
constexpr double kRoverOptimum = 1345.675157;  // problems/known-answers.tsv (4,027 serial expansions)

TEST(MpiRover, TwoAndThreeRanksFindTheKnownOptimumWithTheWorkSpread) {
  SKIP_WITHOUT_MPI();
  const std::vector<std::string> extra = {"--external-path", ROVER_LIBRARY_DIR};
  for (int ranks : {2, 3}) {
    const std::string tag = "rover.np" + std::to_string(ranks);
    const Solved s = solve(mpirun(ranks), ROVER_DOMAIN, ROVER_PROBLEM, extra, extra, tag);
    EXPECT_EQ(s.code, 0) << tag;
    EXPECT_NEAR(s.cost, kRoverOptimum, 1e-6 * kRoverOptimum) << tag;
    ASSERT_EQ(s.by_rank.size(), static_cast<std::size_t>(ranks)) << tag;
    for (std::int64_t e : s.by_rank) EXPECT_GT(e, 100) << tag << ": a rank did almost nothing";
  }
}

TEST(MpiRover, ATimeLimitStopsEveryRank) {
  SKIP_WITHOUT_MPI();
  // rover-10m takes minutes of search: two seconds stop it.
  std::vector<std::string> args = mpirun(2);
  args.insert(args.end(), {ROVER_DOMAIN, ROOT + "/problems/rover-10m.pddl", "--optimal", "--time-limit", "2",
                           "--external-path", ROVER_LIBRARY_DIR});
  const Child c = run(args);
  EXPECT_EQ(c.code, 5) << c.err;
  EXPECT_LT(c.seconds, 30.0) << c.err;
}

TEST(MpiRover, ASignalToOneRankEndsEveryRank) {
  SKIP_WITHOUT_MPI();
  std::vector<std::string> args = mpirun(2);
  // rover-10m: a search far longer than the 4 s before the signal (5 m now
  // ends within them on 2 ranks).
  args.insert(args.end(), {ROVER_DOMAIN, ROOT + "/problems/rover-10m.pddl", "--optimal", "--external-path",
                           ROVER_LIBRARY_DIR});
  const Child c = run(args, 4.0);
  EXPECT_EQ(c.code, 8) << c.err;  // the other rank hears STOP, then DONE: interrupted too
  EXPECT_LT(c.seconds, 30.0) << c.err;
  EXPECT_NE(c.err.find("interrupted"), std::string::npos) << c.err;
}

TEST(MpiRover, ABadInputIsExitThreeOnEveryRank) {
  SKIP_WITHOUT_MPI();
  std::vector<std::string> args = mpirun(2);
  args.insert(args.end(), {ROVER_DOMAIN, ROOT + "/problems/no-such-problem.pddl"});
  const Child c = run(args);
  EXPECT_EQ(c.code, 3) << c.err;
}

}  // namespace
}  // namespace pddl::planner::testing
