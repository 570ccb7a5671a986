#include "planner/search/search_engine.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace pddl::planner {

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

}  // namespace

SearchEngine::SearchEngine(const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                           Heuristic& heuristic, const SearchOptions& options)
    : task_(task), sim_(sim), facts_(facts), heuristic_(heuristic), options_(options),
      space_(task, facts, options),
      successors_(task, sim, SuccessorOptions{options.dt, options.horizon, options.self_overlap, options.jump, nullptr}) {}

double SearchEngine::path_metric(const core::State& s) const {
  if (!task_.metric) return s.time;
  const double m = sim_.metric_value(s);
  return task_.metric->minimize ? m : -m;
}

bool SearchEngine::start_state(core::State& s0) {
  s0 = sim_.initial_state();
  const core::Outcome o = sim_.start(s0);
  if (o.ok()) return true;
  result_.status = SearchStatus::INITIAL_STATE_INVALID;
  result_.initial_violation = core::describe(task_, o);
  return false;
}

bool SearchEngine::out_of_budget() {
  // The run's limits and signals, at every step (a cheap check: see SearchOptions::stop).
  if (options_.stop) {
    if (std::optional<SearchStatus> why = options_.stop()) {
      result_.status = *why;
      return true;
    }
  }
  if ((stats_.expanded & 255) != 0) return false;
  if (elapsed() > options_.time_limit) {
    result_.status = SearchStatus::TIME_LIMIT;
    return true;
  }
  // Count the registry's next doubling too, so that the limit holds as a
  // ceiling rather than being overshot by one reallocation.
  if (options_.memory_limit_mb > 0 &&
      (current_rss_kb() + space_.pending_growth_bytes() / 1024) / 1024 > options_.memory_limit_mb) {
    result_.status = SearchStatus::MEMORY_LIMIT;
    return true;
  }
  report_progress(false);
  return false;
}

void SearchEngine::report_progress(bool force) {
  if (!options_.progress) return;
  const double t = elapsed();
  if (!force && t - last_progress_ < options_.progress_interval) return;
  last_progress_ = t;
  std::ostringstream line;
  line.precision(6);
  line << "[t=" << t << "s, " << current_rss_kb() / 1024 << " MB] expanded " << stats_.expanded
       << ", generated " << stats_.generated << ", stored " << space_.size() << ", open " << open_size()
       << ", f=" << stats_.last_f;
  options_.progress(line.str());
}

// The root, a snap, or time passing that ends a durative action exactly
// now: VAL checks the goal at the plan's last happening, so a goal reached
// by waiting alone counts only with --wait-for-goal.
bool SearchEngine::goal_at_a_happening(StateId id) const {
  const NodeInfo& node = space_.node(id);
  if (options_.wait_for_goal || node.parent < 0 || node.label.kind == Label::Kind::SNAP) return true;
  return node.ends_now;
}

// A goal state: the goal holds where the reading allows it, and no open
// instance still runs (its end is a decision the plan must take).
bool SearchEngine::is_goal(StateId id, const core::State& s) const {
  for (const core::RunningAction& r : s.running)
    if (r.open) return false;
  return sim_.goal_holds(s) && goal_at_a_happening(id);
}

bool SearchEngine::ends_now(const core::State& s, const core::State& succ) {
  for (const core::RunningAction& r : s.running)
    if (std::fabs(r.end() - succ.time) <= 1e-9) return true;
  return false;
}

SearchResult SearchEngine::run() {
  begin();
  while (advance() == Step::CONTINUE) {
  }
  return end();
}

void SearchEngine::begin() {
  result_.status = SearchStatus::UNSOLVABLE;
  initialize();
  over_ = result_.status == SearchStatus::INITIAL_STATE_INVALID;
}

SearchEngine::Step SearchEngine::advance() {
  if (over_) return Step::DONE;
  if (step() == Step::DONE) {
    over_ = true;
  } else if (out_of_budget()) {
    stopped_ = over_ = true;
  }
  return over_ ? Step::DONE : Step::CONTINUE;
}

SearchResult SearchEngine::end() {
  finish(stopped_);
  stats_.stored_states = space_.size();
  stats_.registry_bytes = space_.memory_bytes();
  stats_.search_seconds = elapsed();
  stats_.peak_rss_kb = peak_rss_kb();
  stats_.prune_reasons = prunes_.reasons();
  stats_.omission_probability = space_.omission_probability();
  stats_.time_shift = facts_.shift.enabled;
  stats_.time_shift_off = facts_.shift.why_not;
  result_.stats = stats_;
  return result_;
}

}  // namespace pddl::planner
