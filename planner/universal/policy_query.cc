#include "planner/universal/policy_query.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "core/load/exit_codes.h"
#include "core/policy/lookup.h"
#include "core/policy/state_json.h"
#include "core/policy/table_json.h"
#include "core/task/tolerance.h"
#include "planner/heuristics/heuristic.h"

namespace pddl::planner::universal {

namespace {

using core::policy::PolicyError;
using nlohmann::json;

core::SimOptions planner_sim_options() {
  core::SimOptions o;
  o.ordering = core::Ordering::SEQUENTIAL;
  o.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  o.integration.atol = core::tol::kPlannerAdaptiveRtol;
  return o;
}

// --delta / --precision given on the command line must be the table's.
void check_grid(const core::policy::PolicyTable& t, const UniversalOptions& opt) {
  if (opt.delta_given > 0.0 && opt.delta_given != t.spec.dt) {
    throw PolicyError("the table was built with --delta " + std::to_string(t.spec.dt) + ", not " +
                      std::to_string(opt.delta_given));
  }
  for (const core::policy::FluentGrid& f : t.spec.fluents) {
    if (opt.precision_given > 0.0 && opt.precision_given != f.precision) {
      throw PolicyError("the table was built with --precision " + std::to_string(f.precision) + " for '" + f.name +
                        "', not " + std::to_string(opt.precision_given));
    }
  }
}

json read_state_json(const std::string& text) {
  try {
    if (!text.empty() && text[0] == '{') return json::parse(text);
    std::ifstream f(text);
    if (!f) throw PolicyError("--state: cannot read " + text);
    return json::parse(f);
  } catch (const json::exception& e) {
    throw PolicyError(std::string("--state: not JSON: ") + e.what());
  }
}

// The state named by --state, on top of the initial state; a clock it does
// not name follows its time.
core::State state_named(const core::Task& task, const core::policy::GridSpec& spec, core::Simulator& sim,
                        const json& j) {
  core::State s0 = sim.initial_state();
  if (!sim.start(s0).ok()) throw PolicyError("the initial state is invalid");
  core::State s = core::policy::state_from_json(task, j, s0);
  for (const core::policy::ClockFluent& c : spec.clocks) {
    if (!j.contains("fluents") || !j["fluents"].contains(c.name)) s.values[c.var.index()] = c.initial + c.rate * s.time;
  }
  return s;
}

void print_header(std::ostream& out, const core::policy::PolicyTable& t) {
  out << "table: domain " << t.domain_name << ", problem " << t.problem_name << ", dt " << t.spec.dt
      << " s, goal deadline " << t.spec.deadline << " s, " << t.size() << " entries (" << t.live_count()
      << " live, " << t.dead_count() << " dead)\n";
}

int verify(const core::Task& task, const TaskFacts& facts, const SearchOptions& so, const core::State& s,
           const core::policy::LookupResult& r, json* out_json, std::ostream& out) {
  std::string why_not;
  const SearchResult b = blind_search_from(task, facts, s, so, why_not);
  if (!why_not.empty()) {
    out << "verify: cannot search from this state: " << why_not << "\n";
    return EXIT_INPUT;
  }
  const bool solved = b.status == SearchStatus::SOLVED;
  const bool exhausted = b.status == SearchStatus::UNSOLVABLE || b.status == SearchStatus::INITIAL_STATE_INVALID;
  const double table = r.found() ? r.entry.cost : std::nan("");
  bool agree = false;
  if (solved) agree = std::fabs(b.cost - table) <= 1e-6 * std::max(1.0, std::fabs(b.cost));
  if (exhausted) agree = r.found() && !std::isfinite(table);
  out.precision(17);
  out << "verify: blind A* from this state: " << to_string(b.status);
  if (solved) out << ", cost " << b.cost;
  out << " (" << b.stats.expanded << " expanded, " << b.stats.search_seconds << " s); the table "
      << (agree ? "agrees" : "DISAGREES") << "\n";
  if (out_json) {
    (*out_json)["verify"] = {{"status", to_string(b.status)}, {"agree", agree}, {"expanded", b.stats.expanded}};
    if (solved) (*out_json)["verify"]["cost"] = b.cost;
  }
  return agree ? EXIT_SOLVED : EXIT_PLAN_INVALID;
}

}  // namespace

SearchResult blind_search_from(const core::Task& task, const TaskFacts& facts, const core::State& state,
                               const SearchOptions& search, std::string& why_not) {
  if (!state.running.empty() || !task.timed_effects.empty()) {
    why_not = "durative actions run or timed effects are pending";
  } else if (state.time != 0.0 && !facts.shift.enabled) {
    why_not = "the task may read the absolute time (time shift off: " + facts.shift.why_not + ")";
  }
  if (!why_not.empty()) return {};
  // The state as the initial state of a copy: nothing reads the time, so
  // starting the clock fluents where they are is the same system.
  core::Task rebased = task;
  rebased.initial_atoms = state.atoms;
  rebased.initial_values = state.values;
  SearchOptions so = search;
  so.mode = SearchMode::OPTIMAL;  // A* to the proven optimum, not the anytime default
  so.horizon = search.horizon - state.time;
  so.progress = nullptr;
  const TaskFacts f = analyse_task(rebased, {so.horizon, facts.options.dominance});
  core::Simulator sim(rebased, planner_sim_options());
  BlindHeuristic blind;
  return planner::search(rebased, sim, f, blind, so);
}

int query_policy(const core::Task& task, const TaskFacts& facts, const SearchOptions& so,
                 const UniversalOptions& opt, json* out_json, std::ostream& out, std::ostream& err) {
  const core::policy::PolicyTable t = core::policy::PolicyTable::read(opt.policy_in);
  const core::policy::PolicyLookup lookup(t, task);
  check_grid(t, opt);
  print_header(out, t);
  if (!opt.export_out.empty()) {
    std::ofstream f(opt.export_out);
    core::policy::export_json_lines(t, f, opt.export_limit);
    if (!f) throw PolicyError("cannot write " + opt.export_out);
  }
  if (opt.state.empty()) return EXIT_SOLVED;
  core::Simulator sim(task, planner_sim_options());
  const core::State s = state_named(task, t.spec, sim, read_state_json(opt.state));
  const bool goal = core::policy::goal_reached(sim, s, t.spec.goal_reading, core::policy::Arrival::START);
  const core::policy::LookupResult r = lookup.look_up(s, goal, true);
  out << core::policy::describe(lookup, r);
  if (out_json) {
    (*out_json)["lookup"] = {{"found", r.found()}, {"note", r.note}, {"max_offset_cells", r.max_offset_cells}};
    if (r.found()) {
      (*out_json)["lookup"]["decision"] = lookup.decision_name(r.entry.decision);
      (*out_json)["lookup"]["cost_to_go"] = std::isfinite(r.entry.cost) ? json(r.entry.cost) : json(nullptr);
    }
  }
  (void)err;
  if (opt.verify) return verify(task, facts, so, s, r, out_json, out);
  return r.found() && !r.dead() ? EXIT_SOLVED : EXIT_UNSOLVABLE;
}

}  // namespace pddl::planner::universal
