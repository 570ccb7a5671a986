// The planner's store of visited states, packed into one pool of 64-bit words
// and addressed by StateId (after Fast Downward's state registry).
//
// A record is a key followed by a tail. The key holds what duplicate
// detection compares: time, timed-effect progress, running durative actions,
// the events fired at this instant, the atoms (bit-packed) and the KEY
// fluents (canonical bit patterns: -0.0 is 0.0, one NaN; or their index on
// the --precision grid). The tail holds the exact values of every fluent the
// key does not hold exactly (metric accumulators, dominance fluents, and with
// a grid the KEY fluents too), so that a stored state unpacks to exactly the
// state that was simulated. An open durative instance that can end at any
// time from now on, never has to, and whose end does not read ?duration
// (the solar rover's useBattery, `>= ?duration 0`) has no start time in the
// key: when it started changes nothing to come [AgedOpenInstances]; the tail
// keeps the start.
//
// Records with equal keys are chained, so that the search can compare their
// dominance fluents and path costs; the registry itself knows nothing of
// costs.
//
// With a time shift (time_shift.h) the key leaves out the time, and holds
// each shifted fluent x as x - rate * time (the rover's clock and next-tick
// relative to now): states that differ only by when they happen share a key,
// and the search compares their times. Time and the shifted fluents' exact
// values go to the tail.
//
// With hash compaction a record keeps only the key's 64-bit XXH3 signature
// and the tail (time first): two states whose keys have the same signature
// are taken for the same key, which can wrongly prune a state (an
// omission). With n records the chance of any such collision is at most
// n (n - 1) / 2^65. A compacted record cannot be unpacked whole; the search
// keeps full copies of the states it has yet to expand (full_words) and
// reads stored records only through the tail (value()).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/task/ids.h"
#include "core/task/state.h"
#include "core/task/task.h"
#include "planner/analysis/variable_roles.h"

namespace pddl::planner {

using StateId = core::Id<struct StateTag>;

class StateRegistry {
 public:
  // precision > 0 merges KEY fluents whose values fall into one cell of that
  // width (approximate: see the README on --precision).
  // shift_rate (by NumVarId, empty = no shift): see the header comment.
  StateRegistry(const core::Task& task, const VariableRoles& roles, double precision,
                const std::vector<double>& shift_rate = {}, bool compact = false);

  // Packs `s` into the registry's scratch buffer; the next calls refer to it.
  void pack(const core::State& s);
  // First stored record whose key equals the packed scratch key, or none.
  StateId find_packed() const;
  // Stores the packed scratch state as a new record (chained after any
  // record with the same key) and returns its id.
  StateId insert_packed();

  StateId next_same_key(StateId id) const { return StateId(records_[id.index()].next_same_key); }

  // Not for compacted records (see above).
  void unpack(StateId id, core::State& out) const;
  // The packed scratch state, whole, and a state from such words.
  std::vector<std::uint64_t> full_words() const { return scratch_; }
  std::uint32_t full_key_words() const { return scratch_key_words_; }
  // The hash of the packed scratch key (XXH3 of its words).
  std::uint64_t packed_hash() const { return scratch_hash_; }
  void unpack_words(const std::vector<std::uint64_t>& w, std::uint32_t key_words, core::State& out) const;
  bool compact() const { return compact_; }
  // Upper bound on the probability that hash compaction merged two
  // different keys so far (0 without compaction).
  double omission_probability() const;
  // The exact value of fluent `var` in record `id`.
  double value(StateId id, core::NumVarId var) const;

  std::size_t size() const { return records_.size(); }
  // Bytes held by the pool, the record table and the hash slots.
  std::size_t memory_bytes() const;
  // Bytes the next growth of a nearly full container would add (vectors
  // double): a memory limit must allow for it before it happens.
  std::size_t pending_growth_bytes() const;

 private:
  struct Record {
    std::uint64_t offset = 0;
    std::uint64_t hash = 0;
    std::uint32_t key_words = 0;
    std::uint32_t total_words = 0;
    std::int32_t next_same_key = -1;
  };

  bool key_equal(const Record& r, std::span<const std::uint64_t> key) const;
  bool aged(const core::RunningAction& r, double now) const;
  void unpack_from(const std::uint64_t* w, std::size_t key_words, core::State& out) const;
  std::size_t slot_of(std::uint64_t hash, std::span<const std::uint64_t> key) const;
  void grow();

  const core::Task& task_;
  double precision_;
  bool compact_ = false;
  std::vector<double> shift_rate_;  // empty: time is in the key
  std::size_t tail_first_ = 0;      // 1 when the tail starts with the time
  std::vector<std::int32_t> key_vars_;   // fluents in the key
  std::vector<std::int32_t> tail_vars_;  // fluents in the tail (exact)
  std::vector<std::int32_t> tail_slot_;  // by NumVarId: index into the tail, or -1
  std::vector<std::int32_t> key_slot_;   // by NumVarId: index into key values, or -1
  std::size_t atom_words_ = 0;

  std::vector<std::uint64_t> pool_;
  std::vector<Record> records_;
  std::vector<std::int32_t> slots_;  // open addressing: head record of each key, -1 = empty

  std::vector<bool> end_reads_duration_;  // by DurativeId
  std::vector<double> aged_starts_;        // scratch of pack()
  std::vector<std::uint64_t> scratch_;
  std::uint32_t scratch_key_words_ = 0;
  std::uint64_t scratch_hash_ = 0;
};

}  // namespace pddl::planner
