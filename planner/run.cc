#include "planner/run.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "core/load/exit_codes.h"
#include "core/load/load.h"
#include "core/task/tolerance.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/heuristic.h"
#include "planner/output/plan_report.h"
#include "planner/output/plan_writer.h"

namespace pddl::planner {

namespace {

void print_statistics(std::ostream& err, const SearchResult& r, double dt) {
  const SearchStatistics& s = r.stats;
  err << "[search] dt " << dt << " s: " << to_string(r.status) << (r.optimal ? " (optimal)" : "")
      << "; expanded " << s.expanded << ", generated " << s.generated << ", stored "
      << s.stored_states << ", dominated " << s.dominated << ", dead ends " << s.dead_ends << "\n";
  err << "[search] " << s.search_seconds << " s, peak memory " << s.peak_rss_kb / 1024 << " MB, "
      << "registry " << s.registry_bytes / 1024 << " KB";
  if (s.stored_states > 0) err << " (" << s.registry_bytes / s.stored_states << " bytes a stored state)";
  err << "\n";
  if (s.omission_probability > 0.0) {
    err << "[search] hash compaction: the chance that two different states were merged is at most "
        << s.omission_probability << "; the optimality claim holds only if none were\n";
  }
  err << "[search] time-shift dominance: "
      << (s.time_shift ? std::string("on") : "off (" + s.time_shift_off + ")") << "\n";
  if (r.negative_increments) {
    err << "[search] the metric decreased along some transition: searched the whole space "
           "within the horizon (branch and bound)\n";
  }
}

nlohmann::json statistics_json(const SearchResult& r) {
  const SearchStatistics& s = r.stats;
  nlohmann::json j = {{"status", to_string(r.status)},       {"optimal", r.optimal},
                      {"expanded", s.expanded},              {"generated", s.generated},
                      {"evaluated", s.evaluated},            {"stored", s.stored_states},
                      {"dominated", s.dominated},            {"dead_ends", s.dead_ends},
                      {"search_seconds", s.search_seconds},  {"peak_rss_kb", s.peak_rss_kb},
                      {"registry_bytes", s.registry_bytes},  {"negative_increments", r.negative_increments},
                      {"time_shift", s.time_shift},          {"omission_probability", s.omission_probability}};
  if (r.status == SearchStatus::SOLVED) {
    j["cost"] = r.cost;
    j["metric"] = r.metric;
    j["end_time"] = r.end_time;
  }
  nlohmann::json reasons = nlohmann::json::array();
  for (const auto& [count, why] : s.prune_reasons) reasons.push_back({{"count", count}, {"reason", why}});
  j["pruned"] = reasons;
  return j;
}

void print_no_plan(std::ostream& err, const SearchResult& r, const SearchOptions& so) {
  err << "planner: no plan within the horizon of " << so.horizon << " s at dt " << so.dt
      << " s (every reachable state was explored)\n";
  std::size_t shown = 0;
  for (const auto& [count, why] : r.stats.prune_reasons) {
    if (shown++ == 3) break;
    err << "planner:   " << count << " successors cut: " << why << '\n';
  }
  if (!so.wait_for_goal) {
    err << "planner: the goal must hold at a happening, as VAL checks it; --wait-for-goal "
           "also accepts a goal that processes reach after the last action\n";
  }
}

// The exit code of a search that found no plan, with its message.
int report_failure(std::ostream& err, const SearchResult& r, const SearchOptions& so) {
  switch (r.status) {
    case SearchStatus::TIME_LIMIT: err << "planner: time limit reached\n"; return EXIT_TIME_LIMIT;
    case SearchStatus::MEMORY_LIMIT: err << "planner: memory limit reached\n"; return EXIT_MEMORY_LIMIT;
    case SearchStatus::INITIAL_STATE_INVALID:
      err << "planner: the initial state is invalid: " << r.initial_violation << '\n';
      return EXIT_UNSOLVABLE;
    default: print_no_plan(err, r, so); return EXIT_UNSOLVABLE;
  }
}

// One search at step so.dt; nullopt for an unknown heuristic name.
std::optional<SearchResult> search_round(const core::Task& task, const TaskFacts& facts, const RunOptions& opt,
                                         const SearchOptions& so, const std::string& hname, nlohmann::json& jr,
                                         std::ostream& err) {
  core::SimOptions sim_options;
  sim_options.ordering = core::Ordering::SEQUENTIAL;
  // Looser than the validator's error control (core/task/tolerance.h).
  sim_options.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  sim_options.integration.atol = core::tol::kPlannerAdaptiveRtol;
  core::Simulator sim(task, sim_options);
  HeuristicOptions ho{so.dt, so.horizon, !task.metric || task.metric->minimize};
  std::unique_ptr<Heuristic> h = make_heuristic(hname, task, facts, ho);
  if (!h) {
    err << "planner: unknown heuristic '" << hname << "' (auto, blind, trr, progress, goal-count)\n";
    return std::nullopt;
  }
  if (!opt.quiet) {
    err << "[search] " << (opt.satisficing ? "greedy best-first" : "A*") << " with " << h->name() << ", dt "
        << so.dt << " s, horizon " << so.horizon << " s; metric increments "
        << (facts.metric_nonnegative ? "proven non-negative" : "not proven non-negative, checked on every transition")
        << "\n";
  }
  SearchResult r = search(task, sim, facts, *h, so);
  if (!opt.quiet) print_statistics(err, r, so.dt);
  jr = statistics_json(r);
  jr["dt"] = so.dt;
  jr["heuristic"] = h->name();
  return r;
}

// The written plan replayed in continuous time, in VAL's reading.
bool check_plan(const core::Task& task, const RunOptions& opt, const SearchOptions& so, const SearchResult& r,
                std::vector<WrittenStep>& steps, nlohmann::json& jr, std::ostream& err) {
  core::SimOptions vo;
  vo.ordering = core::Ordering::VAL;
  vo.scan_step = opt.validate_scan;
  // With --wait-for-goal the goal is checked at the plan's end time, as
  // `validate --end-time` does; otherwise at the last happening (VAL).
  const double end = so.wait_for_goal ? r.end_time : std::numeric_limits<double>::quiet_NaN();
  core::ReplayResult check =
      fit_to_val(task, steps, vo, opt.epsilon, 20 * (static_cast<int>(steps.size()) + 1), end);
  const bool valid = check.valid();
  std::string why = !check.outcome.ok() ? core::describe(task, check.outcome)
                    : check.goal_reached ? "" : "the goal does not hold after the last step";
  jr["validation"] = {{"valid", valid}, {"metric", check.metric}, {"message", why}};
  if (!opt.quiet) {
    err << "[check] continuous-time replay (VAL reading, exact/adaptive integration): "
        << (valid ? "plan valid" : "plan INVALID: " + why) << ", metric " << check.metric << '\n';
  }
  return valid;
}

void write_outputs(const core::Task& task, const TaskFacts& facts, const RunOptions& opt, const SearchOptions& so,
                   const SearchResult& r, const std::vector<WrittenStep>& steps, nlohmann::json& jr,
                   std::ostream& out, std::ostream& err) {
  jr["plan"] = nlohmann::json::array();
  for (const WrittenStep& w : steps) {
    nlohmann::json js = {{"time", w.time}, {"action", w.name}};
    if (w.duration) js["duration"] = *w.duration;
    jr["plan"].push_back(js);
  }
  const int decimals = time_decimals(opt.epsilon);
  write_plan(out, steps, decimals);
  if (so.wait_for_goal) {
    out << "; the goal holds at t=" << r.end_time << " after waiting (validate --end-time " << r.end_time << ")\n";
  }
  if (!opt.plan_out.empty()) {
    std::ofstream f(opt.plan_out);
    write_plan(f, steps, decimals);
    if (!f) err << "planner: cannot write " << opt.plan_out << '\n';
  }
  if (opt.report) {
    core::SimOptions vo;
    vo.ordering = core::Ordering::VAL;
    vo.scan_step = opt.validate_scan;
    print_plan_report(out, make_plan_report(task, to_resolved(steps), vo, opt.epsilon, so.dt,
                                            facts.bounds.clock_rate));
  }
}

// Search, write for VAL, check; with --refine, halve dt while the check
// fails. Returns the exit code.
int plan(const core::Task& task, const TaskFacts& facts, const RunOptions& opt, nlohmann::json& json,
         std::ostream& out, std::ostream& err) {
  SearchOptions so = opt.search;
  so.mode = opt.satisficing ? SearchMode::SATISFICING : SearchMode::OPTIMAL;
  if (!opt.quiet) so.progress = [&err](const std::string& line) { err << line << '\n'; };
  const std::string hname = !opt.heuristic.empty() ? opt.heuristic : (opt.satisficing ? "goal-count" : "auto");
  for (int round = 0; round <= opt.refine; ++round) {
    nlohmann::json jr;
    std::optional<SearchResult> r = search_round(task, facts, opt, so, hname, jr, err);
    if (!r) return EXIT_USAGE;
    if (r->status != SearchStatus::SOLVED) {
      json["rounds"].push_back(jr);
      return report_failure(err, *r, so);
    }
    std::vector<WrittenStep> steps = schedule_for_val(task, r->plan, opt.epsilon);
    const bool valid = opt.no_validate || check_plan(task, opt, so, *r, steps, jr, err);
    if (!valid && round < opt.refine) {
      json["rounds"].push_back(jr);
      so.dt /= 2;
      err << "[refine] searching again with dt " << so.dt << " s\n";
      continue;
    }
    write_outputs(task, facts, opt, so, *r, steps, jr, out, err);
    json["rounds"].push_back(jr);
    return valid ? EXIT_SOLVED : EXIT_PLAN_INVALID;
  }
  return EXIT_UNSOLVABLE;
}

}  // namespace

int run(const RunOptions& opt, std::ostream& out, std::ostream& err) {
  DiagnosticSink sink(opt.strict);
  core::LoadOptions lo;
  lo.strict = opt.strict;
  lo.external_path = opt.external_path;
  if (opt.parse_only) {
    auto summary = core::parse_summary(opt.domain, opt.problem, lo, sink);
    sink.print(err);
    if (!summary) return EXIT_INPUT;
    out << core::to_string(*summary) << '\n';
    return EXIT_SOLVED;
  }
  core::LoadStats ls;
  std::optional<core::Task> loaded = core::load_task(opt.domain, opt.problem, lo, sink, &ls);
  sink.print(err);
  if (!loaded) return EXIT_INPUT;
  const core::Task& task = *loaded;
  if (!opt.quiet) {
    err << "[ground] " << task.actions.size() << " actions, " << task.durative_actions.size()
        << " durative actions, " << task.processes.size() << " processes, " << task.events.size()
        << " events, " << task.atom_names.size() << " atoms, " << task.numvar_names.size()
        << " fluents (parse " << ls.parse_seconds << " s, ground " << ls.grounding.seconds << " s)\n";
  }
  // Everything the planner proves about the task, once for every round.
  const TaskFacts facts = analyse_task(task, {opt.search.horizon, !opt.no_dominance});
  const std::vector<std::string> facts_lines = explain(task, facts);
  if (opt.explain) {
    for (const std::string& line : facts_lines) err << "[facts] " << line << '\n';
  }
  nlohmann::json json = {{"domain", opt.domain}, {"problem", opt.problem}, {"rounds", nlohmann::json::array()},
                         {"facts", facts_lines}};
  // A universal plan (--universal) or a query of one (--policy) instead of a plan.
  const int code = opt.universal.wanted()
                       ? universal::run_universal(task, facts, opt.search, opt.universal, opt.quiet, &json, out, err)
                       : plan(task, facts, opt, json, out, err);
  if (!opt.json_out.empty()) {
    json["exit_code"] = code;
    std::ofstream f(opt.json_out);
    f << json.dump(2) << '\n';
    if (!f) err << "planner: cannot write " << opt.json_out << '\n';
  }
  return code;
}

}  // namespace pddl::planner
