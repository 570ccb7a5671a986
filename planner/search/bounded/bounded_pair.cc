#include "planner/search/bounded/bounded_pair.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <thread>

#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/bounded/bound_share.h"

namespace pddl::planner {

namespace {

// The finder's statistics with the prover's counts added.
void add_prover(SearchStatistics& total, const SearchStatistics& prover) {
  total.expanded_by_thread = {total.expanded, prover.expanded};
  add_counts(total, prover);
  total.peak_rss_kb = std::max(total.peak_rss_kb, prover.peak_rss_kb);  // the process's either way
  total.threads = 2;
}

// What the two found together: the prover's plan when it popped a goal
// (optimal), else the finder's best with the larger of the two bounds.
SearchResult merged(SearchResult found, const SearchResult& proof, const BoundShare& share, bool sound) {
  const SearchStatistics finder = found.stats;
  if (proof.status == SearchStatus::SOLVED) {
    SearchResult r = proof;
    r.stats = finder;
    r.stats.plans_found += 1;
    r.optimal = sound;
    r.lower_bound = sound ? r.cost : std::numeric_limits<double>::quiet_NaN();
    found = r;
  } else if (found.status == SearchStatus::SOLVED) {
    double lower = std::isnan(found.lower_bound) ? 0.0 : found.lower_bound;
    lower = std::max(lower, share.proven.load());
    if (share.incumbent_optimal.load() && found.cost <= share.incumbent.load() + 1e-9) lower = found.cost;
    lower = std::min(lower, found.cost);
    found.optimal = sound && found.cost <= lower + 1e-9;
    found.lower_bound = sound ? lower : std::numeric_limits<double>::quiet_NaN();
  } else if (found.status != SearchStatus::INITIAL_STATE_INVALID && !is_stop(found.status) &&
             is_stop(proof.status)) {
    found.status = proof.status;  // the finder stopped because the prover did
  }
  add_prover(found.stats, proof.stats);
  found.stats.search_seconds = std::max(finder.search_seconds, proof.stats.search_seconds);
  return found;
}

}  // namespace

SearchResult bounded_pair_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                                 Heuristic& heuristic, const SearchOptions& options) {
  BoundShare share;
  SearchOptions find = options;
  find.share = &share;
  find.threads = 1;
  SearchOptions prove = find;
  prove.mode = SearchMode::OPTIMAL;
  prove.bound = -1.0;
  prove.progress = nullptr;  // the finder reports, with the prover's bound in its lines
  if (options.progress) {
    options.progress("[bound] two threads: weighted A* looks for plans, A* below the best of them proves the bound");
  }
  SearchResult proof;
  std::exception_ptr error;
  std::thread prover([&] {
    try {
      core::Simulator own_sim(task, sim.options());
      std::unique_ptr<Heuristic> own = options.make_heuristic();
      BestFirstSearch astar(task, own_sim, facts, *own, prove);
      proof = astar.run();
    } catch (...) {
      error = std::current_exception();
    }
    share.over.store(true);  // whatever ended it ends the finder too
  });
  SearchResult found;
  try {
    found = bounded_search(task, sim, facts, heuristic, find);
  } catch (...) {
    share.over.store(true);
    prover.join();
    throw;
  }
  const bool finder_ended_it = !share.over.exchange(true);
  prover.join();
  if (error) std::rethrow_exception(error);
  if (options.progress) {
    std::ostringstream line;
    line.precision(8);
    line << "[bound] the prover's A* ";
    if (proof.status == SearchStatus::SOLVED) {
      line << "found the optimum";
    } else if (share.incumbent_optimal.load()) {
      line << "reached the best plan's cost: it is optimal";
    } else if (is_stop(proof.status)) {
      line << "stopped (" << to_string(proof.status) << ")";
    } else if (finder_ended_it) {
      line << "stopped when the finder ended";
    } else {
      line << "found no plan within the horizon";
    }
    line << ", after " << proof.stats.expanded << " expansions and " << proof.stats.search_seconds
         << " s; its bound " << share.proven.load();
    options.progress(line.str());
  }
  return merged(std::move(found), proof, share, heuristic.admissible() && options.precision == 0.0);
}

}  // namespace pddl::planner
