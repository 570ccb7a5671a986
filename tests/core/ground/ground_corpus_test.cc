// Every domain/problem pair of a few PDDL+ benchmark folders loads (parse,
// type check, ground) without an error; and the project's rover model loads
// with its external engine-power library.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "core/load/load.h"

namespace pddl::core {
namespace {

namespace fs = std::filesystem;

std::string head_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Comments removed, whitespace squeezed out: "(define(problem".
std::string squeezed(const std::string& text) {
  std::string out;
  bool comment = false;
  for (char c : text) {
    if (c == ';') comment = true;
    if (c == '\n') comment = false;
    if (!comment && !std::isspace(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

bool is_problem(const std::string& text) {
  return squeezed(text).find("(define(problem") != std::string::npos;
}
bool is_domain(const std::string& text) {
  return !is_problem(text) && squeezed(text).find("(define(domain") != std::string::npos;
}

// Files that really are broken, with the error they must get (path relative
// to benchmarks/).
std::map<std::string, std::string> broken_files() {
  std::map<std::string, std::string> m = {
      // closes (define ...) before its :metric
      {"descent--patty/instances/prob_earth20.pddl", "unexpected ':metric'"},
      // an extra ')' in the goal
      {"enhsp-test-snippets/trigonometric_functions/sample.pddl", "unexpected '(', expected ')'"},
  };
  // Not broken, since the lenient reading (#12): the delta re-encoding's
  // problems 02-12 ask for (not (crashed)), undeclared, and super_small.pddl
  // (a problem of another car domain) for (goal_reached); both are declared
  // from that use, with a warning, and are false.
  return m;
}

struct Pair {
  std::string domain, problem;
};

// Pairs each problem with the domain file nearest to it (same folder, then
// the parent folders up to `root`); `domain.pddl` wins among several.
std::vector<Pair> pairs_in(const fs::path& root) {
  std::vector<fs::path> domains, problems;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".pddl") continue;
    std::string text = head_of(e.path());
    if (is_problem(text)) problems.push_back(e.path());
    else if (is_domain(text)) domains.push_back(e.path());
  }
  std::sort(domains.begin(), domains.end());
  std::sort(problems.begin(), problems.end());
  std::vector<Pair> out;
  for (const fs::path& p : problems) {
    for (fs::path dir = p.parent_path();; dir = dir.parent_path()) {
      std::vector<fs::path> here;
      for (const fs::path& d : domains) {
        if (d.parent_path() == dir) here.push_back(d);
      }
      if (!here.empty()) {
        fs::path pick = here[0];
        for (const fs::path& d : here) {
          if (d.filename() == "domain.pddl") pick = d;
        }
        out.push_back({pick.string(), p.string()});
        break;
      }
      if (dir == root || dir == dir.parent_path()) break;
    }
  }
  return out;
}

class CorpusFolder : public ::testing::TestWithParam<const char*> {};

TEST_P(CorpusFolder, EveryPairGrounds) {
  fs::path root = fs::path(PDDL_SHARED_DIR) / "benchmarks" / GetParam();
  if (!fs::exists(root)) GTEST_SKIP() << root << " is absent";
  std::vector<Pair> pairs = pairs_in(root);
  ASSERT_FALSE(pairs.empty());
  double seconds = 0;
  std::size_t ops = 0, known_broken = 0;
  const std::map<std::string, std::string> broken = broken_files();
  for (const Pair& p : pairs) {
    DiagnosticSink sink;
    LoadStats stats;
    std::optional<Task> task = load_task(p.domain, p.problem, LoadOptions{}, sink, &stats);
    std::stringstream diag;
    sink.print(diag);
    fs::path rel = fs::relative(p.problem, fs::path(PDDL_SHARED_DIR) / "benchmarks");
    std::string expected_error;
    if (auto it = broken.find(rel.string()); it != broken.end()) expected_error = it->second;
    if (!expected_error.empty()) {
      EXPECT_FALSE(task.has_value()) << p.problem;
      EXPECT_NE(diag.str().find(expected_error), std::string::npos) << p.problem << "\n" << diag.str();
      ++known_broken;
      continue;
    }
    EXPECT_TRUE(task.has_value()) << p.problem << "\n" << diag.str();
    EXPECT_FALSE(sink.has_errors()) << diag.str();
    if (task) {
      ops += task->actions.size() + task->events.size() + task->processes.size() +
             task->durative_actions.size();
    }
    seconds += stats.grounding.seconds;
  }
  std::cout << "[corpus] " << GetParam() << ": " << pairs.size() << " pairs (" << known_broken
            << " known broken), " << ops
            << " ground operators, grounding " << seconds << " s\n";
}

INSTANTIATE_TEST_SUITE_P(
    PddlPlus, CorpusFolder,
    ::testing::Values("coffee--val", "car--dino", "solar-rover--dino", "nonlinear-solar-rover--dino",
                      "planetary-lander--upmurphi", "sleeping-beauty-capacitor--val",
                      "vending-machine--val", "linear-car--patty", "baxter", "hvac",
                      "descent--patty", "car-nonlinear--enhsp", "linear-generator--dino",
                      "generator-events--smtplan", "enhsp-test-snippets"),
    [](const ::testing::TestParamInfo<const char*>& info) {
      std::string s = info.param;
      for (char& c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return s;
    });

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

// The --parse-only summary agrees with a plain count of the keywords.
TEST(ParseSummary, CountsOperatorsOfBenchmarkDomains) {
  fs::path root = fs::path(PDDL_SHARED_DIR) / "benchmarks";
  if (!fs::exists(root)) GTEST_SKIP() << root << " is absent";
  for (const char* folder : {"coffee--val", "planetary-lander--upmurphi", "baxter"}) {
    for (const Pair& p : pairs_in(root / folder)) {
      std::string text = squeezed(head_of(p.domain));
      DiagnosticSink sink;
      auto s = parse_summary(p.domain, p.problem, LoadOptions{}, sink);
      ASSERT_TRUE(s) << p.problem;
      EXPECT_EQ(s->actions, count_of(text, "(:action")) << p.domain;
      EXPECT_EQ(s->durative_actions, count_of(text, "(:durative-action")) << p.domain;
      EXPECT_EQ(s->processes, count_of(text, "(:process")) << p.domain;
      EXPECT_EQ(s->events, count_of(text, "(:event")) << p.domain;
    }
  }
}

TEST(LoadTask, StrictTurnsToleratedInputIntoErrors) {
  fs::path dir = fs::path(PDDL_SHARED_DIR) / "benchmarks" / "coffee--val";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  std::vector<Pair> pairs = pairs_in(dir);
  ASSERT_FALSE(pairs.empty());
  LoadOptions strict;
  strict.strict = true;
  DiagnosticSink sink(true);
  EXPECT_FALSE(load_task(pairs[0].domain, pairs[0].problem, strict, sink));  // :time requirement
  EXPECT_TRUE(sink.has_errors());
  DiagnosticSink mismatched(false);
  EXPECT_FALSE(load_task(pairs[0].domain, pairs[0].problem, strict, mismatched));
}

// The project's own model: processes, events and the external engine-power
// function together. Both variants must ground to the same operators.
TEST(RoverModel, LoadsWithItsExternalLibrary) {
  std::string root = PDDL_SOURCE_DIR;
  LoadOptions options;
  options.external_path = {ROVER_LIBRARY_DIR};
  options.use_environment = false;
  DiagnosticSink sink;
  LoadStats stats;
  auto task = load_task(root + "/domains/rover-domain.pddl", root + "/problems/rover-problem.pddl",
                        options, sink, &stats);
  std::stringstream diag;
  sink.print(diag);
  ASSERT_TRUE(task) << diag.str();
  ASSERT_EQ(task->externals.size(), 1u);
  EXPECT_EQ(task->externals[0].name, "engine-power");
  ASSERT_NE(task->externals[0].fn, nullptr);
  // Equation 1 of MODEL.md at v = 150 cm/s, a = 20 cm/s^2 (V = 1.5, A = 0.2).
  double args[8] = {150, 20, 1.2, 0.3, 0.5, 100, 9.81, 0.01};
  double V = 1.5, A = 0.2;
  double expected = (0.5 * 1.2 * V * V * 0.3 * 0.5 + 100 * (9.81 * 0.01 + A)) * V;
  EXPECT_NEAR(task->externals[0].fn(args, 8), expected, 1e-12);
  EXPECT_EQ(task->library_handles.size(), 1u);
  std::cout << "[rover] " << to_string(stats.grounding) << "\n";

  DiagnosticSink sink2;
  auto inline_task = load_task(root + "/domains/rover-inline-domain.pddl",
                               root + "/problems/rover-problem.pddl", options, sink2);
  std::stringstream diag2;
  sink2.print(diag2);
  ASSERT_TRUE(inline_task) << diag2.str();
  EXPECT_TRUE(inline_task->externals.empty());
  auto names = [](const auto& list) {
    std::vector<std::string> n;
    for (const auto& x : list) n.push_back(x.name);
    return n;
  };
  EXPECT_EQ(names(task->actions), names(inline_task->actions));
  EXPECT_EQ(names(task->processes), names(inline_task->processes));
  EXPECT_EQ(names(task->events), names(inline_task->events));
  EXPECT_EQ(task->numvar_names, inline_task->numvar_names);
}

TEST(RoverModel, ParseSummaryCountsTheModel) {
  std::string root = PDDL_SOURCE_DIR;
  DiagnosticSink sink;
  auto s = parse_summary(root + "/domains/rover-domain.pddl", root + "/problems/rover-problem.pddl",
                         LoadOptions{}, sink);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->domain_name, "rover");
  EXPECT_GT(s->actions + s->processes + s->events, 0u);
  std::cout << "[rover] " << to_string(*s) << "\n";
}

}  // namespace
}  // namespace pddl::core
