#include "planner/search/search.h"

#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/bounded/bounded_pair.h"
#include "planner/search/hda.h"

namespace pddl::planner {

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::SOLVED: return "solved";
    case SearchStatus::UNSOLVABLE: return "unsolvable";
    case SearchStatus::TIME_LIMIT: return "time limit";
    case SearchStatus::MEMORY_LIMIT: return "memory limit";
    case SearchStatus::INITIAL_STATE_INVALID: return "initial state invalid";
    case SearchStatus::INTERRUPTED: return "interrupted";
  }
  return "?";
}

bool is_stop(SearchStatus s) {
  return s == SearchStatus::TIME_LIMIT || s == SearchStatus::MEMORY_LIMIT || s == SearchStatus::INTERRUPTED;
}

void add_work(SearchStatistics& total, const SearchStatistics& more) {
  total.expanded += more.expanded;
  total.generated += more.generated;
  total.evaluated += more.evaluated;
  total.dominated += more.dominated;
  total.dead_ends += more.dead_ends;
  total.reopened_stale += more.reopened_stale;
}

void add_counts(SearchStatistics& total, const SearchStatistics& more) {
  add_work(total, more);
  total.stored_states += more.stored_states;
  total.registry_bytes += more.registry_bytes;
  total.omission_probability += more.omission_probability;
}

SearchResult search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                    const SearchOptions& options) {
  // --bound: one bounded search, which is anytime by itself (best_first.h);
  // with --threads, its plan finder and its prover on two threads.
  const bool bounded = options.bound >= 0.0 && options.mode != SearchMode::SATISFICING;
  // --threads: HDA*, which needs a heuristic for each thread and
  // non-negative increments (hda.h); else serial.
  // planner-mpi: the same on MPI ranks (search/mpi/mpi_search.h); every
  // rank decides alike, so where it does not apply each runs the serial search.
  if (options.distributed && options.mode != SearchMode::SATISFICING && !bounded && facts.metric_nonnegative) {
    return options.distributed(task, sim, facts, heuristic, options);
  }
  if (options.threads > 1 && options.mode != SearchMode::SATISFICING && !bounded && options.make_heuristic &&
      facts.metric_nonnegative) {
    return hda_search(task, sim, facts, heuristic, options);
  }
  if (bounded && options.threads > 1 && options.make_heuristic && facts.metric_nonnegative) {
    return bounded_pair_search(task, sim, facts, heuristic, options);
  }
  if (bounded) return bounded_search(task, sim, facts, heuristic, options);
  if (options.mode == SearchMode::ANYTIME) return anytime_search(task, sim, facts, heuristic, options);
  BestFirstSearch engine(task, sim, facts, heuristic, options);
  return engine.run();
}

}  // namespace pddl::planner
