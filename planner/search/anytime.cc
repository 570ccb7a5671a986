#include "planner/search/anytime.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "planner/search/best_first.h"
#include "planner/search/bounded/beam.h"
#include "planner/search/bounded/bound_share.h"

namespace pddl::planner {

namespace {

using Clock = std::chrono::steady_clock;

// The greedy first-plan search gets at most this many times A*'s head start.
constexpr double kGreedyShare = 10.0;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void announce(const SearchOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

// The options for a search inside the bounded one that proves nothing
// (greedy, beams): with a second thread (bounded_pair.h) it stops when the
// pair does, but does not act as the pair's finder or prover.
SearchOptions without_share(const SearchOptions& options) {
  SearchOptions o = options;
  if (BoundShare* share = options.share) {
    o.share = nullptr;
    o.stop = [share, outer = options.stop]() -> std::optional<SearchStatus> {
      if (share->over.load()) return SearchStatus::INTERRUPTED;
      return outer ? outer() : std::nullopt;
    };
  }
  return o;
}

}  // namespace

std::optional<SearchResult> first_plan(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                                       Heuristic& heuristic, const SearchOptions& options, double seconds) {
  SearchOptions greedy = without_share(options);
  greedy.mode = SearchMode::SATISFICING;
  greedy.time_limit = seconds;
  BestFirstSearch gbfs(task, sim, facts, heuristic, greedy);
  SearchResult r = gbfs.run();
  if (r.status != SearchStatus::SOLVED) return std::nullopt;
  return r;
}

double switch_time(const SearchOptions& o) {
  return std::isfinite(o.time_limit) ? std::min(o.greedy_after, o.time_limit / 10) : o.greedy_after;
}

double greedy_budget(const SearchOptions& o, double elapsed) {
  const double cap = kGreedyShare * std::max(switch_time(o), 1.0);
  return std::isfinite(o.time_limit) ? std::min(cap, (o.time_limit - elapsed) / 2) : cap;
}

SearchResult bounded_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                            Heuristic& heuristic, const SearchOptions& options) {
  const Clock::time_point start = Clock::now();
  BestFirstSearch engine(task, sim, facts, heuristic, options);
  engine.begin();
  // [BeamPlans]: a step of the beams after one of the engine's, as long as
  // the beams have not taken more time than the engine (a beam's states may
  // be dearer to expand: on lg-process--nyx, one step for one, the engine
  // got a quarter of the expansions it makes alone).
  BeamPlans beams(task, sim, facts, heuristic, without_share(options));
  Clock::duration engine_time{}, beam_time{};
  std::optional<SearchResult> greedy;
  bool tried = false;
  for (;;) {
    const bool share_time = !beams.done();  // once the beams are done, no clock reads at each step
    const Clock::time_point t0 = share_time ? Clock::now() : Clock::time_point{};
    if (engine.advance() != SearchEngine::Step::CONTINUE) break;
    if (share_time) {
      const Clock::time_point t1 = Clock::now();
      engine_time += t1 - t0;
      if (beam_time <= engine_time) {
        if (beams.advance(engine.incumbent())) engine.offer_plan(beams.best()->cost, beams.best()->end_time);
        beam_time += Clock::now() - t1;
      }
    }
    if (tried || engine.found() || since(start) < switch_time(options)) continue;
    tried = true;
    const double left = greedy_budget(options, since(start));
    announce(options, "[bound] no plan yet after " + std::to_string(since(start)) +
                          " s: greedy best-first search for a first plan");
    greedy = first_plan(task, sim, facts, heuristic, options, left);
    if (greedy) engine.offer_plan(greedy->cost, greedy->end_time);
  }
  SearchResult r = engine.end();
  add_work(r.stats, beams.counts());
  if (greedy) add_work(r.stats, greedy->stats);
  // The cheapest plan found outside the engine, when the engine has none cheaper.
  const std::optional<SearchResult>* offered = &greedy;
  if (beams.best() && (!greedy || beams.best()->cost < greedy->cost)) offered = &beams.best();
  if (!*offered || r.status == SearchStatus::SOLVED) return r;  // its own plan, or none at all
  const bool sound = heuristic.admissible() && options.precision == 0.0;
  SearchResult best = **offered;
  best.lower_bound = sound ? std::min(engine.open_bound(), best.cost) : std::numeric_limits<double>::quiet_NaN();
  best.optimal = sound && best.lower_bound >= best.cost - 1e-9;
  best.stats = r.stats;  // the first plan's cost and time too: the engine was offered every plan
  best.stats.search_seconds = since(start);
  std::ostringstream line;
  line.precision(8);
  line << "[bound] " << (best.optimal ? "optimal" : "best plan") << ": the "
       << (offered == &greedy ? "greedy" : "beam's") << " plan, cost " << best.cost << ", lower bound "
       << best.lower_bound;
  announce(options, line.str());
  return best;
}

SearchResult anytime_search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                            Heuristic& heuristic, const SearchOptions& options) {
  const Clock::time_point start = Clock::now();
  SearchOptions optimal = options;
  optimal.mode = SearchMode::OPTIMAL;
  BestFirstSearch astar(task, sim, facts, heuristic, optimal);
  astar.begin();
  const double switch_at = switch_time(options);
  std::optional<SearchResult> incumbent;
  double found_at = std::numeric_limits<double>::quiet_NaN();
  bool tried_greedy = false;
  SearchEngine::Step step = SearchEngine::Step::CONTINUE;
  while ((step = astar.advance()) == SearchEngine::Step::CONTINUE) {
    if (tried_greedy || since(start) < switch_at) continue;
    tried_greedy = true;
    const double left = greedy_budget(options, since(start));
    announce(options, "[anytime] A* has no plan yet after " + std::to_string(since(start)) +
                          " s: greedy best-first search for a first plan");
    incumbent = first_plan(task, sim, facts, heuristic, options, left);
    if (incumbent) {
      found_at = since(start);
      std::ostringstream line;
      line << "[anytime] plan 1: cost " << incumbent->cost << " at t=" << since(start) << " s; A* goes on to improve "
           << "or prove it (lower bound " << astar.open_bound() << ")";
      announce(options, line.str());
      astar.set_upper_bound(incumbent->cost);
    }
  }
  SearchResult r = astar.end();
  if (r.status == SearchStatus::SOLVED) {
    if (incumbent) announce(options, "[anytime] A* found a cheaper plan: cost " + std::to_string(r.cost) + ", optimal");
    r.stats.first_plan_cost = incumbent ? incumbent->cost : r.cost;
    r.stats.first_plan_seconds = incumbent ? found_at : r.stats.search_seconds;
    return r;
  }
  if (!incumbent) return r;
  // A* ended without a cheaper goal: exhausted (the incumbent is optimal),
  // or stopped by a limit (the gap stays open).
  const bool proven = r.status == SearchStatus::UNSOLVABLE;
  SearchResult best = *incumbent;
  best.optimal = proven && heuristic.admissible() && options.precision == 0.0;
  best.lower_bound = proven ? best.cost : astar.open_bound();
  const SearchStatistics greedy = best.stats;
  best.stats = r.stats;  // A*'s, plus what the greedy search did
  best.stats.expanded += greedy.expanded;
  best.stats.generated += greedy.generated;
  best.stats.evaluated += greedy.evaluated;
  best.stats.first_plan_cost = incumbent->cost;
  best.stats.first_plan_seconds = found_at;
  best.stats.search_seconds = since(start);
  announce(options, proven ? "[anytime] A* proved plan 1 optimal"
                           : "[anytime] limit reached: plan 1 (cost " + std::to_string(best.cost) +
                                 ") is the best found; the optimum is at least " + std::to_string(best.lower_bound));
  return best;
}

}  // namespace pddl::planner
