// The open list of the hash-distributed A* workers (threads: hda_worker.h;
// MPI ranks: mpi/mpi_worker.h): least f first, then least h (deeper), then
// first in, so that ties are broken the same way on every worker.
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

namespace pddl::planner {

struct AStarEntry {
  double f;
  double h;
  std::uint64_t seq;
  std::int32_t id;
};

struct AStarOrder {
  // std::priority_queue pops the largest: "a < b" means a is popped later.
  bool operator()(const AStarEntry& a, const AStarEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.seq > b.seq;
  }
};

using AStarOpen = std::priority_queue<AStarEntry, std::vector<AStarEntry>, AStarOrder>;

}  // namespace pddl::planner
