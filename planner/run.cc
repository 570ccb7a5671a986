#include "planner/run.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "core/load/exit_codes.h"
#include "core/load/load.h"
#include "core/load/output_file.h"
#include "core/load/run_limits.h"
#include "core/task/tolerance.h"
#include "planner/analysis/task_facts.h"
#include "planner/heuristics/heuristic.h"
#include "planner/output/plan_report.h"
#include "planner/output/plan_writer.h"

namespace pddl::planner {

namespace {

// C / L - 1 of a plan of cost C with a proven lower bound L: its cost is at
// most that fraction above the optimum.
double proven_gap(const SearchResult& r) {
  if (r.cost <= r.lower_bound + 1e-9) return 0.0;
  return r.lower_bound > 0.0 ? r.cost / r.lower_bound - 1.0 : std::numeric_limits<double>::infinity();
}

void print_statistics(std::ostream& err, const SearchResult& r, double dt, bool bounded) {
  const SearchStatistics& s = r.stats;
  err << "[search] dt " << dt << " s: " << to_string(r.status) << (r.optimal ? " (optimal)" : "");
  if (r.status == SearchStatus::SOLVED && !r.optimal && !std::isnan(r.lower_bound)) {
    err << " (not proven optimal: cost " << r.cost << ", the optimum is at least " << r.lower_bound << ")";
  }
  err << "; expanded " << s.expanded << ", generated " << s.generated << ", stored "
      << s.stored_states << ", dominated " << s.dominated << ", dead ends " << s.dead_ends << "\n";
  if (r.status == SearchStatus::SOLVED && !std::isnan(r.lower_bound)) {
    err << "[search] cost " << r.cost << ", lower bound " << r.lower_bound << ", gap " << 100.0 * proven_gap(r) << "%"
        << (r.optimal ? " (optimal)" : "") << "\n";
  }
  if (s.threads > 1 && bounded) {
    err << "[search] " << s.threads << " threads, weighted A* and A* (the counts above are their sums)\n";
  } else if (s.threads > 1) {
    err << "[search] HDA* on " << s.threads << " threads (the counts above are their sums)\n";
  }
  if (s.ranks > 1) {
    err << "[search] HDA* on " << s.ranks << " MPI ranks (the counts above are their sums; peak memory is the largest "
        << "rank's); expanded by rank:";
    for (std::int64_t e : s.expanded_by_rank) err << ' ' << e;
    err << "\n";
  }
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
    if (!std::isnan(r.lower_bound)) {
      j["lower_bound"] = r.lower_bound;
      if (std::isfinite(proven_gap(r))) j["gap"] = proven_gap(r);
    }
    if (s.plans_found > 0) j["plans_found"] = s.plans_found;
    j["threads"] = s.threads;
    if (s.threads > 1) j["expanded_by_thread"] = s.expanded_by_thread;
    j["ranks"] = s.ranks;
    if (s.ranks > 1) j["expanded_by_rank"] = s.expanded_by_rank;
    if (!std::isnan(s.first_plan_cost)) j["first_plan_cost"] = s.first_plan_cost;
    if (!std::isnan(s.first_plan_seconds)) j["first_plan_seconds"] = s.first_plan_seconds;
  }
  nlohmann::json reasons = nlohmann::json::array();
  for (const auto& [count, why] : s.prune_reasons) reasons.push_back({{"count", count}, {"reason", why}});
  j["pruned"] = reasons;
  return j;
}

bool stopped() { return core::stop_requested() != core::StopReason::NONE; }

// The search's own time budget: what is left of the run's deadline, less a
// tenth kept for checking and writing the plan it finds, so that a search
// that ends at its budget with a plan (anytime, branch and bound) has it
// checked and printed before the deadline stops the run.
double search_budget() {
  const double left = core::seconds_left();
  return std::isfinite(left) ? std::max(0.0, 0.9 * left) : left;
}

// A file the user asked for; false (with the message) if it was not written.
bool write_requested(std::ostream& err, const std::string& path,
                     const std::function<void(std::ostream&)>& fill) {
  std::string why = core::write_output_file(path, fill);
  if (!why.empty()) err << "planner: " << why << '\n';
  return why.empty();
}

// The run was stopped by a limit or a signal (core/load/run_limits.h): say
// so, print the best plan found so far if there is one (not checked in
// continuous time: the run has no time left for it), and return the code.
int report_stop(std::ostream& out, std::ostream& err, const core::Task& task, const SearchResult* r,
                const RunOptions& opt, const SearchOptions& so) {
  const core::StopReason why = core::stop_requested();
  err << "planner: " << core::describe_stop(why) << '\n';
  if (r != nullptr && r->status == SearchStatus::SOLVED) {
    err << "planner: the best plan found so far (cost " << r->cost
        << ", not proven optimal, not checked in continuous time):\n";
    const std::vector<WrittenStep> steps = schedule_for_val(task, r->plan, opt.epsilon, so.val_happenings);
    const std::optional<double> end =
        so.wait_for_goal ? plan_end_after_waiting(steps, r->end_time, opt.epsilon) : std::nullopt;
    write_plan(out, steps, time_decimals(opt.epsilon), end);
  }
  return core::exit_code(why);
}

// What the search minimises, as a person reads it.
std::string minimised(const core::Task& task) {
  if (!task.metric) return "total time (the problem states no metric; DiNo and UPMurphi do the same)";
  return std::string(task.metric->minimize ? "the metric" : "minus the metric (it is maximised)") +
         " of the problem's :metric";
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
    err << "planner: with --goal-at-last-step the goal must hold at a happening, as VAL checks it; "
           "without it, a goal that processes reach after the last action is a plan too\n";
  }
}

// The exit code of a search that found no plan, with its message.
int report_failure(std::ostream& err, const SearchResult& r, const SearchOptions& so) {
  switch (r.status) {
    case SearchStatus::TIME_LIMIT: err << "planner: time limit reached\n"; return EXIT_TIME_LIMIT;
    case SearchStatus::MEMORY_LIMIT: err << "planner: memory limit reached\n"; return EXIT_MEMORY_LIMIT;
    // planner-mpi: a signal that reached another rank first.
    case SearchStatus::INTERRUPTED: err << "planner: interrupted\n"; return EXIT_INTERRUPTED;
    case SearchStatus::INITIAL_STATE_INVALID:
      err << "planner: the initial state is invalid: " << r.initial_violation << '\n';
      if (r.initial_violation.rfind(core::to_string(core::Violation::EVENT_IN_INITIAL), 0) == 0) {
        err << "planner: VAL rejects a problem that enables an event in its initial state; "
               "--allow-initial-events fires it first, as ENHSP, Nyx and DiNo do\n";
      }
      return EXIT_UNSOLVABLE;
    default: print_no_plan(err, r, so); return EXIT_UNSOLVABLE;
  }
}

// The search that search() runs for these options, as a person reads it.
std::string search_name(const RunOptions& opt, const SearchOptions& so, const TaskFacts& facts) {
  if (opt.satisficing) return "greedy best-first";
  if (so.bound >= 0 && so.threads > 1 && facts.metric_nonnegative) {
    return std::string(opt.optimal ? "weighted A* to the bound" : "anytime weighted A* with a proven bound") +
           ", and A* proving the bound on a second thread";
  }
  if (so.bound >= 0) return opt.optimal ? "weighted A* to the bound" : "anytime weighted A* with a proven bound";
  if (so.distributed && facts.metric_nonnegative) return "HDA* (hash-distributed A*) on " + std::to_string(so.ranks) + " MPI ranks";
  if (so.distributed) return "A* on every MPI rank alike (HDA* needs metric increments proven non-negative)";
  if (so.threads > 1 && facts.metric_nonnegative) return "HDA* (hash-distributed A*) on " + std::to_string(so.threads) + " threads";
  if (so.threads > 1) return "A* on one thread (HDA* needs metric increments proven non-negative)";
  return opt.optimal ? "A*" : "anytime (A*, greedy first plan if A* takes long)";
}

// One search at step so.dt; nullopt for an unknown heuristic name.
std::optional<SearchResult> search_round(const core::Task& task, const TaskFacts& facts, const RunOptions& opt,
                                         const SearchOptions& so, const std::string& hname, nlohmann::json& jr,
                                         std::ostream& err) {
  core::SimOptions sim_options;
  sim_options.ordering = core::Ordering::SEQUENTIAL;
  sim_options.val_happenings = so.val_happenings;
  sim_options.over_all_at_end = true;
  // Looser than the validator's error control (core/task/tolerance.h).
  sim_options.integration.rtol = core::tol::kPlannerAdaptiveRtol;
  sim_options.integration.atol = core::tol::kPlannerAdaptiveRtol;
  sim_options.check_initial_events = !opt.allow_initial_events;
  core::Simulator sim(task, sim_options);
  HeuristicOptions ho{so.dt, so.horizon, !task.metric || task.metric->minimize};
  core::set_phase("heuristic set-up");
  std::unique_ptr<Heuristic> h = make_heuristic(hname, task, facts, ho);
  if (!h) {
    err << "planner: unknown heuristic '" << hname << "' (auto, blind, trr, progress, goal-count)\n";
    return std::nullopt;
  }
  if (stopped()) return SearchResult{};  // the caller reports the stop
  if (!opt.quiet) {
    err << "[search] minimising " << minimised(task) << "\n";
    err << "[search] " << search_name(opt, so, facts) << " with " << h->name() << ", dt "
        << so.dt << " s, horizon " << so.horizon << " s; metric increments "
        << (facts.metric_nonnegative ? "proven non-negative" : "not proven non-negative, checked on every transition")
        << "\n";
  }
  core::set_phase("search");
  SearchOptions threaded = so;  // HDA*: a heuristic for each further thread
  threaded.make_heuristic = [&] { return make_heuristic(hname, task, facts, ho); };
  SearchResult r = search(task, sim, facts, *h, threaded);
  if (!opt.quiet) print_statistics(err, r, so.dt, so.bound >= 0);
  // The search's own memory check (it counts the registry's next doubling)
  // is the run's memory limit too.
  if (r.status == SearchStatus::MEMORY_LIMIT) core::request_stop(core::StopReason::MEMORY_LIMIT);
  jr = statistics_json(r);
  jr["dt"] = so.dt;
  jr["heuristic"] = h->name();
  jr["minimised"] = minimised(task);
  return r;
}

// The written plan replayed in continuous time, in VAL's reading. A goal
// reached by waiting is checked at the plan's end, `end` (in: the search's
// goal time; out: the end that holds): the written steps sit up to a few
// epsilons after the search's instants, so the goal may come as much later.
bool check_plan(const core::Task& task, const RunOptions& opt, const SearchOptions& so, double& end,
                std::vector<WrittenStep>& steps, nlohmann::json& jr, std::ostream& err) {
  core::SimOptions vo;
  vo.ordering = core::Ordering::VAL;
  vo.scan_step = opt.validate_scan;
  vo.check_initial_events = !opt.allow_initial_events;
  if (!so.wait_for_goal) end = std::numeric_limits<double>::quiet_NaN();
  core::set_phase("plan check");
  const int moves = 20 * (static_cast<int>(steps.size()) + 1);
  core::ReplayResult check = fit_to_val(task, steps, vo, opt.epsilon, moves, end);
  double shift = 0.0;
  for (const WrittenStep& w : steps) shift = std::max(shift, w.time - w.instant);
  for (int k = 1; !check.valid() && check.outcome.ok() && so.wait_for_goal && k * opt.epsilon <= shift + opt.epsilon;
       ++k) {
    check = fit_to_val(task, steps, vo, opt.epsilon, moves, end + k * opt.epsilon);
    if (check.valid()) end += k * opt.epsilon;
  }
  const bool valid = check.valid();
  std::string why = !check.outcome.ok() ? core::describe(task, check.outcome)
                    : check.goal_reached ? "" : "the goal does not hold after the last step";
  jr["validation"] = {{"valid", valid}, {"metric", check.metric}, {"message", why}};
  if (!opt.quiet) {
    err << "[check] continuous-time replay (VAL reading, exact/adaptive integration): "
        << (valid ? "plan valid" : "plan INVALID: " + why);
    // No metric: the search minimised total time, which the end time is.
    if (task.metric) err << ", metric " << check.metric;
    else err << ", total time " << check.end_time;
    err << '\n';
  }
  return valid;
}

// Stdout, --plan-out, --report; false if --plan-out could not be written.
bool write_outputs(const core::Task& task, const TaskFacts& facts, const RunOptions& opt, const SearchOptions& so,
                   double goal_time, const std::vector<WrittenStep>& steps, nlohmann::json& jr,
                   std::ostream& out, std::ostream& err) {
  jr["plan"] = nlohmann::json::array();
  for (const WrittenStep& w : steps) {
    nlohmann::json js = {{"time", w.time}, {"action", w.name}};
    if (w.duration) js["duration"] = *w.duration;
    jr["plan"].push_back(js);
  }
  const int decimals = time_decimals(opt.epsilon);
  // Where the goal holds only after waiting past the last happening, the
  // plan says where it ends, in a comment that VAL skips.
  const std::optional<double> end =
      so.wait_for_goal ? plan_end_after_waiting(steps, goal_time, opt.epsilon) : std::nullopt;
  if (end) {
    jr["plan_end"] = *end;
    err << "[plan] the goal holds only after waiting until t=" << *end
        << ": the plan ends with '; t: @PlanEND', which `validate` reads; VAL checks the goal at the last step "
           "and rejects such a plan\n";
  }
  write_plan(out, steps, decimals, end);
  const bool written = opt.plan_out.empty() || write_requested(err, opt.plan_out, [&](std::ostream& f) {
                         write_plan(f, steps, decimals, end);
                       });
  if (opt.report) {
    core::set_phase("report");
    core::SimOptions vo;
    vo.ordering = core::Ordering::VAL;
    vo.scan_step = opt.validate_scan;
    vo.check_initial_events = !opt.allow_initial_events;
    print_plan_report(out, make_plan_report(task, to_resolved(steps), vo, opt.epsilon, so.dt,
                                            facts.bounds.clock_rate));
  }
  return written;
}

// Search, write for VAL, check; with --refine, halve dt while the check
// fails. Returns the exit code.
int plan(const core::Task& task, const TaskFacts& facts, const RunOptions& opt, nlohmann::json& json,
         std::ostream& out, std::ostream& err) {
  SearchOptions so = opt.search;
  so.mode = opt.satisficing ? SearchMode::SATISFICING : opt.optimal ? SearchMode::OPTIMAL : SearchMode::ANYTIME;
  // One write a line: the threads' lines (the HDA* first plan's, bounded_pair.h's) do not interleave.
  if (!opt.quiet) so.progress = [&err](const std::string& line) { err << (line + '\n'); };
  so.stop = []() -> std::optional<SearchStatus> {
    switch (core::stop_requested()) {
      case core::StopReason::NONE: return std::nullopt;
      case core::StopReason::TIME_LIMIT: return SearchStatus::TIME_LIMIT;
      case core::StopReason::MEMORY_LIMIT: return SearchStatus::MEMORY_LIMIT;
      case core::StopReason::SIGNAL: return SearchStatus::INTERRUPTED;
    }
    return std::nullopt;
  };
  const std::string hname = !opt.heuristic.empty() ? opt.heuristic : "auto";
  for (int round = 0; round <= opt.refine; ++round) {
    nlohmann::json jr;
    so.time_limit = search_budget();
    std::optional<SearchResult> r = search_round(task, facts, opt, so, hname, jr, err);
    if (!r) return EXIT_USAGE;
    if (stopped()) {
      json["rounds"].push_back(jr);
      return report_stop(out, err, task, &*r, opt, so);
    }
    if (r->status != SearchStatus::SOLVED) {
      json["rounds"].push_back(jr);
      return report_failure(err, *r, so);
    }
    std::vector<WrittenStep> steps = schedule_for_val(task, r->plan, opt.epsilon, so.val_happenings);
    double end = r->end_time;
    const bool valid = opt.no_validate || check_plan(task, opt, so, end, steps, jr, err);
    if (stopped()) {
      json["rounds"].push_back(jr);
      return report_stop(out, err, task, &*r, opt, so);
    }
    if (!valid && !so.val_happenings) {
      // Spreading same-instant steps for VAL changed what the search
      // verified: search again with each instant's steps one VAL happening,
      // written at one time [ValHappenings].
      json["rounds"].push_back(jr);
      so.val_happenings = true;
      --round;
      err << "[check] searching again with each instant's steps one VAL happening (no two interfering), "
             "so that the written plan needs no spreading\n";
      continue;
    }
    if (!valid && round < opt.refine) {
      json["rounds"].push_back(jr);
      so.dt /= 2;
      so.val_happenings = false;
      err << "[refine] searching again with dt " << so.dt << " s\n";
      continue;
    }
    const bool written = write_outputs(task, facts, opt, so, end, steps, jr, out, err);
    json["rounds"].push_back(jr);
    return !written ? EXIT_WRITE_FAILED : valid ? EXIT_SOLVED : EXIT_PLAN_INVALID;
  }
  return EXIT_UNSOLVABLE;
}

}  // namespace

int run(const RunOptions& opt, std::ostream& out, std::ostream& err) {
  DiagnosticSink sink(opt.strict);
  core::LoadOptions lo;
  lo.strict = opt.strict;
  lo.external_path = opt.external_path;
  lo.allow_external = !opt.no_external;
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
  if (stopped()) {
    err << "planner: " << core::describe_stop(core::stop_requested()) << " while loading\n";
    return core::exit_code(core::stop_requested());
  }
  if (!loaded) return EXIT_INPUT;
  const core::Task& task = *loaded;
  if (!opt.quiet) {
    err << "[ground] " << task.actions.size() << " actions, " << task.durative_actions.size()
        << " durative actions, " << task.processes.size() << " processes, " << task.events.size()
        << " events, " << task.atom_names.size() << " atoms, " << task.numvar_names.size()
        << " fluents (parse " << ls.parse_seconds << " s, ground " << ls.grounding.seconds << " s)\n";
  }
  // Everything the planner proves about the task, once for every round.
  core::set_phase("task analysis");
  const TaskFacts facts = analyse_task(task, {opt.search.horizon, !opt.no_dominance});
  const std::vector<std::string> facts_lines = explain(task, facts);
  if (opt.explain) {
    for (const std::string& line : facts_lines) err << "[facts] " << line << '\n';
  }
  nlohmann::json json = {{"domain", opt.domain}, {"problem", opt.problem}, {"rounds", nlohmann::json::array()},
                         {"facts", facts_lines}};
  // A universal plan (--universal) or a query of one (--policy) instead of a plan.
  int code = opt.universal.wanted()
                       ? universal::run_universal(task, facts, opt.search, opt.universal, opt.quiet, &json, out, err)
                       : plan(task, facts, opt, json, out, err);
  if (!opt.json_out.empty()) {
    core::set_phase("writing the JSON");
    json["exit_code"] = code;
    if (!write_requested(err, opt.json_out, [&](std::ostream& f) { f << json.dump(2) << '\n'; })) {
      code = EXIT_WRITE_FAILED;
    }
  }
  return code;
}

}  // namespace pddl::planner
