// Universal plans through the two executables, on the rover of the
// project's own files (a 16 cm trip with one cooling, by t = 22): `planner
// --universal` writes a table whose initial cost to go is A*'s optimum,
// `planner --policy --state` looks states up, `validate --policy` runs it in
// closed loop; a table used with another problem, another grid, or
// corrupted is refused with a message and exit code 3.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
const std::string ROOT = PDDL_SOURCE_DIR;
const std::string DOMAIN = ROOT + "/domains/rover-domain.pddl";
const std::string TINY = ROOT + "/tests/planner/universal/data/rover-tiny.pddl";
const std::string LIB = std::string(" --external-path ") + ROVER_LIBRARY_DIR;

struct Outcome {
  int code = -1;
  std::string out;
};

Outcome run(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " " + args + LIB + " 2>&1";
  Outcome r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string temp(const std::string& name) {
  return (fs::temp_directory_path() / ("policy_cli_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

// One table for the whole suite (it takes a second or two to build).
const std::string& table() {
  static const std::string path = [] {
    const std::string t = temp("tiny.tbl");
    const Outcome r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --universal " + t + " --universal-samples " + t +
                                           ".samples --samples 40 --json " + t + ".json");
    EXPECT_EQ(r.code, 0) << r.out;
    return t;
  }();
  return path;
}

TEST(PolicyCli, TheInitialCostToGoIsTheOptimalPlansCost) {
  const std::string plan_json = temp("astar.json");
  const Outcome a = run(PLANNER_EXE, DOMAIN + " " + TINY + " --json " + plan_json);
  ASSERT_EQ(a.code, 0) << a.out;
  const double optimum = nlohmann::json::parse(std::ifstream(plan_json))["rounds"][0]["cost"].get<double>();
  const nlohmann::json u = nlohmann::json::parse(std::ifstream(table() + ".json"))["universal"];
  EXPECT_NEAR(u["root_cost_to_go"][0].get<double>(), optimum, 1e-9 * optimum);
  EXPECT_EQ(u["merged"].get<int>(), 0);
  EXPECT_GT(u["states"].get<int>(), 1000);
}

TEST(PolicyCli, ClosedLoopFromTheStartAndFromSampledStartsAgrees) {
  const Outcome r = run(VALIDATE_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --starts " + table() + ".samples");
  // A decision on a comparison's exact boundary may fail by rounding (the
  // run says so); anything else must agree.
  EXPECT_TRUE(r.code == 0 || r.out.find("exact boundary") != std::string::npos) << r.out;
  EXPECT_NE(r.out.find("run 0: initial state: table cost to go"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("41 runs, 41 starts in the table"), std::string::npos) << r.out;
}

TEST(PolicyCli, LookupSnapsOffGridStatesAndSaysWhenOutside) {
  Outcome r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{}'");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("decision: start-engine"), std::string::npos) << r.out;
  // The charge is past its safe level: any such value is the start's cell.
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{\"fluents\": {\"charge\": 17960.4}}'");
  EXPECT_NE(r.out.find("decision: start-engine"), std::string::npos) << r.out;
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{\"fluents\": {\"d\": 0.00003}}'");
  EXPECT_NE(r.out.find("snapped to the grid: d +3e-05"), std::string::npos) << r.out;
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{\"fluents\": {\"d\": 3, \"s\": 3}}'");
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("outside the table"), std::string::npos) << r.out;
  // Past 17.x cm no goal is reachable: the header answers, whatever the table holds.
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{\"fluents\": {\"d\": 30}}'");
  EXPECT_NE(r.out.find("no goal is reachable: every achiever of the goal needs d <= 17"), std::string::npos) << r.out;
}

TEST(PolicyCli, VerifyComparesWithBlindSearchFromTheState) {
  const Outcome r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --state '{}' --verify");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("the table agrees"), std::string::npos) << r.out;
}

TEST(PolicyCli, AMismatchedTableIsRefused) {
  const std::string other = ROOT + "/tests/planner/data/rover-short.pddl";
  Outcome r = run(VALIDATE_EXE, DOMAIN + " " + other + " --policy " + table());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("problem 'rover-tiny'"), std::string::npos) << r.out;
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --delta 0.5 --state '{}'");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("--delta"), std::string::npos) << r.out;
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + table() + " --precision 0.01 --state '{}'");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("--precision"), std::string::npos) << r.out;
}

TEST(PolicyCli, ACorruptedTableIsRefused) {
  std::string bytes;
  {
    std::ifstream f(table(), std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    bytes = s.str();
  }
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  const std::string bad = temp("bad.tbl");
  std::ofstream(bad, std::ios::binary) << bytes;
  Outcome r = run(VALIDATE_EXE, DOMAIN + " " + TINY + " --policy " + bad);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("checksum mismatch"), std::string::npos) << r.out;
  r = run(PLANNER_EXE, DOMAIN + " " + TINY + " --policy " + bad + " --state '{}'");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_EQ(r.out.find("decision:"), std::string::npos) << "no decision from a corrupted table";
}

}  // namespace
