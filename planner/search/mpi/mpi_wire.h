// The bytes that go between the ranks of the MPI search (mpi_search.h): a
// batch of successors on their way to their owner (core::State with its
// Parent, as HdaMessage holds them), and one record of the plan's path
// (NodeInfo with the rank of its parent). Every rank runs the same binary
// (README: a cluster), so plain values go as their bytes; vectors as a
// length and their elements.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/task/state.h"
#include "planner/search/hda_worker.h"
#include "planner/search/search_space.h"

namespace pddl::planner::mpi {

class WireWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::uint32_t>(v.size()));
    for (const T& x : v) put(x);
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class WireReader {
 public:
  WireReader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (static_cast<std::size_t>(end_ - p_) < sizeof(T)) throw std::runtime_error("MPI search: a message too short");
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    v.resize(get<std::uint32_t>());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = get<T>();
  }
  bool done() const { return p_ == end_; }

 private:
  const char* p_;
  const char* end_;
};

void put_state(WireWriter& w, const core::State& s);
void get_state(WireReader& r, core::State& s);
// A successor: its state and how it was reached (Parent::parent_thread is
// the rank that holds the parent's record).
void put_message(WireWriter& w, const HdaMessage& m);
void get_message(WireReader& r, HdaMessage& m);

}  // namespace pddl::planner::mpi
