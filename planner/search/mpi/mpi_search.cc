#include "planner/search/mpi/mpi_search.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/search/mpi/mpi_worker.h"

namespace pddl::planner::mpi {

namespace {

// What every rank says before a search and at its run's end: whether its
// run has ended, and with which exit code.
struct RunsEnded {
  bool any = false;
  bool all = false;
  int code = 0;  // the largest exit code of an ended run
  int rank = -1;  // one rank whose run ended
};

RunsEnded exchange(bool ended, int code) {
  int v[4] = {ended ? 1 : 0, ended ? -1 : 0, ended ? code : -1, ended ? world_rank() : -1};
  MPI_Allreduce(MPI_IN_PLACE, v, 4, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return {v[0] == 1, v[1] == -1, v[2], v[3]};
}

// The exit codes of docs/exit-codes.md that a limit gives (5, 6, 8).
SearchStatus status_of_exit(const RunsEnded& e) {
  switch (e.code) {
    case 5: return SearchStatus::TIME_LIMIT;
    case 6: return SearchStatus::MEMORY_LIMIT;
    case 8: return SearchStatus::INTERRUPTED;
    default:
      throw std::runtime_error("the run on MPI rank " + std::to_string(e.rank) + " ended with exit code " +
                               std::to_string(e.code) +
                               " before this search (does every rank see the same binary and input files?)");
  }
}

SearchStatus status_of(Ending e) {
  switch (e) {
    case Ending::TIME_LIMIT: return SearchStatus::TIME_LIMIT;
    case Ending::MEMORY_LIMIT: return SearchStatus::MEMORY_LIMIT;
    case Ending::INTERRUPTED: return SearchStatus::INTERRUPTED;
    default: return SearchStatus::UNSOLVABLE;
  }
}

// The ranks' statistics summed (peak memory: the largest rank's), with the
// expansions of each rank; prune reasons are this rank's own.
SearchStatistics summed(MPI_Comm comm, const SearchStatistics& mine) {
  SearchStatistics total = mine;
  std::int64_t counts[8] = {mine.expanded, mine.generated, mine.evaluated, mine.dominated, mine.dead_ends,
                            mine.reopened_stale, static_cast<std::int64_t>(mine.stored_states),
                            static_cast<std::int64_t>(mine.registry_bytes)};
  MPI_Allreduce(MPI_IN_PLACE, counts, 8, MPI_INT64_T, MPI_SUM, comm);
  total.expanded = counts[0];
  total.generated = counts[1];
  total.evaluated = counts[2];
  total.dominated = counts[3];
  total.dead_ends = counts[4];
  total.reopened_stale = counts[5];
  total.stored_states = static_cast<std::size_t>(counts[6]);
  total.registry_bytes = static_cast<std::size_t>(counts[7]);
  MPI_Allreduce(MPI_IN_PLACE, &total.omission_probability, 1, MPI_DOUBLE, MPI_SUM, comm);
  std::uint64_t peak = mine.peak_rss_kb;
  MPI_Allreduce(MPI_IN_PLACE, &peak, 1, MPI_UINT64_T, MPI_MAX, comm);
  total.peak_rss_kb = static_cast<std::size_t>(peak);
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  total.ranks = ranks;
  total.expanded_by_rank.assign(static_cast<std::size_t>(ranks), 0);
  MPI_Allgather(&mine.expanded, 1, MPI_INT64_T, total.expanded_by_rank.data(), 1, MPI_INT64_T, comm);
  return total;
}

// Bytes that rank `root` holds, to every rank.
void broadcast(MPI_Comm comm, int root, std::vector<char>& bytes) {
  std::uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, root, comm);
  bytes.resize(size);
  MPI_Bcast(bytes.data(), static_cast<int>(size), MPI_BYTE, root, comm);
}

// The plan to the best goal of all ranks, on every rank: the goal's state
// from its rank, then each record of the path from the rank that holds it
// (each record names its parent's rank). False when no rank found a goal.
bool read_plan(MPI_Comm comm, const core::Task& task, core::Simulator& sim, const MpiWorker& w, SearchResult& r) {
  int me = 0;
  MPI_Comm_rank(comm, &me);
  struct {
    double g;
    int rank;
  } best{w.goal_cost(), me};
  MPI_Allreduce(MPI_IN_PLACE, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm);
  if (std::isinf(best.g)) return false;
  WireWriter out;
  if (me == best.rank) put_state(out, w.goal_state());
  broadcast(comm, best.rank, out.bytes());
  core::State goal;
  WireReader in(out.bytes().data(), out.bytes().size());
  get_state(in, goal);
  struct Link {
    NodeInfo node;
    std::int32_t parent_rank;
  };
  std::vector<NodeInfo> path;
  int owner = best.rank;
  std::int32_t id = w.goal_id();
  MPI_Bcast(&id, 1, MPI_INT32_T, owner, comm);
  while (id >= 0) {
    Link link{};
    if (me == owner) link = Link{w.record(id), w.parent_worker(id)};
    MPI_Bcast(&link, sizeof(Link), MPI_BYTE, owner, comm);
    path.push_back(link.node);
    owner = link.parent_rank;
    id = link.node.parent;
  }
  std::reverse(path.begin(), path.end());
  const double metric = task.metric ? sim.metric_value(goal) : goal.time;
  plan_from_path(path, goal, metric, r);
  return true;
}

}  // namespace

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int finish_run(int exit_code) {
  while (!exchange(true, exit_code).all) {
  }
  MPI_Bcast(&exit_code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return exit_code;
}

SearchResult mpi_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                        const SearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SearchResult r;
  if (const RunsEnded e = exchange(false, 0); e.any) {
    r.status = status_of_exit(e);  // a limit stopped another rank's run: this one stops too
    return r;
  }
  MPI_Comm comm;  // a round of its own: no message of one round meets another
  MPI_Comm_dup(MPI_COMM_WORLD, &comm);
  MpiWorker worker(comm, task, sim, facts, heuristic, options);
  std::exception_ptr error;
  Ending ending = Ending::OVER;
  try {
    ending = worker.search_until_done();
  } catch (...) {
    error = std::current_exception();
    ending = worker.wait_for_done(Ending::ERROR);
  }
  worker.drain();
  const SearchResult mine = worker.result();
  r.stats = summed(comm, mine.stats);
  const bool solved = ending == Ending::OVER && mine.status != SearchStatus::INITIAL_STATE_INVALID &&
                      read_plan(comm, task, sim, worker, r);
  MPI_Comm_free(&comm);
  if (error) std::rethrow_exception(error);
  if (ending == Ending::ERROR) throw std::runtime_error("the MPI search stopped: another rank failed (see its message)");
  r.stats.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (mine.status == SearchStatus::INITIAL_STATE_INVALID) {
    r.status = mine.status;
    r.initial_violation = mine.initial_violation;
    return r;
  }
  r.status = solved ? SearchStatus::SOLVED : status_of(ending);
  if (solved) {
    r.optimal = heuristic.admissible() && options.precision == 0.0;
    r.stats.last_f = r.cost;
  }
  return r;
}

}  // namespace pddl::planner::mpi
