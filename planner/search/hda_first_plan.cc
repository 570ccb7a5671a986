#include "planner/search/hda_first_plan.h"

#include <memory>
#include <sstream>

#include "planner/search/anytime.h"

namespace pddl::planner {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

HdaFirstPlan::HdaFirstPlan(HdaShared& shared, const core::Task& task, const core::Simulator& sim,
                           const TaskFacts& facts, const SearchOptions& options)
    : shared_(shared), start_(std::chrono::steady_clock::now()) {
  thread_ = std::thread([this, &task, &sim, &facts, options] {
    // A first plan is an extra: an error here (memory, say) leaves HDA* to
    // go on without one, and the workers meet the same error themselves if
    // it is theirs too. An exception must not leave this thread.
    try {
      run(task, sim, facts, options);
    } catch (...) {  // plan_ is set, if at all, with the incumbent (run())
    }
  });
}

void HdaFirstPlan::finish() {
  over_.store(true);
  if (thread_.joinable()) thread_.join();
}

void HdaFirstPlan::run(const core::Task& task, const core::Simulator& sim, const TaskFacts& facts,
                       SearchOptions options) {
  // Wait as the serial anytime search does, a little at a time, so that a
  // search that ends first is not kept waiting for this thread.
  const double wait = switch_time(options);
  while (since(start_) < wait) {
    if (over_.load() || std::isfinite(shared_.incumbent.load())) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (over_.load() || std::isfinite(shared_.incumbent.load()) || !options.make_heuristic) return;
  const auto outer = options.stop;
  options.stop = [this, outer]() -> std::optional<SearchStatus> {
    if (over_.load() || shared_.abort.load(std::memory_order_relaxed)) return SearchStatus::INTERRUPTED;
    return outer ? outer() : std::nullopt;
  };
  const auto progress = options.progress;
  options.progress = nullptr;  // the greedy search's own lines would interleave with the workers'
  if (progress) {
    progress("[anytime] HDA* has no plan yet after " + std::to_string(since(start_)) +
             " s: greedy best-first search for a first plan, on a thread of its own");
  }
  core::Simulator own_sim(task, sim.options());
  // The budget counts from when its heuristic is built, as the serial
  // search's does (its heuristic is built before the search starts): the
  // 100 m rover's tables take 14 s or more, beyond the greedy search's 10 s.
  // Its tables are built at the first estimate: one of the start state.
  std::unique_ptr<Heuristic> heuristic = options.make_heuristic();
  core::State s0 = own_sim.initial_state();
  if (!own_sim.start(s0).ok()) return;  // the workers report the invalid start
  heuristic->estimate(s0);
  if (over_.load()) return;
  std::optional<SearchResult> found =
      first_plan(task, own_sim, facts, *heuristic, options, greedy_budget(options, since(start_)));
  if (!found) return;
  counts_ = found->stats;
  {
    // The plan and the incumbent together: the workers cut by its cost.
    std::lock_guard<std::mutex> hold(shared_.goal_lock);
    if (found->cost >= shared_.incumbent.load()) return;  // a worker's goal is cheaper
    found_at_ = since(start_);
    plan_ = std::move(found);
    shared_.incumbent.store(plan_->cost);
    shared_.goal_thread = -1;  // the plan to the incumbent is this one, not a worker's
    shared_.goal_id = -1;
  }
  if (progress) {
    std::ostringstream line;
    line.precision(8);
    line << "[anytime] plan 1: cost " << plan_->cost << " at t=" << found_at_
         << " s; HDA* goes on to improve or prove it";
    progress(line.str());
  }
}

}  // namespace pddl::planner
