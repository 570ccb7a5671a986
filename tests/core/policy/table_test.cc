// The table file (core/policy/policy_table.h): it reads back what was
// written, and a corrupted or mismatched table is a clear error, never a
// wrong decision.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/policy/lookup.h"
#include "core/policy/policy_table.h"
#include "core/policy/table_json.h"
#include "core/sim/simulator.h"
#include "tests/core/policy/policy_test_util.h"

namespace pddl::core::policy {
namespace {

using testing::heater_grid;
using testing::heater_task;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pddl_policy_" + name + "_" + std::to_string(::getpid()))).string();
}

// A table over a few made-up heater states: decision "switch-on" with cost
// 3 - temp, one goal entry and one dead entry.
PolicyTable small_table(const Task& task) {
  PolicyTable t;
  t.domain_name = task.domain_name;
  t.problem_name = task.problem_name;
  t.digest = task_digest(task);
  t.spec = heater_grid(task);
  t.labels = {DecisionLabel{}, DecisionLabel{false, Snap::Kind::ACTION, "switch-on", 0.0}};
  Simulator sim(task);
  std::vector<Fields> keys;
  std::vector<TableEntry> entries;
  for (int i = 0; i < 5; ++i) {
    State s = sim.initial_state();
    s.values[static_cast<std::size_t>(core::testing::var_index(task, "temp"))] = 0.5 * i;
    Fields k;
    key_of(t.spec, s, i == 4, k);
    keys.push_back(k);
    entries.push_back(i == 4 ? TableEntry{0.0, kDecisionGoal}
                      : i == 3 ? TableEntry{std::numeric_limits<double>::infinity(), kDecisionNone}
                               : TableEntry{3.0 - 0.5 * i, 1});
  }
  t.set_entries(keys, entries);
  return t;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f << bytes;
}

TEST(PolicyTable, ReadsBackWhatItWrote) {
  const Task task = heater_task();
  const PolicyTable t = small_table(task);
  const std::string path = temp_path("roundtrip");
  t.write(path);
  const PolicyTable r = PolicyTable::read(path);
  EXPECT_EQ(r.size(), 5U);
  EXPECT_EQ(r.live_count(), 4U);
  EXPECT_EQ(r.dead_count(), 1U);
  EXPECT_EQ(std::filesystem::file_size(path), t.file_bytes());
  std::vector<std::pair<Fields, TableEntry>> a, b;
  t.for_each([&](const Fields& k, const TableEntry& e) { a.emplace_back(k, e); });
  r.for_each([&](const Fields& k, const TableEntry& e) { b.emplace_back(k, e); });
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_EQ(a[i].second.decision, b[i].second.decision);
    EXPECT_EQ(a[i].second.cost, b[i].second.cost);
    const std::optional<TableEntry> e = r.find(a[i].first);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->decision, a[i].second.decision);
  }
  EXPECT_NO_THROW(r.check_task(task));
  std::remove(path.c_str());
}

TEST(PolicyTable, EveryCorruptedByteIsACleanError) {
  // Flip one byte at a time at many places: the read must throw a
  // PolicyError (the checksum, a size or the header), never return a table.
  const Task task = heater_task();
  const std::string path = temp_path("corrupt");
  small_table(task).write(path);
  const std::string good = read_all(path);
  int checked = 0;
  for (std::size_t at = 0; at < good.size(); at += std::max<std::size_t>(1, good.size() / 97)) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    write_all(path, bad);
    EXPECT_THROW(PolicyTable::read(path), PolicyError) << "byte " << at;
    ++checked;
  }
  EXPECT_GT(checked, 90);
  write_all(path, good.substr(0, good.size() - 9));  // truncated
  try {
    PolicyTable::read(path);
    ADD_FAILURE() << "a truncated table was read";
  } catch (const PolicyError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "the message names the file";
  }
  write_all(path, "not a table at all");
  EXPECT_THROW(PolicyTable::read(path), PolicyError);
  std::remove(path.c_str());
  EXPECT_THROW(PolicyTable::read(path), PolicyError);  // missing
}

TEST(PolicyTable, RefusesATaskItWasNotBuiltFor) {
  const Task task = heater_task();
  const PolicyTable t = small_table(task);
  // Another problem name.
  EXPECT_THROW(t.check_task(heater_task("other")), PolicyError);
  // The same names, another constant in the goal: the digest differs.
  try {
    t.check_task(heater_task("warm", "4"));
    ADD_FAILURE() << "a table was accepted for a different task";
  } catch (const PolicyError& e) {
    EXPECT_NE(std::string(e.what()).find("digest"), std::string::npos) << e.what();
  }
  // The same names and goal, another value of a static fluent, which the
  // grounder folds into an action's precondition.
  EXPECT_THROW(t.check_task(heater_task("warm", "3", "5")), PolicyError);
  // A lookup on a mismatched task refuses to start.
  EXPECT_THROW(PolicyLookup(t, heater_task("warm", "4")), PolicyError);
}

TEST(PolicyTable, RefusesADecisionTheTaskDoesNotHave) {
  const Task task = heater_task();
  PolicyTable t = small_table(task);
  t.labels[1].name = "explode";
  EXPECT_THROW(PolicyLookup(t, task), PolicyError);
}

TEST(PolicyLookup, SnapsToTheCellSaysByHowMuchAndSaysWhenOutside) {
  const Task task = heater_task();
  const PolicyTable t = small_table(task);
  const PolicyLookup lookup(t, task);
  Simulator sim(task);
  State s = sim.initial_state();
  const std::size_t temp = static_cast<std::size_t>(core::testing::var_index(task, "temp"));
  s.values[temp] = 1.0002;  // cell 1.000 (grid 1e-3), 0.0002 off
  LookupResult r = lookup.look_up(s, false);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(lookup.decision_name(r.entry.decision), "switch-on");
  EXPECT_DOUBLE_EQ(r.entry.cost, 2.0);
  EXPECT_NEAR(r.offsets[0], 0.0002, 1e-12);
  EXPECT_NE(describe(lookup, r).find("snapped to the grid: temp +0.0002"), std::string::npos) << describe(lookup, r);
  s.values[temp] = 1.0004;  // near the border but inside: no neighbour needed
  EXPECT_TRUE(lookup.look_up(s, false).found());
  s.values[temp] = 1.0006;  // just across the border: the cell next to it holds the state
  r = lookup.look_up(s, false);
  ASSERT_TRUE(r.found());
  EXPECT_TRUE(r.neighbour);
  s.values[temp] = 1.7;  // no cell
  r = lookup.look_up(s, false);
  EXPECT_EQ(r.status, LookupStatus::OUTSIDE);
  EXPECT_NE(describe(lookup, r).find("outside the table"), std::string::npos);
  s.values[temp] = 1.5;  // the dead entry
  EXPECT_TRUE(lookup.look_up(s, false).dead());
  s.time = 25.0;  // past the deadline
  EXPECT_EQ(lookup.look_up(s, false).status, LookupStatus::PAST_DEADLINE);
  s.time = 0.5;  // not a decision instant
  EXPECT_EQ(lookup.look_up(s, false).status, LookupStatus::NOT_KEYABLE);
}

TEST(PolicyTable, ExportsOneJSONLinePerEntry) {
  const Task task = heater_task();
  std::ostringstream out;
  export_json_lines(small_table(task), out, 0);
  std::istringstream in(out.str());
  std::vector<nlohmann::json> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(nlohmann::json::parse(l));
  ASSERT_EQ(lines.size(), 6U);  // the header and five entries
  EXPECT_EQ(lines[0]["domain"], "heater");
  int dead = 0, goal = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    dead += lines[i]["decision"].is_null() ? 1 : 0;
    goal += lines[i]["decision"] == "goal reached" ? 1 : 0;
  }
  EXPECT_EQ(dead, 1);
  EXPECT_EQ(goal, 1);
}

}  // namespace
}  // namespace pddl::core::policy
