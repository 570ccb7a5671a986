// Packs a key (grid.h: a fixed list of integer fields) into a few 64-bit
// words, each field in as many bits as its range needs (after Fast
// Downward's int_packer). Field i holds value - base[i] in bits[i] bits.
// Fields are placed in order from the most significant bit of the first
// word on and never straddle two words, so comparing packed keys word by
// word as unsigned numbers orders them as their fields: the table's
// binary search and its "equal but for the last fields" scan rely on it.
//
// The explorer does not know the ranges beforehand: it widens a field when a
// value does not fit (widen_for) and repacks what it stored. The table is
// written with the narrowest layout for the ranges it holds.
#pragma once

#include <cstdint>
#include <vector>

#include "core/policy/grid.h"

namespace pddl::core::policy {

class KeyPacker {
 public:
  KeyPacker() = default;
  // `fields` fields, each 1 bit wide from base 0.
  explicit KeyPacker(std::size_t fields);
  // The layout given (from a table header); bits in [1, 64].
  KeyPacker(std::vector<std::int64_t> base, std::vector<std::uint8_t> bits);
  // The narrowest layout holding every field i in [lo[i], hi[i]].
  static KeyPacker for_ranges(const Fields& lo, const Fields& hi);

  std::size_t fields() const { return base_.size(); }
  std::size_t words() const { return words_; }
  const std::vector<std::int64_t>& base() const { return base_; }
  const std::vector<std::uint8_t>& bits() const { return bits_; }

  // Does field i of `key` lie in its range (and every field, for fits())?
  bool field_fits(std::size_t i, std::int64_t value) const;
  bool fits(const Fields& key) const;
  // Widens every field `key` does not fit, with room to spare (the range at
  // least doubles), and lays the fields out again. True if anything changed.
  bool widen_for(const Fields& key);

  // `key` must fit.
  void pack(const Fields& key, std::uint64_t* out) const;
  void unpack(const std::uint64_t* in, Fields& out) const;

 private:
  void lay_out();

  std::vector<std::int64_t> base_;
  std::vector<std::uint8_t> bits_;
  std::vector<std::uint16_t> word_;   // by field: which word
  std::vector<std::uint8_t> shift_;   // by field: shift of its lowest bit
  std::size_t words_ = 0;
};

}  // namespace pddl::core::policy
