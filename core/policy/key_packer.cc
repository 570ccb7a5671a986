#include "core/policy/key_packer.h"

#include <bit>
#include <stdexcept>

namespace pddl::core::policy {

namespace {

// Unsigned distance hi - lo without overflow (lo <= hi).
std::uint64_t span(std::int64_t lo, std::int64_t hi) {
  return static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
}

std::uint8_t bits_for(std::uint64_t max_offset) {
  return static_cast<std::uint8_t>(std::max(1, 64 - std::countl_zero(max_offset)));
}

std::uint64_t max_offset(std::uint8_t bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

}  // namespace

KeyPacker::KeyPacker(std::size_t fields) : base_(fields, 0), bits_(fields, 1) { lay_out(); }

KeyPacker::KeyPacker(std::vector<std::int64_t> base, std::vector<std::uint8_t> bits)
    : base_(std::move(base)), bits_(std::move(bits)) {
  if (base_.size() != bits_.size()) throw std::invalid_argument("key layout: bases and widths differ in number");
  for (std::uint8_t b : bits_) {
    if (b < 1 || b > 64) throw std::invalid_argument("key layout: a field width outside 1..64");
  }
  lay_out();
}

KeyPacker KeyPacker::for_ranges(const Fields& lo, const Fields& hi) {
  std::vector<std::uint8_t> bits(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) bits[i] = bits_for(span(lo[i], hi[i]));
  return KeyPacker(lo, std::move(bits));
}

void KeyPacker::lay_out() {
  word_.assign(base_.size(), 0);
  shift_.assign(base_.size(), 0);
  std::size_t word = 0;
  int free = 64;  // bits left in `word`, filled from the top
  for (std::size_t i = 0; i < base_.size(); ++i) {
    if (bits_[i] > free) {
      ++word;
      free = 64;
    }
    free -= bits_[i];
    word_[i] = static_cast<std::uint16_t>(word);
    shift_[i] = static_cast<std::uint8_t>(free);
  }
  words_ = base_.empty() ? 0 : word + 1;
}

bool KeyPacker::field_fits(std::size_t i, std::int64_t value) const {
  return value >= base_[i] && span(base_[i], value) <= max_offset(bits_[i]);
}

bool KeyPacker::fits(const Fields& key) const {
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (!field_fits(i, key[i])) return false;
  }
  return true;
}

bool KeyPacker::widen_for(const Fields& key) {
  bool changed = false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (field_fits(i, key[i])) continue;
    changed = true;
    const auto top = static_cast<std::int64_t>(static_cast<std::uint64_t>(base_[i]) + max_offset(bits_[i]));
    std::int64_t lo = std::min(base_[i], key[i]);
    const std::int64_t hi = std::max(top, key[i]);
    // Leave as much room again on the side that grew, so that a field
    // growing steadily is widened a logarithmic number of times.
    const std::uint64_t room = span(lo, hi);
    std::uint8_t extra = 0;
    if (key[i] < base_[i]) {
      lo = static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) - std::min(room, span(INT64_MIN, lo)));
    } else {
      extra = 1;
    }
    bits_[i] = static_cast<std::uint8_t>(std::min(64, bits_for(span(lo, hi)) + extra));
    base_[i] = lo;
  }
  if (changed) lay_out();
  return changed;
}

void KeyPacker::pack(const Fields& key, std::uint64_t* out) const {
  for (std::size_t w = 0; w < words_; ++w) out[w] = 0;
  for (std::size_t i = 0; i < key.size(); ++i) {
    out[word_[i]] |= span(base_[i], key[i]) << shift_[i];
  }
}

void KeyPacker::unpack(const std::uint64_t* in, Fields& out) const {
  out.resize(base_.size());
  for (std::size_t i = 0; i < base_.size(); ++i) {
    const std::uint64_t v = (in[word_[i]] >> shift_[i]) & max_offset(bits_[i]);
    out[i] = static_cast<std::int64_t>(static_cast<std::uint64_t>(base_[i]) + v);
  }
}

}  // namespace pddl::core::policy
