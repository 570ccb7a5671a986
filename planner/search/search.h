// The planner's searches over the discretised PDDL+ model of successors.h:
// their options, their result (status, plan, statistics), and search(),
// which runs the one the options ask for (search_engine.h, best_first.h).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/simulator.h"
#include "core/task/task.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/heuristic.h"

namespace pddl::planner {

// OPTIMAL: A*. SATISFICING: greedy best-first. ANYTIME: A*, with a greedy
// first plan when A* takes a while (anytime.h).
enum class SearchMode : std::uint8_t { OPTIMAL, SATISFICING, ANYTIME };

enum class SearchStatus : std::uint8_t {
  SOLVED, UNSOLVABLE, TIME_LIMIT, MEMORY_LIMIT, INITIAL_STATE_INVALID,
  INTERRUPTED,  // SIGINT/SIGTERM (core/load/run_limits.h)
};

struct SearchResult;
struct BoundShare;

struct SearchOptions {
  SearchMode mode = SearchMode::OPTIMAL;
  double dt = 1.0;
  double horizon = 3600.0;
  double precision = 0.0;       // 0 = exact duplicate detection
  double time_limit = std::numeric_limits<double>::infinity();  // seconds of search
  std::size_t memory_limit_mb = 0;  // 0 = none
  double progress_interval = 5.0;   // seconds between progress lines
  // ANYTIME: seconds of A* before greedy search looks for a first plan
  // (at most a tenth of the time limit).
  double greedy_after = 1.0;
  // --bound W (W >= 0; negative = off): bounded-suboptimal search
  // (best_first.h). Weighted A* (a weight above 1 + W, see there) that also
  // keeps the least g + h still open, a proven lower bound L on the optimum. OPTIMAL
  // stops at the first plan of cost C <= (1 + W) L; ANYTIME goes on
  // improving C and L, and ends when C = L (optimal) or at the limits.
  double bound = -1.0;
  // --bound: weighted A*'s shortest quiet spell, in its own pops, before its
  // weight falls and the proof's share grows (weight_schedule.h).
  std::uint64_t quiet_pops = 1 << 16;
  // --threads N: hash-distributed A* on N threads (hda.h) for OPTIMAL and
  // ANYTIME (with its greedy first plan on a thread of its own,
  // hda_first_plan.h); with --bound, one thread
  // looks for plans and one proves the bound (bounded_pair.h). Each thread
  // but the first gets its own heuristic from make_heuristic; without it,
  // or when the metric is not proven non-decreasing, the search is serial.
  int threads = 1;
  std::function<std::unique_ptr<Heuristic>()> make_heuristic;
  // planner-mpi: the hash-distributed search over MPI ranks
  // (search/mpi/mpi_search.h), which search() runs where it would run HDA*
  // on threads; `ranks` is how many (for the messages). nullptr elsewhere:
  // the planner itself never links MPI.
  std::function<SearchResult(const core::Task&, core::Simulator&, const TaskFacts&, Heuristic&,
                             const SearchOptions&)>
      distributed;
  int ranks = 1;
  // A goal that processes reach while the plan waits after its last step is
  // a plan (ENHSP's @PlanEND reading); the written plan then declares its
  // end in a comment (`; t: @PlanEND`) that `validate` reads. false
  // (--goal-at-last-step): a goal state counts only at a happening, as VAL
  // checks it: the step into it was a snap, or a durative end on the tick.
  bool wait_for_goal = true;
  // Keep only a 64-bit signature of each stored state's key (state_registry.h):
  // less memory, and a reported chance of wrongly pruning a state.
  bool hash_compaction = false;
  // Instances of one ground durative action that may run at once (successors.h).
  int self_overlap = 1;
  // Skip ticks where waiting is the only choice (successors.h).
  bool jump = true;
  // The snaps of one instant must form one VAL happening (no two interfere,
  // none after events that an earlier one triggered), so that the written
  // plan gives them one time [ValHappenings] (core/sim/simulator.h).
  bool val_happenings = false;
  std::function<void(const std::string&)> progress;  // nullptr = quiet
  // The run's limits and signals (planner/run.cc asks core/load/run_limits.h,
  // one atomic load): a status stops the search at its next step. Called at
  // every step, so it must be cheap. nullptr = none.
  std::function<std::optional<SearchStatus>()> stop;
  // --bound with --threads 2 (bounded_pair.h): what the plan finder and the
  // prover tell each other; nullptr for every other search.
  BoundShare* share = nullptr;
};

const char* to_string(SearchStatus s);
// A limit or a signal ended the search (time, memory, interrupted).
bool is_stop(SearchStatus s);

// One element of the plan, at the decision instant `time`.
struct PlanStep {
  double time = 0.0;
  core::Snap snap;
  // Events fired at this instant before the step (time passing triggered
  // them): VAL applies a plan step before such events, so the written plan
  // must place this step a little later.
  bool after_events = false;
};

struct SearchStatistics {
  std::int64_t expanded = 0;
  std::int64_t generated = 0;
  std::int64_t evaluated = 0;       // heuristic calls
  std::int64_t dominated = 0;       // successors pruned by an equal or dominating state
  std::int64_t dead_ends = 0;       // heuristic said infinity
  std::int64_t reopened_stale = 0;  // popped entries whose state was superseded
  std::size_t stored_states = 0;
  double search_seconds = 0.0;
  std::size_t peak_rss_kb = 0;
  std::size_t registry_bytes = 0;
  double last_f = 0.0;
  double first_plan_cost = std::numeric_limits<double>::quiet_NaN();  // ANYTIME: the first plan's cost
  double first_plan_seconds = std::numeric_limits<double>::quiet_NaN();  // and when it was found
  std::int64_t plans_found = 0;  // --bound: plans that improved on the last
  int threads = 1;               // HDA*: the counts above are summed over them
  std::vector<std::int64_t> expanded_by_thread;  // HDA*: how the work was shared
  int ranks = 1;                                 // MPI: the counts above are summed over the ranks
  std::vector<std::int64_t> expanded_by_rank;    // MPI: how the work was shared
  std::vector<std::pair<std::int64_t, std::string>> prune_reasons;
  // Time-shift dominance (time_shift.h): on, or why it is off.
  double omission_probability = 0.0;  // hash compaction's collision bound
  bool time_shift = false;
  std::string time_shift_off;
};

struct SearchResult {
  SearchStatus status = SearchStatus::UNSOLVABLE;
  std::vector<PlanStep> plan;
  double cost = std::numeric_limits<double>::quiet_NaN();  // metric increase of the plan
  double metric = std::numeric_limits<double>::quiet_NaN();  // metric value at the goal
  double end_time = 0.0;
  bool optimal = false;           // proven optimal on the discretised model
  // A lower bound on the optimum (ANYTIME stopped by a limit: the least f
  // open); NaN when not known. cost - lower_bound is the proven gap.
  double lower_bound = std::numeric_limits<double>::quiet_NaN();
  bool negative_increments = false;
  std::string initial_violation;  // INITIAL_STATE_INVALID: why
  SearchStatistics stats;
};

// Adds `more`'s counts (expanded, generated, ..., stored states and their
// bytes) to `total`: the searches that run on several threads (hda.h,
// bounded_pair.h) report sums.
void add_counts(SearchStatistics& total, const SearchStatistics& more);
// The same without the stores: for a search that ran inside another and
// freed its store when it ended (greedy first plans, beams).
void add_work(SearchStatistics& total, const SearchStatistics& more);

// `facts` (analysis/task_facts.h) decide dominance and time shift; the
// heuristic must have been made from the same facts.
SearchResult search(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                    const SearchOptions& options);

}  // namespace pddl::planner
