#include "planner/search/state_registry.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace pddl::planner {

namespace {

std::uint64_t canonical_bits(double v) {
  if (v == 0.0) v = 0.0;  // -0.0 and 0.0 are one value
  if (std::isnan(v)) return 0x7ff8000000000000ULL;
  return std::bit_cast<std::uint64_t>(v);
}

double from_bits(std::uint64_t w) { return std::bit_cast<double>(w); }

}  // namespace

StateRegistry::StateRegistry(const core::Task& task, const VariableRoles& roles, double precision,
                             const std::vector<double>& shift_rate, bool compact)
    : task_(task), precision_(precision), compact_(compact), shift_rate_(shift_rate) {
  tail_first_ = shift_rate_.empty() && !compact_ ? 0 : 1;
  std::size_t n = task.numvar_names.size();
  tail_slot_.assign(n, -1);
  key_slot_.assign(n, -1);
  for (std::size_t x = 0; x < n; ++x) {
    auto xi = static_cast<std::int32_t>(x);
    bool in_key = roles.role[x] == VarRole::KEY;
    if (in_key) {
      key_slot_[x] = static_cast<std::int32_t>(key_vars_.size());
      key_vars_.push_back(xi);
    }
    bool shifted = !shift_rate_.empty() && shift_rate_[x] != 0.0;
    if (!in_key || precision_ > 0.0 || shifted) {
      tail_slot_[x] = static_cast<std::int32_t>(tail_vars_.size());
      tail_vars_.push_back(xi);
    }
  }
  atom_words_ = (task.atom_names.size() + 63) / 64;
  slots_.assign(1024, -1);
  for (const core::DurativeAction& d : task.durative_actions) {
    bool reads = false;
    auto expr = [&](const core::NumExpr& e) {
      for (const core::Instr& in : e.code) reads = reads || in.op == core::Op::DURATION;
    };
    auto cond = [&](const core::Condition& c, auto&& self) -> void {
      if (c.kind == core::Condition::Kind::COMPARE) {
        expr(c.comparison.lhs);
        expr(c.comparison.rhs);
      }
      for (const core::Condition& k : c.kids) self(k, self);
    };
    cond(d.at_end, cond);
    for (const core::EffectSet& e : d.end_effects) {
      cond(e.condition, cond);
      for (const core::NumericEffect& n : e.numeric) expr(n.value);
    }
    end_reads_duration_.push_back(reads);
  }
}

// An open instance with no longest duration, past its least one, whose end
// does not read ?duration: when it started changes nothing to come, so the
// key leaves its start out (the tail keeps it, for an exact state).
bool StateRegistry::aged(const core::RunningAction& r, double now) const {
  if (!r.open || !std::isinf(r.duration) || end_reads_duration_[r.action.index()]) return false;
  const double elapsed = now - r.start;
  return r.min_open ? elapsed > r.min_duration : elapsed >= r.min_duration;
}

void StateRegistry::pack(const core::State& s) {
  scratch_.clear();
  const bool shift = !shift_rate_.empty();
  scratch_.push_back(shift ? 0 : canonical_bits(s.time));
  scratch_.push_back(static_cast<std::uint64_t>(s.next_timed_effect) |
                     (static_cast<std::uint64_t>(s.running.size()) << 32));
  scratch_.push_back(s.fired_now.size() | (std::uint64_t{s.snapped_now.size()} << 20) |
                     (std::uint64_t{s.fired_before_snaps} << 40));
  std::size_t base = scratch_.size();
  scratch_.resize(base + atom_words_, 0);
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    if (s.atoms[i]) scratch_[base + i / 64] |= std::uint64_t{1} << (i % 64);
  }
  aged_starts_.clear();
  for (const core::RunningAction& r : s.running) {
    const bool old = aged(r, s.time);
    scratch_.push_back(static_cast<std::uint64_t>(static_cast<std::uint32_t>(r.action.value())) |
                       (std::uint64_t{r.open} << 32) | (std::uint64_t{r.min_open} << 33) |
                       (std::uint64_t{r.max_open} << 34) | (std::uint64_t{old} << 35));
    if (old) {
      aged_starts_.push_back(r.start);
    } else if (shift) {
      // [ShiftedStarts] the key holds how long the instance has run; the
      // tail keeps its start, so the state unpacks exactly.
      scratch_.push_back(canonical_bits(s.time - r.start));
      aged_starts_.push_back(r.start);
    } else {
      scratch_.push_back(canonical_bits(r.start));
    }
    scratch_.push_back(canonical_bits(r.duration));
    if (r.open) scratch_.push_back(canonical_bits(r.min_duration));
  }
  for (core::EventId e : s.fired_now) scratch_.push_back(static_cast<std::uint64_t>(e.value()));
  // [ValHappenings] only: what this instant's happening holds so far.
  for (std::uint32_t c : s.snapped_now) scratch_.push_back(c);
  for (std::int32_t x : key_vars_) {
    double v = s.values[static_cast<std::size_t>(x)];
    if (shift && shift_rate_[static_cast<std::size_t>(x)] != 0.0) v -= shift_rate_[static_cast<std::size_t>(x)] * s.time;
    if (precision_ > 0.0 && std::isfinite(v)) {
      scratch_.push_back(static_cast<std::uint64_t>(std::llround(v / precision_)));
    } else {
      scratch_.push_back(canonical_bits(v));
    }
  }
  scratch_key_words_ = static_cast<std::uint32_t>(scratch_.size());
  if (tail_first_) scratch_.push_back(canonical_bits(s.time));
  for (std::int32_t x : tail_vars_) {
    scratch_.push_back(canonical_bits(s.values[static_cast<std::size_t>(x)]));
  }
  for (double start : aged_starts_) scratch_.push_back(canonical_bits(start));
  scratch_hash_ = XXH3_64bits(scratch_.data(), scratch_key_words_ * sizeof(std::uint64_t));
}

bool StateRegistry::key_equal(const Record& r, std::span<const std::uint64_t> key) const {
  if (compact_) return true;  // the signatures (hashes) matched: taken as equal
  return r.key_words == key.size() &&
         std::memcmp(pool_.data() + r.offset, key.data(), key.size_bytes()) == 0;
}

std::size_t StateRegistry::slot_of(std::uint64_t hash, std::span<const std::uint64_t> key) const {
  std::size_t mask = slots_.size() - 1;
  std::size_t i = hash & mask;
  while (true) {
    std::int32_t id = slots_[i];
    if (id < 0) return i;
    const Record& r = records_[static_cast<std::size_t>(id)];
    if (r.hash == hash && key_equal(r, key)) return i;
    i = (i + 1) & mask;
  }
}

StateId StateRegistry::find_packed() const {
  std::span<const std::uint64_t> key(scratch_.data(), scratch_key_words_);
  return StateId(slots_[slot_of(scratch_hash_, key)]);
}

void StateRegistry::grow() {
  std::vector<std::int32_t> old;
  old.swap(slots_);
  slots_.assign(old.size() * 2, -1);
  std::size_t mask = slots_.size() - 1;
  for (std::int32_t id : old) {
    if (id < 0) continue;
    std::size_t i = records_[static_cast<std::size_t>(id)].hash & mask;
    while (slots_[i] >= 0) i = (i + 1) & mask;
    slots_[i] = id;
  }
}

StateId StateRegistry::insert_packed() {
  // Keep the table at most half full so probes stay short.
  if ((records_.size() + 1) * 2 > slots_.size()) grow();
  std::span<const std::uint64_t> key(scratch_.data(), scratch_key_words_);
  std::size_t slot = slot_of(scratch_hash_, key);
  Record r;
  r.offset = pool_.size();
  r.hash = scratch_hash_;
  r.key_words = scratch_key_words_;
  r.total_words = static_cast<std::uint32_t>(scratch_.size());
  r.next_same_key = slots_[slot];  // the new record heads the chain
  if (compact_) {
    r.key_words = 1;
    r.total_words = static_cast<std::uint32_t>(1 + scratch_.size() - scratch_key_words_);
    pool_.push_back(scratch_hash_);
    pool_.insert(pool_.end(), scratch_.begin() + scratch_key_words_, scratch_.end());
  } else {
    pool_.insert(pool_.end(), scratch_.begin(), scratch_.end());
  }
  auto id = static_cast<std::int32_t>(records_.size());
  records_.push_back(r);
  slots_[slot] = id;
  return StateId(id);
}

void StateRegistry::unpack(StateId id, core::State& out) const {
  const Record& r = records_[id.index()];
  unpack_from(pool_.data() + r.offset, r.key_words, out);
}

void StateRegistry::unpack_words(const std::vector<std::uint64_t>& w, std::uint32_t key_words,
                                 core::State& out) const {
  unpack_from(w.data(), key_words, out);
}

double StateRegistry::omission_probability() const {
  if (!compact_) return 0.0;
  const double n = static_cast<double>(records_.size());
  return std::min(1.0, n * (n - 1.0) / std::ldexp(1.0, 65));
}

void StateRegistry::unpack_from(const std::uint64_t* w, std::size_t key_words, core::State& out) const {
  out.time = from_bits(w[tail_first_ ? key_words : 0]);
  out.next_timed_effect = static_cast<std::uint32_t>(w[1] & 0xffffffffULL);
  std::size_t nrunning = w[1] >> 32;
  std::size_t nfired = w[2] & 0xfffffULL;
  const std::size_t nsnapped = (w[2] >> 20) & 0xfffffULL;
  out.fired_before_snaps = static_cast<std::uint32_t>(w[2] >> 40);
  std::size_t pos = 3;
  std::size_t natoms = task_.atom_names.size();
  out.atoms.resize(natoms);
  for (std::size_t i = 0; i < natoms; ++i) out.atoms[i] = (w[pos + i / 64] >> (i % 64)) & 1U;
  pos += atom_words_;
  out.running.resize(nrunning);
  // Aged starts (aged()) sit after the tail fluents, in order.
  std::size_t aged_at = key_words + tail_first_ + tail_vars_.size();
  for (std::size_t k = 0; k < nrunning; ++k) {
    core::RunningAction& r = out.running[k];
    r.action = core::DurativeId(static_cast<std::int32_t>(w[pos] & 0xffffffffULL));
    r.open = (w[pos] >> 32) & 1U;
    r.min_open = (w[pos] >> 33) & 1U;
    r.max_open = (w[pos] >> 34) & 1U;
    const bool old = (w[pos] >> 35) & 1U;
    ++pos;
    if (old) {
      r.start = from_bits(w[aged_at++]);
    } else if (!shift_rate_.empty()) {
      ++pos;  // [ShiftedStarts] the time run, in the key; the start is in the tail
      r.start = from_bits(w[aged_at++]);
    } else {
      r.start = from_bits(w[pos++]);
    }
    r.duration = from_bits(w[pos++]);
    r.min_duration = r.open ? from_bits(w[pos++]) : 0.0;
  }
  out.fired_now.resize(nfired);
  for (std::size_t k = 0; k < nfired; ++k) {
    out.fired_now[k] = core::EventId(static_cast<std::int32_t>(w[pos++]));
  }
  out.snapped_now.resize(nsnapped);
  for (std::size_t k = 0; k < nsnapped; ++k) out.snapped_now[k] = static_cast<std::uint32_t>(w[pos++]);
  out.values.resize(task_.numvar_names.size());
  std::size_t key_base = pos;
  std::size_t tail_base = key_words + tail_first_;
  for (std::size_t x = 0; x < out.values.size(); ++x) {
    if (tail_slot_[x] >= 0) {
      out.values[x] = from_bits(w[tail_base + static_cast<std::size_t>(tail_slot_[x])]);
    } else {
      out.values[x] = from_bits(w[key_base + static_cast<std::size_t>(key_slot_[x])]);
    }
  }
}

double StateRegistry::value(StateId id, core::NumVarId var) const {
  const Record& r = records_[id.index()];
  const std::uint64_t* w = pool_.data() + r.offset;
  std::int32_t t = tail_slot_[var.index()];
  if (t >= 0) return from_bits(w[r.key_words + tail_first_ + static_cast<std::size_t>(t)]);
  // Exact KEY fluents sit at the end of the key.
  std::size_t key_base = r.key_words - key_vars_.size();
  return from_bits(w[key_base + static_cast<std::size_t>(key_slot_[var.index()])]);
}

std::size_t StateRegistry::pending_growth_bytes() const {
  auto near_full = [](std::size_t size, std::size_t cap, std::size_t elem) -> std::size_t {
    return size * 10 >= cap * 9 ? cap * elem : 0;  // over 90% full: doubling soon
  };
  std::size_t slots = (records_.size() + 1) * 2 > slots_.size() * 9 / 10 ? slots_.size() * sizeof(std::int32_t) : 0;
  return near_full(pool_.size(), pool_.capacity(), sizeof(std::uint64_t)) +
         near_full(records_.size(), records_.capacity(), sizeof(Record)) + slots;
}

std::size_t StateRegistry::memory_bytes() const {
  return pool_.capacity() * sizeof(std::uint64_t) + records_.capacity() * sizeof(Record) +
         slots_.capacity() * sizeof(std::int32_t);
}

}  // namespace pddl::planner
