#include "planner/universal/explore.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "core/sim/replay.h"

namespace pddl::planner::universal {

namespace {

using core::policy::Arrival;
using core::policy::Fields;

constexpr std::uint32_t kSelf = 0xffffffffU;

Arrival arrival_of(const Label& label, const core::State& from, const core::State& to) {
  if (label.kind != Label::Kind::WAIT) return Arrival::SNAP;
  for (const core::RunningAction& r : from.running) {
    if (std::fabs(r.end() - to.time) <= core::tol::kSameInstant) return Arrival::WAIT_ENDING_ACTION;
  }
  return Arrival::WAIT;
}

std::size_t resident_mb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &pages, &resident);
  std::fclose(f);
  return n == 2 ? resident * 4 / 1024 : 0;
}

class Explorer {
 public:
  Explorer(const core::Task& task, core::Simulator& sim, const core::policy::GridSpec& spec,
           const ExploreOptions& options)
      : task_(task), sim_(sim), options_(options),
        successors_(task, sim, spec.dt, std::min(options.horizon, spec.deadline)) {
    g_.spec = spec;
    g_.keys = KeyStore(spec.field_count());
    g_.labels.push_back(Label{Label::Kind::WAIT, {}});
  }

  ExploredGraph run(const std::vector<core::State>& starts);

 private:
  double path_metric(const core::State& s) const {
    if (!task_.metric) return s.time;
    const double m = sim_.metric_value(s);
    return task_.metric->minimize ? m : -m;
  }
  std::uint32_t fine_check(const core::State& s) const;
  std::uint32_t label_of(const Label& label);
  // The id of state s's cell, adding it (and queueing s) when new; `from`
  // is the state it was reached from (itself for a start).
  std::uint32_t intern(const core::State& s, Arrival arrival, std::uint32_t from);
  void expand(std::uint32_t id, const core::State& s);
  bool out_of_budget();
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  const core::Task& task_;
  core::Simulator& sim_;
  const ExploreOptions& options_;
  SuccessorGenerator successors_;
  PruneCounter prunes_;
  ExploredGraph g_;
  std::vector<std::uint32_t> fine_;                           // by state
  std::map<std::int64_t, std::vector<std::pair<std::uint32_t, core::State>>> frontier_;  // by tick
  std::map<std::tuple<int, std::int32_t, std::uint64_t>, std::uint32_t> label_ids_;
  Fields key_;
  std::vector<std::int64_t> fine_cells_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_progress_ = 0.0;
};

// The key fluents on a grid 1024 times finer, hashed: two states in one cell
// with different checks are different states merged by the grid.
std::uint32_t Explorer::fine_check(const core::State& s) const {
  auto& cells = const_cast<std::vector<std::int64_t>&>(fine_cells_);
  cells.clear();
  for (std::size_t i = 0; i < g_.spec.fluents.size(); ++i) {
    const core::policy::FluentGrid& f = g_.spec.fluents[i];
    // Only fluents keyed by value: a safe or undefined one is one cell.
    if (key_[g_.spec.fluent_field() + 2 * i] != static_cast<std::int64_t>(core::policy::FluentStatus::VALUE)) {
      continue;
    }
    cells.push_back(std::llround(s.values[f.var.index()] * 1024.0 / f.precision));
  }
  return static_cast<std::uint32_t>(XXH3_64bits(cells.data(), cells.size() * sizeof(std::int64_t)));
}

std::uint32_t Explorer::label_of(const Label& label) {
  if (label.kind != Label::Kind::SNAP) return 0;
  // An open start's label carries its longest duration for printing; the
  // snap is the same whatever it is.
  const double duration = label.snap.open ? 0.0 : label.snap.duration;
  const auto k = std::make_tuple(static_cast<int>(label.snap.kind) * 2 + (label.snap.open ? 1 : 0), label.snap.index,
                                 std::bit_cast<std::uint64_t>(duration));
  auto [it, fresh] = label_ids_.try_emplace(k, static_cast<std::uint32_t>(g_.labels.size()));
  if (fresh) g_.labels.push_back(label);
  return it->second;
}

std::uint32_t Explorer::intern(const core::State& s, Arrival arrival, std::uint32_t from) {
  const bool goal = core::policy::goal_reached(sim_, s, g_.spec.goal_reading, arrival);
  if (!core::policy::key_of(g_.spec, s, goal, key_)) {
    throw std::runtime_error("a state runs more durative actions at once than the table has slots for");
  }
  const auto [id, fresh] = g_.keys.insert(key_);
  const std::uint32_t check = fine_check(s);
  if (!fresh) {
    if (fine_[id] != check) ++g_.stats.merged;
    return id;
  }
  fine_.push_back(check);
  g_.edge_range.push_back(0);
  g_.parent.push_back(from == kSelf ? id : from);
  StateKind kind = StateKind::UNEXPANDED;
  if (goal) {
    kind = StateKind::GOAL;
    ++g_.stats.goal_states;
  } else if (s.time > g_.spec.deadline + 1e-9) {
    kind = StateKind::PAST_DEADLINE;
    ++g_.stats.past_deadline;
  } else if (options_.dead_end && options_.dead_end(s)) {
    kind = StateKind::DEAD_END;
    ++g_.stats.dead_ends;
  }
  g_.kind.push_back(kind);
  frontier_[key_[0]].emplace_back(id, s);
  return id;
}

void Explorer::expand(std::uint32_t id, const core::State& s) {
  const std::uint64_t first = g_.edges.size();
  const double here = path_metric(s);
  successors_.generate(s, prunes_, [&](const Label& label, const core::State& next) {
    ++g_.stats.generated;
    const Arrival arrival = arrival_of(label, s, next);
    // Dead by a bound of the goal (grid.h): the header answers for it.
    if (core::policy::dead_bound_violated(g_.spec, next) >= 0) {
      ++g_.stats.ruled_dead;
      return;
    }
    const double w = path_metric(next) - here;
    if (w < -1e-9) g_.stats.negative_increment = true;
    const std::uint32_t to = intern(next, arrival, id);
    g_.edges.push_back(Edge{to, label_of(label), w});
  });
  const std::uint64_t count = g_.edges.size() - first;
  if (count > 0xffffU) throw std::runtime_error("a state with more than 65535 successors");
  g_.edge_range[id] = first << 16 | count;
  g_.kind[id] = StateKind::EXPANDED;
}

bool Explorer::out_of_budget() {
  if ((g_.order.size() & 255) != 0) return false;
  const double t = elapsed();
  if (t > options_.time_limit) {
    g_.stats.stop_reason = "time limit";
    return true;
  }
  const std::size_t mb = resident_mb();
  if (options_.memory_limit_mb > 0 && mb > options_.memory_limit_mb) {
    g_.stats.stop_reason = "memory limit";
    return true;
  }
  if (options_.progress && t - last_progress_ >= options_.progress_interval) {
    last_progress_ = t;
    std::ostringstream line;
    line << "[universal] [t=" << t << "s, " << mb << " MB] tick " << frontier_.begin()->first << ", states "
         << g_.keys.size() << ", expanded " << g_.order.size() << ", edges " << g_.edges.size();
    options_.progress(line.str());
  }
  return false;
}

ExploredGraph Explorer::run(const std::vector<core::State>& starts) {
  for (const core::State& s : starts) {
    g_.roots.push_back(intern(s, Arrival::START, kSelf));
    g_.root_states.push_back(s);
  }
  // Tick by tick: a snap's successor joins the tick being expanded, a wait's
  // the next one, so when a tick is done no state of it is still to come.
  while (!frontier_.empty() && !g_.stats.stopped) {
    auto it = frontier_.begin();
    const std::int64_t tick = it->first;
    g_.tick_begin.push_back(g_.order.size());
    g_.tick_of.push_back(tick);
    ++g_.stats.ticks;
    for (std::size_t i = 0; i < frontier_[tick].size(); ++i) {
      auto& entry = frontier_[tick][i];
      const std::uint32_t id = entry.first;
      const core::State s = std::move(entry.second);
      g_.order.push_back(id);
      if (g_.kind[id] == StateKind::UNEXPANDED) expand(id, s);
      if (out_of_budget()) {
        g_.stats.stopped = true;
        break;
      }
    }
    frontier_.erase(tick);
  }
  g_.tick_begin.push_back(g_.order.size());
  g_.stats.states = g_.keys.size();
  g_.stats.edges = g_.edges.size();
  g_.stats.seconds = elapsed();
  g_.stats.graph_bytes = g_.keys.memory_bytes() + g_.edges.capacity() * sizeof(Edge) +
                         g_.edge_range.capacity() * 8 + g_.order.capacity() * 4 + fine_.capacity() * 4 +
                         g_.parent.capacity() * 4 + g_.kind.capacity();
  return std::move(g_);
}

}  // namespace

ExploredGraph explore(const core::Task& task, core::Simulator& sim, const core::policy::GridSpec& spec,
                      const std::vector<core::State>& starts, const ExploreOptions& options) {
  Explorer e(task, sim, spec, options);
  return e.run(starts);
}

core::State reconstruct(const core::Task& task, core::Simulator& sim, const ExploredGraph& g, std::uint32_t id,
                        double horizon) {
  std::vector<std::uint32_t> path{id};
  while (g.parent[path.back()] != path.back()) path.push_back(g.parent[path.back()]);
  std::size_t root = 0;
  while (g.roots[root] != path.back()) ++root;
  core::State s = g.root_states[root];
  SuccessorGenerator successors(task, sim, g.spec.dt, std::min(horizon, g.spec.deadline));
  PruneCounter prunes;
  Fields want, key;
  // Down the path: of each state's successors, the one whose key is the child's.
  for (std::size_t i = path.size() - 1; i-- > 0;) {
    g.keys.key(path[i], want);
    bool found = false;
    core::State next;
    successors.generate(s, prunes, [&](const Label& label, const core::State& succ) {
      if (found) return;
      const bool goal = core::policy::goal_reached(sim, succ, g.spec.goal_reading, arrival_of(label, s, succ));
      if (core::policy::key_of(g.spec, succ, goal, key) && key == want) {
        found = true;
        next = succ;
      }
    });
    if (!found) throw std::runtime_error("reconstruct: a state's first path does not lead to it again");
    s = std::move(next);
  }
  return s;
}

std::string label_name(const core::Task& task, const Label& label) {
  if (label.kind != Label::Kind::SNAP) return "wait";
  const std::string& name = core::snap_name(task, label.snap);
  if (label.snap.kind == core::Snap::Kind::ACTION) return name;
  if (label.snap.kind == core::Snap::Kind::END) return "end " + name;
  if (label.snap.open) return name + " [open]";
  std::ostringstream o;
  o.precision(17);
  o << name << " [" << label.snap.duration << "]";
  return o.str();
}

}  // namespace pddl::planner::universal
