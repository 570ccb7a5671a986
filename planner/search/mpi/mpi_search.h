// Hash-distributed A* across processes (MPI): the partitioning of HDA* on
// threads (hda.h), with one search thread on each MPI rank (mpi_worker.h).
// Only `planner-mpi` (planner/mpi_main.cc) links it, and only when CMake
// finds MPI; the planner itself knows it as SearchOptions::distributed.
//
// Every rank runs the whole planner run alike (load, analysis, each search
// round, the plan check), so that the rounds (the search again with VAL
// happenings, --refine) stay in step without being told; only rank 0
// writes. The search is the one place where they meet: mpi_search() is
// entered by every rank, and returns the same result on every rank: the
// status, the plan read back across the ranks (the goal's rank and record,
// then each parent's record broadcast by the rank that holds it), the
// statistics summed over them with the expansions of each rank.
//
// A run that ends early on one rank (a limit, an error) must not leave the
// others waiting: before each search every rank says whether its run has
// ended (run_ended_elsewhere), and a rank whose run has ended keeps
// answering that question until every rank's has (finish_run).
#pragma once

#include <cstdint>

#include "planner/search/search.h"

namespace pddl::planner::mpi {

// How a distributed search ended for all (the DONE message's payload).
enum class Ending : std::int32_t { OVER = 0, TIME_LIMIT, MEMORY_LIMIT, INTERRUPTED, ERROR };

// SearchOptions::distributed for planner-mpi: MPI must be initialised.
SearchResult mpi_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                        const SearchOptions& options);

// This rank's run has ended with `exit_code`: answers the other ranks until
// every run has ended; returns rank 0's exit code (the job's).
int finish_run(int exit_code);

int world_rank();
int world_size();

}  // namespace pddl::planner::mpi
