// [HdaFirstPlan] The default (anytime) mode on threads: HDA* (hda.h) with
// the serial anytime search's first-plan rescue (anytime.h) beside it.
// When HDA* has no plan after the same short while, greedy best-first
// search runs on a thread of its own (with its own simulator and
// heuristic) for the same budget; its plan's cost becomes the workers'
// incumbent, so that they keep no state that cannot beat it and end once
// nothing below it is open, which proves it optimal. A goal the workers pop
// below it replaces it, as in the serial search. Without it, `--threads 2`
// printed no plan on a long journey until A* ended (the 100 m rover: none
// in 600 s, where one thread has a greedy plan in seconds).
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "planner/search/hda_worker.h"

namespace pddl::planner {

class HdaFirstPlan {
 public:
  // Starts the thread; it waits for switch_time(options) unless HDA* has
  // a plan or has ended by then.
  HdaFirstPlan(HdaShared& shared, const core::Task& task, const core::Simulator& sim, const TaskFacts& facts,
               const SearchOptions& options);
  ~HdaFirstPlan() { finish(); }
  HdaFirstPlan(const HdaFirstPlan&) = delete;
  HdaFirstPlan& operator=(const HdaFirstPlan&) = delete;

  // Stops the greedy search (HDA* has ended) and joins the thread.
  void finish();
  // The greedy plan, once finished; nullopt when there was none or a
  // worker's goal has been cheaper since.
  const std::optional<SearchResult>& plan() const { return plan_; }
  // The greedy search's counts (none when it did not run).
  const SearchStatistics& counts() const { return counts_; }
  double found_at() const { return found_at_; }

 private:
  void run(const core::Task& task, const core::Simulator& sim, const TaskFacts& facts, SearchOptions options);

  HdaShared& shared_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> over_{false};
  std::optional<SearchResult> plan_;
  SearchStatistics counts_;
  double found_at_ = std::numeric_limits<double>::quiet_NaN();
  std::thread thread_;
};

}  // namespace pddl::planner
