// The explored states' keys, packed to a fixed number of words each
// (core/policy/key_packer.h) in one pool, found by hash (open addressing
// over 32-bit ids; the hash is recomputed, not stored, to keep a state small).
// Ids are dense: the i-th key inserted has id i. When a key does not fit the
// current field widths, the packer widens and every stored key is repacked.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/policy/grid.h"
#include "core/policy/key_packer.h"

namespace pddl::planner::universal {

class KeyStore {
 public:
  explicit KeyStore(std::size_t fields);

  // The id of `key`, inserting it if new (second: true when inserted).
  std::pair<std::uint32_t, bool> insert(const core::policy::Fields& key);
  void key(std::uint32_t id, core::policy::Fields& out) const;

  std::size_t size() const { return count_; }
  const core::policy::KeyPacker& packer() const { return packer_; }
  // The packed keys, packer().words() a key, in id order.
  const std::vector<std::uint64_t>& words() const { return pool_; }
  // Frees the hash slots (no more inserts or lookups; keys stay readable).
  void drop_index() { std::vector<std::uint32_t>().swap(slots_); }
  std::size_t memory_bytes() const {
    return pool_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(std::uint32_t);
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffU;
  std::uint64_t hash_of(const std::uint64_t* words) const;
  std::size_t slot_of(const std::uint64_t* words) const;
  void rehash(std::size_t slots);
  void repack(const core::policy::KeyPacker& wider);

  core::policy::KeyPacker packer_;
  std::vector<std::uint64_t> pool_;  // count_ * packer_.words()
  std::vector<std::uint32_t> slots_;
  std::size_t count_ = 0;
  std::vector<std::uint64_t> scratch_;
};

}  // namespace pddl::planner::universal
