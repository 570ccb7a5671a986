// `--bound W --threads 2`: the bounded search (best_first.h) on two threads,
// one for each of its jobs. The finder is the serial bounded search
// (anytime.h, bounded_search) with weighted A* taking every one of its own
// expansions; the prover is A* on the second thread, with its own
// simulator, heuristic and store, keeping no state at or above the
// finder's cheapest plan (BoundShare::incumbent). The prover's least f
// open is a lower bound L on the optimum, which the finder reads at every
// step for its gap and its stopping test (C <= (1 + W) L with --optimal).
// The search ends when either ends it: the prover popping a goal (that plan
// is optimal) or reaching the incumbent (the incumbent is optimal), the
// finder meeting the bound, or a limit. The serial search gives the second
// heap half of the expansions at first; here it has a core of its own.
#pragma once

#include "planner/search/search.h"

namespace pddl::planner {

// Needs options.make_heuristic; the metric's increments proven non-negative.
SearchResult bounded_pair_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                                 Heuristic& heuristic, const SearchOptions& options);

}  // namespace pddl::planner
