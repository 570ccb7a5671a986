#include "planner/search/search.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "core/load/run_limits.h"
#include "planner/analysis/safe_levels.h"
#include "planner/search/state_registry.h"
#include "planner/analysis/time_shift.h"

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

namespace {

std::size_t peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss);
}

std::size_t current_rss_kb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages = 0, resident = 0;
  int n = std::fscanf(f, "%lu %lu", &pages, &resident);
  std::fclose(f);
  return n == 2 ? resident * 4 : 0;
}

// Bookkeeping beside each stored state (same index as the registry).
struct NodeInfo {
  double g = 0.0;
  double h = 0.0;
  double time = 0.0;  // of the state: plans are read off these, not the registry
  std::int32_t parent = -1;
  Label label;
  bool closed = false;
  bool dead = false;       // superseded by a state that dominates it
  bool fired_now = false;  // events fired at this instant before the state
  bool ends_now = false;   // the step into it ended a durative action exactly now
};

struct OpenEntry {
  double primary;    // f for A*, h for greedy best-first
  double secondary;  // h for A* (prefer deeper), g for greedy
  std::uint64_t seq;
  std::int32_t id;
};

struct OpenCompare {
  // std::priority_queue pops the largest: "a < b" means a is popped later.
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.primary != b.primary) return a.primary > b.primary;
    if (a.secondary != b.secondary) return a.secondary > b.secondary;
    return a.seq > b.seq;  // FIFO among ties: deterministic
  }
};

class Search {
 public:
  Search(const core::Task& task, core::Simulator& sim, Heuristic& h, const SearchOptions& o)
      : task_(task), sim_(sim), heuristic_(h), options_(o),
        roles_(analyse_variables(task, o.dominance)),
        safe_(task, roles_, o.horizon),
        shift_(o.dominance ? find_time_shift(task, roles_, o.horizon) : TimeShift{false, {}, "--no-dominance"}),
        registry_(task, roles_, o.precision, shift_.enabled ? shift_.rate : std::vector<double>{},
                  o.hash_compaction),
        successors_(task, sim, o.dt, o.horizon) {}

  SearchResult run();

 private:
  double path_metric(const core::State& s) const;
  // `value(x)` gives the candidate's fluent x; only dominance fluents are read.
  template <class Value>
  bool dominates(std::int32_t stored, double g, double time, const Value& value) const;
  bool goal_at_a_happening(std::int32_t id) const;
  void consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now);
  bool out_of_budget(SearchResult& result);
  void extract(std::int32_t goal, const core::State& goal_state, SearchResult& result);
  void report_progress(bool force);

  const core::Task& task_;
  core::Simulator& sim_;
  Heuristic& heuristic_;
  const SearchOptions& options_;
  VariableRoles roles_;
  SafeLevels safe_;
  TimeShift shift_;
  StateRegistry registry_;
  SuccessorGenerator successors_;
  PruneCounter prunes_;

  std::vector<NodeInfo> nodes_;
  // With hash compaction: the whole packed state of every node not yet
  // expanded (the registry keeps only signatures).
  std::unordered_map<std::int32_t, std::pair<std::vector<std::uint64_t>, std::uint32_t>> full_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenCompare> open_;
  std::uint64_t seq_ = 0;
  double metric0_ = 0.0;
  double parent_g_ = 0.0;
  bool negative_ = false;
  SearchStatistics stats_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_progress_ = 0.0;

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
};

// The quantity the search minimises: the metric (negated when maximising),
// or total time when the problem states none.
double Search::path_metric(const core::State& s) const {
  if (!task_.metric) return s.time;
  double m = sim_.metric_value(s);
  return task_.metric->minimize ? m : -m;
}

// A stored state at least as good as (s, g): equal key (registry chain),
// no higher path cost, and at least as good on every dominance fluent, or
// past the level where that fluent no longer matters at its time
// (safe_levels.h). With time-shift dominance (time_shift.h) equal keys may
// come at different times, and the stored state must be no later.
template <class Value>
bool Search::dominates(std::int32_t stored, double g, double time, const Value& value) const {
  const NodeInfo& node = nodes_[static_cast<std::size_t>(stored)];
  if (node.g > g + 1e-12) return false;
  StateId id(stored);
  double kept_time = time;
  if (shift_.enabled) {
    kept_time = node.time;
    if (kept_time > time + 1e-9) return false;
  }
  for (std::size_t x = 0; x < roles_.role.size(); ++x) {
    switch (roles_.role[x]) {
      case VarRole::HIGHER_BETTER: {
        double kept = registry_.value(id, core::NumVarId(static_cast<std::int32_t>(x)));
        if (kept < value(x) && !safe_.safe(x, kept, kept_time)) return false;
        break;
      }
      case VarRole::LOWER_BETTER: {
        double kept = registry_.value(id, core::NumVarId(static_cast<std::int32_t>(x)));
        if (kept > value(x) && !safe_.safe(x, kept, kept_time)) return false;
        break;
      }
      default: break;
    }
  }
  return true;
}

// Is `s` (record id) reached by a happening VAL would see as the plan's last:
// the root, a snap, or time passing that ends a durative action exactly now?
bool Search::goal_at_a_happening(std::int32_t id) const {
  const NodeInfo& node = nodes_[static_cast<std::size_t>(id)];
  if (options_.wait_for_goal || node.parent < 0 || node.label.kind == Label::Kind::SNAP) return true;
  return node.ends_now;
}

void Search::consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now) {
  ++stats_.generated;
  double g = path_metric(s) - metric0_;
  if (parent >= 0 && g < parent_g_ - 1e-9) negative_ = true;
  registry_.pack(s);
  for (StateId r = registry_.find_packed(); r.valid(); r = registry_.next_same_key(r)) {
    if (!nodes_[r.index()].dead && dominates(r.value(), g, s.time, [&](std::size_t x) { return s.values[x]; })) {
      ++stats_.dominated;
      return;
    }
  }
  double h = 0.0;
  if (!negative_) {
    ++stats_.evaluated;
    h = heuristic_.estimate(s);
    if (h == kDeadEnd) {
      ++stats_.dead_ends;
      return;
    }
  }
  if (registry_.compact()) full_[static_cast<std::int32_t>(registry_.size())] = {registry_.full_words(), registry_.full_key_words()};
  StateId id = registry_.insert_packed();
  nodes_.push_back({g, h, s.time, parent, label, false, false, !s.fired_now.empty(), ends_now});
  // States this one dominates will not be expanded (again).
  for (StateId r = registry_.next_same_key(id); r.valid(); r = registry_.next_same_key(r)) {
    NodeInfo& other = nodes_[r.index()];
    if (other.dead || other.g < g) continue;
    // Read straight from the record: only its time and dominance fluents count.
    auto stored = [&](std::size_t x) { return registry_.value(r, core::NumVarId(static_cast<std::int32_t>(x))); };
    if (dominates(id.value(), other.g, other.time, stored)) other.dead = true;
  }
  bool greedy = options_.mode == SearchMode::SATISFICING;
  open_.push({greedy ? h : g + h, greedy ? g : h, seq_++, id.value()});
}

bool Search::out_of_budget(SearchResult& result) {
  // The whole run's limits and signals (core/load/run_limits.h): one atomic load.
  switch (core::stop_requested()) {
    case core::StopReason::NONE: break;
    case core::StopReason::TIME_LIMIT: result.status = SearchStatus::TIME_LIMIT; return true;
    case core::StopReason::MEMORY_LIMIT: result.status = SearchStatus::MEMORY_LIMIT; return true;
    case core::StopReason::SIGNAL: result.status = SearchStatus::INTERRUPTED; return true;
  }
  if ((stats_.expanded & 255) != 0) return false;
  double t = elapsed();
  if (t > options_.time_limit) {
    result.status = SearchStatus::TIME_LIMIT;
    return true;
  }
  // Count the registry's next doubling too, so that the limit holds as a
  // ceiling rather than being overshot by one reallocation.
  if (options_.memory_limit_mb > 0 &&
      (current_rss_kb() + registry_.pending_growth_bytes() / 1024) / 1024 > options_.memory_limit_mb) {
    result.status = SearchStatus::MEMORY_LIMIT;
    return true;
  }
  report_progress(false);
  return false;
}

void Search::report_progress(bool force) {
  if (!options_.progress) return;
  double t = elapsed();
  if (!force && t - last_progress_ < options_.progress_interval) return;
  last_progress_ = t;
  std::ostringstream line;
  line.precision(6);
  line << "[t=" << t << "s, " << current_rss_kb() / 1024 << " MB] expanded " << stats_.expanded
       << ", generated " << stats_.generated << ", stored " << registry_.size()
       << ", open " << open_.size() << ", f=" << stats_.last_f;
  options_.progress(line.str());
}

void Search::extract(std::int32_t goal, const core::State& goal_state, SearchResult& result) {
  std::vector<std::int32_t> path;
  for (std::int32_t n = goal; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    path.push_back(n);
  }
  std::reverse(path.begin(), path.end());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const NodeInfo& node = nodes_[static_cast<std::size_t>(path[i])];
    if (node.label.kind != Label::Kind::SNAP) continue;
    const NodeInfo& pnode = nodes_[static_cast<std::size_t>(path[i - 1])];
    bool first_at_instant = pnode.label.kind != Label::Kind::SNAP;
    result.plan.push_back({pnode.time, node.label.snap, first_at_instant && pnode.fired_now});
  }
  result.end_time = goal_state.time;
  result.cost = nodes_[static_cast<std::size_t>(goal)].g;
  result.metric = task_.metric ? sim_.metric_value(goal_state) : goal_state.time;
}

SearchResult Search::run() {
  SearchResult result;
  core::State s0 = sim_.initial_state();
  core::Outcome o = sim_.start(s0);
  if (!o.ok()) {
    result.status = SearchStatus::INITIAL_STATE_INVALID;
    result.initial_violation = core::describe(task_, o);
    result.roles = roles_;
    return result;
  }
  metric0_ = path_metric(s0);
  consider(-1, Label{}, s0, false);

  std::int32_t best_goal = -1;
  core::State best_goal_state;
  double best_g = std::numeric_limits<double>::infinity();
  core::State s;
  result.status = SearchStatus::UNSOLVABLE;
  bool stopped = false;
  while (!open_.empty()) {
    OpenEntry top = open_.top();
    open_.pop();
    NodeInfo& node = nodes_[static_cast<std::size_t>(top.id)];
    if (node.closed || node.dead) {
      ++stats_.reopened_stale;
      if (registry_.compact()) full_.erase(top.id);
      continue;
    }
    node.closed = true;
    stats_.last_f = top.primary;
    if (registry_.compact()) {
      auto it = full_.find(top.id);
      registry_.unpack_words(it->second.first, it->second.second, s);
      full_.erase(it);
    } else {
      registry_.unpack(StateId(top.id), s);
    }
    if (sim_.goal_holds(s) && goal_at_a_happening(top.id)) {
      if (node.g < best_g) {
        best_g = node.g;
        best_goal = top.id;
        best_goal_state = s;
      }
      // With non-negative increments the first goal popped is optimal (A*)
      // or good enough (greedy). Otherwise keep going: branch and bound.
      if (!negative_) break;
      continue;
    }
    if (out_of_budget(result)) {
      stopped = true;
      break;
    }
    ++stats_.expanded;
    parent_g_ = node.g;
    std::int32_t parent = top.id;
    successors_.generate(s, prunes_, [&](const Label& label, const core::State& succ) {
      // Did this step end a durative action exactly now (a happening VAL sees)?
      bool ends_now = false;
      for (const core::RunningAction& r : s.running) ends_now = ends_now || std::fabs(r.end() - succ.time) <= 1e-9;
      consider(parent, label, succ, ends_now);
    });
  }
  if (best_goal >= 0 && (!stopped || negative_)) {
    extract(best_goal, best_goal_state, result);
    result.status = SearchStatus::SOLVED;
    result.optimal = options_.mode == SearchMode::OPTIMAL && heuristic_.admissible() &&
                     !stopped && options_.precision == 0.0;
  }
  result.negative_increments = negative_;
  report_progress(true);
  stats_.stored_states = registry_.size();
  stats_.registry_bytes = registry_.memory_bytes();
  stats_.search_seconds = elapsed();
  stats_.peak_rss_kb = peak_rss_kb();
  stats_.prune_reasons = prunes_.reasons();
  stats_.omission_probability = registry_.omission_probability();
  stats_.time_shift = shift_.enabled;
  stats_.time_shift_off = shift_.why_not;
  result.stats = stats_;
  result.roles = roles_;
  return result;
}

}  // namespace

SearchResult search(const core::Task& task, core::Simulator& sim, Heuristic& heuristic,
                    const SearchOptions& options) {
  Search s(task, sim, heuristic, options);
  return s.run();
}

}  // namespace pddl::planner
