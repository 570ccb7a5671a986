// A universal plan as a file: for every state of the explored space, on the
// planner's grid (grid.h), its optimal cost to go and decision, or the mark
// that no goal is reachable from it. The planner writes it (`planner
// --universal`); the planner's lookup and the validator's closed loop read it.
//
// Layout (little-endian, as written on this machine):
//   "PDDLPOL1"                 magic, 8 bytes
//   u64 header length, then the header as JSON: format version, domain and
//     problem names, the digest of the grounded task (task_digest), the grid
//     (GridSpec), the decision labels, the key layout (KeyPacker bases and
//     widths), the entry counts and the build statistics
//   live entries, sorted by packed key: keys (key_words u64 each), then
//     costs (f64 each), then decisions (u32 each)
//   dead entries (no goal reachable), sorted: keys only
//   u64 XXH3-64 checksum of every byte before it
//
// Reading checks the magic, the version, every size against the file's
// length and the checksum before anything is used, and open_for() checks
// that the table was built for this task: a corrupted or mismatched table
// is a PolicyError with a message, never a wrong decision.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/policy/grid.h"
#include "core/policy/key_packer.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::core::policy {

class PolicyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kFormatVersion = 1;
// Decisions besides the label indices.
inline constexpr std::uint32_t kDecisionGoal = 0xfffffffeU;  // the goal is reached here: stop
inline constexpr std::uint32_t kDecisionNone = 0xffffffffU;  // no goal is reachable

// What a decision does: wait for the next tick, or apply a snap (found by
// name in the task the table is used with): an action, a durative start
// with its duration or with the duration left open, or the end of an open
// instance.
struct DecisionLabel {
  bool wait = true;
  Snap::Kind kind = Snap::Kind::ACTION;
  std::string name;  // the ground operator's name ("accelerate"); empty for waiting
  double duration = 0.0;  // START, closed
  bool open = false;      // START: the duration is decided by a later END

  // The snap, given the index of the operator named `name`.
  Snap snap(std::int32_t index) const;
};

// "wait", "accelerate", "heat [6]", "heat [open]", "end heat"
std::string to_string(const DecisionLabel& label);

// A digest of the grounded task: names, initial state, and the compiled
// conditions, effects and rates (static fluents are folded into those, so
// two problems that differ only in a constant differ here).
std::uint64_t task_digest(const Task& task);

struct TableEntry {
  double cost = 0.0;              // +inf for a dead entry
  std::uint32_t decision = kDecisionNone;
};

class PolicyTable {
 public:
  std::uint32_t version = kFormatVersion;
  std::string domain_name, problem_name;
  std::uint64_t digest = 0;
  GridSpec spec;
  std::vector<DecisionLabel> labels;
  std::string build_json = "{}";  // statistics of the build, for people

  // Builds the sorted sections from unsorted entries: keys[i] with entry[i].
  void set_entries(const std::vector<Fields>& keys, const std::vector<TableEntry>& entries);
  // The same from keys packed with `packer` (the explorer's layout), the
  // entry of key i being (cost[i], decision[i]): the table repacks them with
  // the narrowest layout for the ranges they hold.
  void set_packed_entries(const KeyPacker& packer, const std::vector<std::uint64_t>& words,
                          const std::vector<double>& cost, const std::vector<std::uint32_t>& decision);

  void write(const std::string& path) const;
  static PolicyTable read(const std::string& path);
  // Throws PolicyError unless the table was built for `task` (names and digest).
  void check_task(const Task& task) const;

  std::size_t live_count() const { return cost_.size(); }
  std::size_t dead_count() const { return dead_.size() / std::max<std::size_t>(1, packer_.words()); }
  std::size_t size() const { return live_count() + dead_count(); }
  std::size_t file_bytes() const;
  const KeyPacker& packer() const { return packer_; }

  // The entry of exactly this key, or none.
  std::optional<TableEntry> find(const Fields& key) const;
  // Keys of the table equal to `key` in every field before field `first_free`
  // (the later ones may differ), at most `limit` of them.
  std::vector<Fields> near_keys(const Fields& key, std::size_t first_free, std::size_t limit) const;
  // Every entry in key order: f(key, entry).
  template <class F>
  void for_each(F&& f) const;

 private:
  std::vector<std::uint64_t> packed_key(const Fields& key) const;

  KeyPacker packer_;
  std::vector<std::uint64_t> live_;  // live_count() * words
  std::vector<double> cost_;
  std::vector<std::uint32_t> decision_;
  std::vector<std::uint64_t> dead_;  // dead_count() * words
};

template <class F>
void PolicyTable::for_each(F&& f) const {
  const std::size_t w = packer_.words();
  Fields key;
  for (std::size_t i = 0; i < cost_.size(); ++i) {
    packer_.unpack(live_.data() + i * w, key);
    f(key, TableEntry{cost_[i], decision_[i]});
  }
  for (std::size_t i = 0; i < dead_count(); ++i) {
    packer_.unpack(dead_.data() + i * w, key);
    f(key, TableEntry{std::numeric_limits<double>::infinity(), kDecisionNone});
  }
}

}  // namespace pddl::core::policy
