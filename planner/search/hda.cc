#include "planner/search/hda.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "planner/search/hda_first_plan.h"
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

// The least f that is open or on its way when every worker has stopped
// (a limit): each state on an optimal path's frontier is in an open list
// or an inbox (workers send only as they expand, and flush at once), so
// the least of their g + h, and the incumbent, is a lower bound on the
// optimum. Inbox states are evaluated here, with the first heuristic.
double stopped_bound(const HdaShared& shared, const std::vector<std::unique_ptr<HdaWorker>>& workers,
                     Heuristic& heuristic) {
  double least = shared.incumbent.load();
  for (const auto& w : workers)
    if (w) least = std::min(least, w->least_open_f());
  for (const HdaInbox& in : shared.inbox) {
    for (const HdaMessage& m : in.messages) {
      const double h = heuristic.estimate(m.state);
      if (h != kDeadEnd) least = std::min(least, m.from.g + h);
    }
  }
  return least;
}

// The workers' result `r` (its status and summed counts) with its plan:
// a worker's goal (the incumbent's) or the greedy first plan, or none.
SearchResult with_plan(const core::Task& task, core::Simulator& sim, const HdaShared& shared,
                       const std::vector<std::unique_ptr<HdaWorker>>& workers, Heuristic& heuristic,
                       const SearchOptions& options, const HdaFirstPlan* finder, SearchResult r) {
  const bool sound = heuristic.admissible() && options.precision == 0.0;
  const bool stopped = is_stop(r.status);
  const std::optional<SearchResult>* greedy = finder ? &finder->plan() : nullptr;
  if (finder) {
    add_work(r.stats, finder->counts());
    if (*greedy) {
      r.stats.first_plan_cost = (*greedy)->cost;
      r.stats.first_plan_seconds = finder->found_at();
    }
  }
  const bool has_plan = shared.goal_thread >= 0 || (greedy && *greedy);
  // None: unsolvable within the horizon, or stopped. Stopped with a plan:
  // A* claims none, the anytime search returns its best.
  if (!has_plan || (stopped && options.mode != SearchMode::ANYTIME)) return r;
  if (shared.goal_thread >= 0) {
    read_plan(task, sim, shared, workers, r);
  } else {  // nothing open below the greedy plan's cost, or a limit: its plan
    const SearchResult& plan = **greedy;
    r.plan = plan.plan;
    r.cost = plan.cost;
    r.metric = plan.metric;
    r.end_time = plan.end_time;
  }
  if (std::isnan(r.stats.first_plan_cost)) {
    r.stats.first_plan_cost = r.cost;
    r.stats.first_plan_seconds = r.stats.search_seconds;
  }
  r.optimal = sound && !stopped;
  r.lower_bound = !sound ? std::numeric_limits<double>::quiet_NaN()
                  : stopped ? std::min(r.cost, stopped_bound(shared, workers, heuristic))
                            : r.cost;
  r.stats.last_f = stopped ? r.lower_bound : r.cost;
  r.status = SearchStatus::SOLVED;  // stopped too: the anytime search's best plan, with its gap
  if (options.progress && greedy && *greedy && shared.goal_thread < 0) {
    std::ostringstream line;
    line.precision(8);
    line << "[anytime] " << (stopped ? "limit reached: plan 1 is the best found" : "HDA* proved plan 1 optimal")
         << " (cost " << r.cost << ", lower bound " << r.lower_bound << ")";
    options.progress(line.str());
  }
  return r;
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
  // [HdaFirstPlan]: the default mode's first plan, beside the workers.
  std::optional<HdaFirstPlan> finder;
  if (options.mode == SearchMode::ANYTIME) finder.emplace(shared, task, sim, facts, options);
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(work, t);
  work(0);
  for (std::thread& th : threads) th.join();
  if (finder) finder->finish();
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
  return with_plan(task, sim, shared, workers, heuristic, options, finder ? &*finder : nullptr, std::move(r));
}

}  // namespace pddl::planner
