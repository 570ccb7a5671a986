#include "planner/universal/key_store.h"

#include <cstring>
#include <stdexcept>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace pddl::planner::universal {

using core::policy::Fields;
using core::policy::KeyPacker;

KeyStore::KeyStore(std::size_t fields) : packer_(fields) { slots_.assign(1024, kEmpty); }

std::uint64_t KeyStore::hash_of(const std::uint64_t* words) const {
  return XXH3_64bits(words, packer_.words() * sizeof(std::uint64_t));
}

std::size_t KeyStore::slot_of(const std::uint64_t* words) const {
  const std::size_t w = packer_.words();
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash_of(words) & mask;; i = (i + 1) & mask) {
    const std::uint32_t id = slots_[i];
    if (id == kEmpty || std::memcmp(pool_.data() + std::size_t{id} * w, words, w * sizeof(std::uint64_t)) == 0) {
      return i;
    }
  }
}

void KeyStore::rehash(std::size_t slots) {
  slots_.assign(slots, kEmpty);
  const std::size_t w = packer_.words();
  const std::size_t mask = slots - 1;
  for (std::size_t id = 0; id < count_; ++id) {
    std::size_t i = hash_of(pool_.data() + id * w) & mask;
    while (slots_[i] != kEmpty) i = (i + 1) & mask;
    slots_[i] = static_cast<std::uint32_t>(id);
  }
}

// Every stored key in the wider layout; the pool may grow a word per key.
void KeyStore::repack(const KeyPacker& wider) {
  std::vector<std::uint64_t> pool(count_ * wider.words());
  Fields f;
  for (std::size_t id = 0; id < count_; ++id) {
    packer_.unpack(pool_.data() + id * packer_.words(), f);
    wider.pack(f, pool.data() + id * wider.words());
  }
  pool_.swap(pool);
  packer_ = wider;
  rehash(slots_.size());
}

std::pair<std::uint32_t, bool> KeyStore::insert(const Fields& key) {
  if (!packer_.fits(key)) {
    KeyPacker wider = packer_;
    wider.widen_for(key);
    repack(wider);
  }
  const std::size_t w = packer_.words();
  scratch_.resize(w);
  packer_.pack(key, scratch_.data());
  std::size_t slot = slot_of(scratch_.data());
  if (slots_[slot] != kEmpty) return {slots_[slot], false};
  if (count_ >= kEmpty - 1) throw std::length_error("more than 2^32 - 2 states: the table's ids are 32-bit");
  // Keep the table at most half full so that probes stay short.
  if ((count_ + 1) * 2 > slots_.size()) {
    rehash(slots_.size() * 2);
    slot = slot_of(scratch_.data());
  }
  pool_.insert(pool_.end(), scratch_.begin(), scratch_.end());
  const auto id = static_cast<std::uint32_t>(count_++);
  slots_[slot] = id;
  return {id, true};
}

void KeyStore::key(std::uint32_t id, Fields& out) const {
  packer_.unpack(pool_.data() + std::size_t{id} * packer_.words(), out);
}

}  // namespace pddl::planner::universal
