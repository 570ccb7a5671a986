// Anytime search, the planner's default: a plan soon, then better ones, then
// the proof that the last one is optimal.
//
// A* runs first. If it has not finished after a short while (a tenth of the
// time limit, at most `greedy_after` seconds), greedy best-first search with
// the same heuristic takes over until it finds a plan (or has used half of
// what is left); its plan is printed as the first improvement, and A* goes
// on with that cost as an upper bound: states that cannot beat it are not
// kept, and once the least f open reaches it nothing cheaper exists. A*
// finding a goal finds the optimum. When the limits end A* first, the
// result is the best plan found, with the proven lower bound beside it.
#pragma once

#include <optional>

#include "planner/search/search.h"

namespace pddl::planner {

// The first-plan rescue, shared with the searches that run it beside their
// own (hda.h [HdaFirstPlan]).
// When the greedy search takes over: a tenth of the time limit, at most
// greedy_after seconds.
double switch_time(const SearchOptions& o);
// The greedy first-plan search's time: at most half of what is left, and at
// most kGreedyShare (10) times the wait before it: where greedy search
// wanders (the lander: no plan in 26 s, where A* proves the optimum in
// 1.5 s), the main search must get the time back.
double greedy_budget(const SearchOptions& o, double elapsed);
// Greedy best-first search for a first plan, within `seconds`; with a
// BoundShare it stops when the pair does (bounded_pair.h).
std::optional<SearchResult> first_plan(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                                       Heuristic& heuristic, const SearchOptions& options, double seconds);

// --bound (best_first.h) with the same first-plan rescue: when the
// weighted search has no plan after the same short while, greedy
// best-first search looks for one, and its cost becomes the bounded
// search's incumbent (a long journey's first plan can take weighted A*
// minutes: the 50 m rover's, more than nine).
SearchResult bounded_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                            Heuristic& heuristic, const SearchOptions& options);

SearchResult anytime_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                            Heuristic& heuristic, const SearchOptions& options);

}  // namespace pddl::planner
