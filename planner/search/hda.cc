#include "planner/search/hda.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <thread>

#include "planner/search/hda_worker.h"

namespace pddl::planner {

namespace {

// The threads' statistics, summed (the process-wide ones taken once).
SearchStatistics summed(const std::vector<SearchResult>& results) {
  SearchStatistics total = results.front().stats;
  std::map<std::string, std::int64_t> reasons;
  for (std::size_t t = 0; t < results.size(); ++t) {
    const SearchStatistics& s = results[t].stats;
    for (const auto& [count, why] : s.prune_reasons) reasons[why] += count;
    total.expanded_by_thread.push_back(s.expanded);
    if (t > 0) add_counts(total, s);
  }
  total.prune_reasons.clear();
  for (const auto& [why, count] : reasons) total.prune_reasons.emplace_back(count, why);
  std::sort(total.prune_reasons.rbegin(), total.prune_reasons.rend());
  total.threads = static_cast<int>(results.size());
  return total;
}

// The plan to the shared incumbent, across the threads that own its states.
void read_plan(const core::Task& task, core::Simulator& sim, const HdaShared& shared,
               const std::vector<std::unique_ptr<HdaWorker>>& workers, SearchResult& r) {
  std::vector<NodeInfo> path;
  std::int32_t t = shared.goal_thread;
  for (std::int32_t id = shared.goal_id; id >= 0;) {
    const NodeInfo& node = workers[static_cast<std::size_t>(t)]->record(id);
    path.push_back(node);
    t = workers[static_cast<std::size_t>(t)]->parent_worker(id);
    id = node.parent;
  }
  std::reverse(path.begin(), path.end());
  const double metric = task.metric ? sim.metric_value(shared.goal_state) : shared.goal_state.time;
  plan_from_path(path, shared.goal_state, metric, r);
}

}  // namespace

SearchResult hda_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                        const SearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = options.threads;
  HdaShared shared(n);
  std::vector<SearchOptions> opts(static_cast<std::size_t>(n), options);
  std::vector<std::unique_ptr<core::Simulator>> sims(static_cast<std::size_t>(n));
  std::vector<std::unique_ptr<Heuristic>> heuristics(static_cast<std::size_t>(n));
  std::vector<std::unique_ptr<HdaWorker>> workers(static_cast<std::size_t>(n));
  std::vector<SearchResult> results(static_cast<std::size_t>(n));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  // Each thread sets up its own simulator and heuristic (the first has
  // them already), so that the first can search while the others do.
  auto work = [&](int t) {
    const auto i = static_cast<std::size_t>(t);
    try {
      core::Simulator* s = &sim;
      Heuristic* h = &heuristic;
      if (t > 0) {
        opts[i].progress = nullptr;  // the first thread reports
        s = (sims[i] = std::make_unique<core::Simulator>(task, sim.options())).get();
        h = (heuristics[i] = options.make_heuristic()).get();
      }
      workers[i] = std::make_unique<HdaWorker>(shared, t, task, *s, facts, *h, opts[i]);
      results[i] = workers[i]->run();
    } catch (...) {
      errors[i] = std::current_exception();
      shared.abort.store(true);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(work, t);
  work(0);
  for (std::thread& th : threads) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  SearchResult r;
  r.stats = summed(results);
  r.stats.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = SearchStatus::UNSOLVABLE;
  for (const SearchResult& w : results) {
    if (w.status == SearchStatus::INITIAL_STATE_INVALID) return w;
    if (is_stop(w.status)) r.status = w.status;
  }
  if (is_stop(r.status) || shared.goal_thread < 0) return r;  // as A*: no plan when stopped
  read_plan(task, sim, shared, workers, r);
  r.status = SearchStatus::SOLVED;
  r.optimal = heuristic.admissible() && options.precision == 0.0;
  r.stats.last_f = r.cost;
  return r;
}

}  // namespace pddl::planner
