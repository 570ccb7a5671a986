// Hash-distributed A* (Kishimoto, Fukunaga and Botea, 2009) on threads:
// SearchOptions::threads workers (hda_worker.h), each owning the states
// whose key hash falls to it, so that duplicate detection and dominance stay
// exact (equal keys have one owner) and each thread's store is its own.
// A goal popped sets the shared incumbent; the search ends when no thread
// has a message to take in or a state open with f below the incumbent's
// cost. With an admissible heuristic that incumbent is optimal, as A*'s:
// some state on an optimal path is always open or on its way, with f at
// most the optimum. The plan is read back across threads: each record
// keeps its parent's thread beside its parent's id.
//
// In the default (anytime) mode a greedy first plan is looked for beside
// the workers and becomes their incumbent (hda_first_plan.h); a limit then
// returns the cheapest plan known with a lower bound read off the stopped
// workers. The statistics are summed over the threads. It needs
// non-negative metric increments (no branch and bound): search() checks
// the task's facts.
#pragma once

#include "planner/search/search.h"

namespace pddl::planner {

// `sim` and `heuristic` are the first thread's; the others get a simulator
// with the same options and a heuristic from options.make_heuristic.
SearchResult hda_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                        const SearchOptions& options);

}  // namespace pddl::planner
