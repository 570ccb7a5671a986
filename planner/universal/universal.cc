#include "planner/universal/universal.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "core/load/exit_codes.h"
#include "core/policy/state_json.h"
#include "core/task/tolerance.h"
#include "planner/universal/cost_to_go.h"
#include "planner/universal/explore.h"
#include "planner/universal/grid_spec.h"
#include "planner/universal/policy_query.h"
#include "planner/universal/table_build.h"

namespace pddl::planner::universal {

namespace {

using nlohmann::json;

std::size_t peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) / 1024;
}

// The initial state, then the initial state perturbed by each of the
// ';'-separated perturbations (extra starts).
std::vector<core::State> start_states(const core::Task& task, core::Simulator& sim, const std::string& starts,
                                      const core::policy::GridSpec& spec, std::string& error) {
  core::State s0 = sim.initial_state();
  const core::Outcome o = sim.start(s0);
  if (!o.ok()) {
    error = "the initial state is invalid: " + core::describe(task, o);
    return {};
  }
  std::vector<core::State> out{s0};
  std::stringstream in(starts);
  for (std::string item; std::getline(in, item, ';');) {
    if (item.empty()) continue;
    core::State s = s0;
    core::policy::apply_perturbation(core::policy::parse_perturbation(task, item), s);
    if (core::policy::clock_mismatch(spec, s) >= 0) {
      error = "--universal-starts '" + item + "': a clock fluent must equal its time";
      return {};
    }
    out.push_back(s);
  }
  return out;
}

// "0: start-engine, 0: accelerate, 1: accelerate, ..." along the table's decisions.
std::string plan_line(const core::Task& task, const ExploredGraph& g, const CostToGo& j, std::uint32_t root,
                      std::size_t& steps) {
  std::vector<std::uint32_t> states;
  const std::vector<std::uint32_t> labels = follow_decisions(g, j, root, &states);
  std::ostringstream o;
  core::policy::Fields key;
  steps = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == 0) continue;  // waiting
    g.keys.key(states[i], key);
    o << (steps++ ? ", " : "") << static_cast<double>(key[0]) * g.spec.dt << ": " << label_name(task, g.labels[labels[i]]);
  }
  return o.str();
}

json build_statistics(const ExploredGraph& g, const CostToGo& j, double table_seconds) {
  std::size_t live = 0;
  for (double c : j.cost) live += std::isfinite(c) ? 1 : 0;
  json roots = json::array();
  for (std::uint32_t r : g.roots) roots.push_back(std::isfinite(j.cost[r]) ? json(j.cost[r]) : json(nullptr));
  return {{"states", g.stats.states},           {"live_states", live},
          {"goal_states", g.stats.goal_states}, {"edges", g.stats.edges},
          {"merged", g.stats.merged},           {"generated", g.stats.generated},
          {"ruled_dead", g.stats.ruled_dead},
          {"ticks", g.stats.ticks},             {"explore_seconds", g.stats.seconds},
          {"solve_seconds", j.seconds},         {"table_seconds", table_seconds},
          {"graph_bytes", g.stats.graph_bytes}, {"peak_rss_mb", peak_rss_mb()},
          {"negative_increments", g.stats.negative_increment}, {"root_cost_to_go", roots}};
}

// After make_table(): the graph's edges are gone, its keys and statistics remain.
void print_report(std::ostream& err, const ExploredGraph& g, const CostToGo& j, const json& stats,
                  const core::policy::PolicyTable& t, const std::string& path) {
  err.precision(17);
  err << "[universal] " << g.stats.states << " states (" << stats["live_states"].get<std::size_t>()
      << " with a plan, " << g.stats.goal_states << " goal states), " << g.stats.edges << " transitions, "
      << g.stats.merged << " successors merged into a cell held by another state, " << g.stats.ruled_dead
      << " successors dead by a bound of the goal (not stored)\n";
  err << "[universal] explore " << g.stats.seconds << " s, solve " << j.seconds << " s, table "
      << stats["table_seconds"].get<double>() << " s; peak memory " << peak_rss_mb() << " MB (graph "
      << g.stats.graph_bytes / (1024 * 1024) << " MB, " << g.stats.graph_bytes / std::max<std::size_t>(1, g.stats.states)
      << " bytes a state)\n";
  err << "[universal] table " << path << ": " << t.size() << " entries (" << t.live_count() << " live, "
      << t.dead_count() << " dead), " << t.packer().words() << " key words, " << t.file_bytes() << " bytes\n";
  for (std::size_t r = 0; r < g.roots.size(); ++r) {
    const double c = j.cost[g.roots[r]];
    err << "[universal] start " << r << (r == 0 ? " (initial state)" : "") << ": cost to go "
        << (std::isfinite(c) ? std::to_string(c) : std::string("none: no goal is reachable")) << "\n";
  }
  const std::string plan = stats["plan"].get<std::string>();
  if (!plan.empty()) err << "[universal] the table's plan from the initial state: " << plan << "\n";
}

int build(const core::Task& task, const TaskFacts& facts, const SearchOptions& so, const UniversalOptions& opt,
          bool quiet, json* out_json, std::ostream& err) {
  const auto reading = so.wait_for_goal ? core::policy::GoalReading::ANY : core::policy::GoalReading::AT_HAPPENING;
  const core::policy::GridSpec spec = make_grid_spec(task, facts, so.dt, so.precision, reading);
  core::SimOptions sim_options;
  sim_options.ordering = core::Ordering::SEQUENTIAL;
  sim_options.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  sim_options.integration.atol = core::tol::kPlannerAdaptiveRtol;
  core::Simulator sim(task, sim_options);
  std::string error;
  std::vector<core::State> starts;
  try {
    starts = start_states(task, sim, opt.starts, spec, error);
  } catch (const core::policy::PolicyError& e) {
    error = std::string("--universal-starts: ") + e.what();
  }
  if (starts.empty()) {
    err << "planner: " << error << '\n';
    return EXIT_INPUT;
  }
  if (!quiet) {
    err << "[universal] dt " << spec.dt << " s, grid " << (so.precision > 0 ? so.precision : kDefaultPrecision)
        << " in each fluent's units, goal deadline " << spec.deadline << " s, " << spec.fluents.size()
        << " key fluents, " << spec.clocks.size() << " clocks (keyed by the tick), " << starts.size() << " starts\n";
    for (const core::policy::DeadBound& b : spec.dead_bounds) {
      err << "[universal] dead bound: the goal needs " << b.name << (b.upper ? " <= " : " >= ") << b.bound << ", "
          << b.name << " moves back at most " << b.rate << " a second\n";
    }
  }
  ExploreOptions eo;
  eo.horizon = so.horizon;
  eo.time_limit = so.time_limit;
  eo.memory_limit_mb = so.memory_limit_mb;
  if (!quiet) eo.progress = [&err](const std::string& line) { err << line << '\n'; };
  ExploredGraph g = explore(task, sim, spec, starts, eo);
  if (g.stats.stopped) {
    err << "planner: " << g.stats.stop_reason << " after " << g.stats.states
        << " states: the space is not fully explored, so no table is written\n";
    return g.stats.stop_reason == "time limit" ? EXIT_TIME_LIMIT : EXIT_MEMORY_LIMIT;
  }
  const CostToGo j = solve_cost_to_go(g);
  if (j.negative_cycle) {
    err << "planner: a cycle of negative metric increments at one instant: the optimum is unbounded; no table\n";
    return EXIT_UNSOLVABLE;
  }
  if (!opt.samples.out.empty()) {
    const std::size_t n = write_samples(task, sim, g, j, opt.samples, so.horizon, err);
    if (!quiet) err << "[universal] " << n << " perturbed starts written to " << opt.samples.out << "\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  json stats = build_statistics(g, j, 0.0);
  std::size_t plan_steps = 0;
  const std::string plan = plan_line(task, g, j, g.roots[0], plan_steps);
  const double root_cost = j.cost[g.roots[0]];
  core::policy::PolicyTable table = make_table(task, g, j, stats.dump());
  table.write(opt.table_out);
  stats["table_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats["table_entries"] = table.size();
  stats["table_bytes"] = table.file_bytes();
  stats["plan"] = plan;
  if (!quiet) print_report(err, g, j, stats, table, opt.table_out);
  if (out_json) (*out_json)["universal"] = stats;
  return std::isfinite(root_cost) ? EXIT_SOLVED : EXIT_UNSOLVABLE;
}

}  // namespace

int run_universal(const core::Task& task, const TaskFacts& facts, const SearchOptions& search,
                  const UniversalOptions& options, bool quiet, nlohmann::json* json, std::ostream& out,
                  std::ostream& err) {
  try {
    if (!options.table_out.empty()) return build(task, facts, search, options, quiet, json, err);
    return query_policy(task, facts, search, options, json, out, err);
  } catch (const core::policy::PolicyError& e) {
    err << "planner: " << e.what() << '\n';
    return EXIT_INPUT;
  }
}

}  // namespace pddl::planner::universal
