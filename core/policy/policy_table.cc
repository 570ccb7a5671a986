#include "core/policy/policy_table.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "core/policy/table_json.h"

namespace pddl::core::policy {

namespace {

constexpr char kMagic[8] = {'P', 'D', 'D', 'L', 'P', 'O', 'L', '1'};

int compare_words(const std::uint64_t* a, const std::uint64_t* b, std::size_t w) {
  for (std::size_t i = 0; i < w; ++i) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

// The first index in [0, n) whose key is not less than `key`.
std::size_t lower_bound(const std::vector<std::uint64_t>& keys, std::size_t n, std::size_t w,
                        const std::uint64_t* key) {
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (compare_words(keys.data() + mid * w, key, w) < 0) lo = mid + 1; else hi = mid;
  }
  return lo;
}

// Writes and hashes what it writes.
class Writer {
 public:
  explicit Writer(const std::string& path) : out_(path, std::ios::binary), state_(XXH3_createState()) {
    XXH3_64bits_reset(state_);
    if (!out_) throw PolicyError("cannot write " + path);
  }
  ~Writer() { XXH3_freeState(state_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void bytes(const void* p, std::size_t n) {
    out_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
    XXH3_64bits_update(state_, p, n);
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void finish(const std::string& path) {
    const std::uint64_t sum = XXH3_64bits_digest(state_);
    out_.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out_.close();
    if (!out_) throw PolicyError("cannot write " + path);
  }

 private:
  std::ofstream out_;
  XXH3_state_t* state_;
};

// Reads with every size checked against what is left of the file.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path, std::ios::binary), state_(XXH3_createState()) {
    XXH3_64bits_reset(state_);
    if (!in_) throw PolicyError(path + ": cannot open the table");
    in_.seekg(0, std::ios::end);
    left_ = static_cast<std::uint64_t>(in_.tellg());
    in_.seekg(0);
  }
  ~Reader() { XXH3_freeState(state_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  void bytes(void* p, std::uint64_t n, const char* what) {
    if (n > left_) throw PolicyError(path_ + ": truncated table (" + what + " runs past the end of the file)");
    in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
    if (!in_) throw PolicyError(path_ + ": cannot read " + what);
    left_ -= n;
    XXH3_64bits_update(state_, p, n);
  }
  std::uint64_t u64(const char* what) {
    std::uint64_t v = 0;
    bytes(&v, sizeof v, what);
    return v;
  }
  template <class T>
  void array(std::vector<T>& v, std::uint64_t count, const char* what) {
    if (count > left_ / sizeof(T)) throw PolicyError(path_ + ": truncated table (" + what + ")");
    v.resize(count);
    bytes(v.data(), count * sizeof(T), what);
  }
  void check_sum() {
    const std::uint64_t expected = XXH3_64bits_digest(state_);
    std::uint64_t stored = 0;
    if (left_ != sizeof stored) throw PolicyError(path_ + ": the table's size does not match its header");
    in_.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (!in_ || stored != expected) {
      throw PolicyError(path_ + ": checksum mismatch: the table is corrupted");
    }
  }
  const std::string& path() const { return path_; }
  std::uint64_t left() const { return left_; }

 private:
  std::string path_;
  std::ifstream in_;
  XXH3_state_t* state_;
  std::uint64_t left_ = 0;
};

}  // namespace

Snap DecisionLabel::snap(std::int32_t index) const {
  switch (kind) {
    case Snap::Kind::ACTION: return Snap::action(ActionId(index));
    case Snap::Kind::START: return open ? Snap::start_open(DurativeId(index)) : Snap::start(DurativeId(index), duration);
    case Snap::Kind::END: return Snap::end(DurativeId(index));
  }
  return {};
}

std::string to_string(const DecisionLabel& label) {
  if (label.wait) return "wait";
  if (label.kind == Snap::Kind::ACTION) return label.name;
  if (label.kind == Snap::Kind::END) return "end " + label.name;
  if (label.open) return label.name + " [open]";
  std::ostringstream o;
  o.precision(17);
  o << label.name << " [" << label.duration << "]";
  return o.str();
}

void PolicyTable::set_entries(const std::vector<Fields>& keys, const std::vector<TableEntry>& entries) {
  KeyPacker wide(spec.field_count());
  for (const Fields& k : keys) wide.widen_for(k);
  std::vector<std::uint64_t> words(keys.size() * wide.words());
  for (std::size_t i = 0; i < keys.size(); ++i) wide.pack(keys[i], words.data() + i * wide.words());
  std::vector<double> cost;
  std::vector<std::uint32_t> decision;
  for (const TableEntry& e : entries) {
    cost.push_back(e.cost);
    decision.push_back(e.decision);
  }
  set_packed_entries(wide, words, cost, decision);
}

void PolicyTable::set_packed_entries(const KeyPacker& packer, const std::vector<std::uint64_t>& words,
                                     const std::vector<double>& cost, const std::vector<std::uint32_t>& decision) {
  const std::size_t n = cost.size(), from_w = packer.words();
  // The narrowest layout for the ranges held.
  Fields lo(packer.fields(), INT64_MAX), hi(packer.fields(), INT64_MIN), key;
  for (std::size_t i = 0; i < n; ++i) {
    packer.unpack(words.data() + i * from_w, key);
    for (std::size_t f = 0; f < key.size(); ++f) {
      lo[f] = std::min(lo[f], key[f]);
      hi[f] = std::max(hi[f], key[f]);
    }
  }
  if (n == 0) lo = hi = Fields(packer.fields(), 0);
  packer_ = KeyPacker::for_ranges(lo, hi);
  const std::size_t w = packer_.words();
  std::vector<std::uint64_t> repacked(n * w);
  for (std::size_t i = 0; i < n; ++i) {
    packer.unpack(words.data() + i * from_w, key);
    packer_.pack(key, repacked.data() + i * w);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0U);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return compare_words(repacked.data() + std::size_t{a} * w, repacked.data() + std::size_t{b} * w, w) < 0;
  });
  live_.clear(); cost_.clear(); decision_.clear(); dead_.clear();
  for (std::uint32_t i : order) {
    const std::uint64_t* k = repacked.data() + std::size_t{i} * w;
    if (decision[i] == kDecisionNone) {
      dead_.insert(dead_.end(), k, k + w);
    } else {
      live_.insert(live_.end(), k, k + w);
      cost_.push_back(cost[i]);
      decision_.push_back(decision[i]);
    }
  }
}

std::size_t PolicyTable::file_bytes() const {
  return 8 + 8 + header_json(*this).dump().size() + live_.size() * 8 + cost_.size() * 8 + decision_.size() * 4 +
         dead_.size() * 8 + 8;
}

void PolicyTable::write(const std::string& path) const {
  Writer out(path);
  out.bytes(kMagic, sizeof kMagic);
  const std::string header = header_json(*this).dump();
  out.u64(header.size());
  out.bytes(header.data(), header.size());
  out.bytes(live_.data(), live_.size() * sizeof(std::uint64_t));
  out.bytes(cost_.data(), cost_.size() * sizeof(double));
  out.bytes(decision_.data(), decision_.size() * sizeof(std::uint32_t));
  out.bytes(dead_.data(), dead_.size() * sizeof(std::uint64_t));
  out.finish(path);
}

PolicyTable PolicyTable::read(const std::string& path) {
  Reader in(path);
  char magic[sizeof kMagic];
  in.bytes(magic, sizeof magic, "the magic number");
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw PolicyError(path + ": not a universal-plan table");
  const std::uint64_t header_length = in.u64("the header length");
  if (header_length > in.left()) throw PolicyError(path + ": truncated table (the header runs past the end of the file)");
  std::string header(header_length, '\0');
  in.bytes(header.data(), header.size(), "the header");
  PolicyTable t;
  std::uint64_t live = 0, dead = 0;
  from_header_json(path, header, t, t.packer_, live, dead);
  const std::size_t w = t.packer_.words();
  if (w == 0 || live > UINT64_MAX / 8 / w || dead > UINT64_MAX / 8 / w) throw PolicyError(path + ": bad entry counts");
  in.array(t.live_, live * w, "the keys");
  in.array(t.cost_, live, "the costs to go");
  in.array(t.decision_, live, "the decisions");
  in.array(t.dead_, dead * w, "the dead keys");
  in.check_sum();
  for (std::uint32_t d : t.decision_) {
    if (d != kDecisionGoal && d >= t.labels.size()) throw PolicyError(path + ": a decision names no label");
  }
  return t;
}

void PolicyTable::check_task(const Task& task) const {
  if (task.domain_name != domain_name || task.problem_name != problem_name) {
    throw PolicyError("the table was built for domain '" + domain_name + "', problem '" + problem_name +
                      "', not domain '" + task.domain_name + "', problem '" + task.problem_name + "'");
  }
  if (task_digest(task) != digest) {
    throw PolicyError("the table was built for a different version of domain '" + domain_name + "', problem '" +
                      problem_name + "' (the grounded task's digest differs)");
  }
  check_spec_against(spec, task);
}

std::vector<std::uint64_t> PolicyTable::packed_key(const Fields& key) const {
  std::vector<std::uint64_t> words(packer_.words());
  packer_.pack(key, words.data());
  return words;
}

std::optional<TableEntry> PolicyTable::find(const Fields& key) const {
  if (key.size() != packer_.fields() || !packer_.fits(key)) return std::nullopt;
  const std::vector<std::uint64_t> k = packed_key(key);
  const std::size_t w = packer_.words();
  std::size_t i = lower_bound(live_, cost_.size(), w, k.data());
  if (i < cost_.size() && compare_words(live_.data() + i * w, k.data(), w) == 0) {
    return TableEntry{cost_[i], decision_[i]};
  }
  i = lower_bound(dead_, dead_count(), w, k.data());
  if (i < dead_count() && compare_words(dead_.data() + i * w, k.data(), w) == 0) {
    return TableEntry{std::numeric_limits<double>::infinity(), kDecisionNone};
  }
  return std::nullopt;
}

std::vector<Fields> PolicyTable::near_keys(const Fields& key, std::size_t first_free, std::size_t limit) const {
  std::vector<Fields> out;
  if (key.size() != packer_.fields()) return out;
  // The free fields come last, so the keys sharing the rest are contiguous
  // from the key with every free field at its least value.
  Fields from = key;
  for (std::size_t f = 0; f < first_free; ++f) {
    if (!packer_.field_fits(f, key[f])) return out;
  }
  for (std::size_t f = first_free; f < from.size(); ++f) from[f] = packer_.base()[f];
  const std::vector<std::uint64_t> k = packed_key(from);
  const std::size_t w = packer_.words();
  Fields found;
  for (const auto* section : {&live_, &dead_}) {
    const std::size_t n = section->size() / w;
    for (std::size_t i = lower_bound(*section, n, w, k.data()); i < n && out.size() < limit; ++i) {
      packer_.unpack(section->data() + i * w, found);
      if (!std::equal(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(first_free), key.begin())) break;
      out.push_back(found);
    }
  }
  return out;
}

}  // namespace pddl::core::policy
