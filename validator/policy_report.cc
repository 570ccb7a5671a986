#include "validator/policy_report.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>

#include "core/load/exit_codes.h"
#include "core/policy/state_json.h"

namespace pddl::validator {

namespace {

using nlohmann::json;

const char* const kColours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};

// "d -2.25, v -1.5": a sample line's "perturbation" object, changes that are not 0.
std::string change_text(const json& j) {
  std::ostringstream o;
  o << std::setprecision(4);
  for (const auto& [name, v] : j.items()) {
    if (!v.is_number() || v.get<double>() == 0.0) continue;
    o << (o.tellp() > 0 ? ", " : "") << name << " " << (v.get<double>() > 0 ? "+" : "") << v.get<double>();
  }
  return o.str();
}

// Every line's "state", over the initial state (a whole state names every
// member), and its "perturbation" as text.
void read_starts(const core::Task& task, const std::string& path, ClosedLoopOptions& o) {
  std::ifstream in(path);
  if (!in) throw core::policy::PolicyError("--starts: cannot read " + path);
  core::Simulator sim(task);
  const core::State base = sim.initial_state();
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      o.starts.push_back(core::policy::state_from_json(task, j.at("state"), base));
      o.start_labels.push_back(j.contains("perturbation") ? change_text(j["perturbation"]) : "");
    } catch (const json::exception& e) {
      throw core::policy::PolicyError(path + ":" + std::to_string(n) + ": " + e.what());
    }
  }
}

ClosedLoopOptions loop_options(const core::Task& task, const PolicyArgs& a, core::SimOptions sim) {
  // (Samples of time passing for the plot are added by ClosedLoop.)
  ClosedLoopOptions o;
  sim.ordering = core::Ordering::VAL;
  o.sim = sim;
  if (!a.perturb.empty()) o.perturb = core::policy::parse_perturbation(task, a.perturb);
  if (!a.ranges.empty()) o.ranges = core::policy::parse_ranges(task, a.ranges);
  if (a.random > 0 && o.ranges.empty()) throw core::policy::PolicyError("--random needs --perturb-range");
  o.random = a.random;
  o.seed = a.seed;
  if (a.perturb_at == "random") {
    o.perturb_at = -1.0;
  } else {
    try {
      o.perturb_at = std::stod(a.perturb_at);
    } catch (const std::exception&) {
      throw core::policy::PolicyError("--perturb-at: '" + a.perturb_at + "' is neither a time nor 'random'");
    }
    if (o.perturb_at < 0.0) throw core::policy::PolicyError("--perturb-at must not be negative");
  }
  o.cost_tolerance = a.cost_tolerance;
  if (!a.starts.empty()) read_starts(task, a.starts, o);
  return o;
}

std::string cost_text(double c) {
  if (std::isnan(c)) return "-";
  if (!std::isfinite(c)) return "none";
  std::ostringstream o;
  o << std::setprecision(12) << c;
  return o.str();
}

void print_run(std::ostream& out, std::size_t i, const ClosedLoopRun& r, double tolerance) {
  out << "run " << i << ": " << r.start << ": ";
  if (r.start_invalid) {
    out << r.message << " (no claim)\n";
    return;
  }
  if (!r.start_in_table) {
    out << "start outside the table (no claim); " << to_string(r.outcome) << "\n";
    return;
  }
  out << "table cost to go " << cost_text(r.table_cost) << "; " << to_string(r.outcome);
  if (r.outcome == RunOutcome::GOAL) out << " at t=" << r.end_time << ", paid " << cost_text(r.cost);
  out << (r.agrees(tolerance) ? "; agrees" : "; DISAGREES");
  if (r.boundary) out << " (a comparison on its exact boundary, failed by rounding)";
  if (r.neighbour_lookups > 0) out << " (" << r.neighbour_lookups << " lookups across a cell border)";
  out << "\n";
  if (!r.message.empty() && r.outcome != RunOutcome::GOAL && r.outcome != RunOutcome::NO_PLAN) {
    out << "  " << r.message << "\n";
  }
}

json run_json(const core::Task& task, const ClosedLoopRun& r, double tolerance) {
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"start", r.start},
          {"perturbation", r.perturbation},
          {"start_time", r.start_time},
          {"start_state", core::policy::state_to_json(task, r.start_state)},
          {"in_table", r.start_in_table},
          {"start_invalid", r.start_invalid},
          {"table_cost_to_go", r.start_in_table ? num(r.table_cost) : json(nullptr)},
          {"table_says_plan", r.start_in_table && std::isfinite(r.table_cost)},
          {"outcome", to_string(r.outcome)},
          {"goal_reached", r.outcome == RunOutcome::GOAL},
          {"cost", num(r.cost)},
          {"end_time", r.end_time},
          {"agrees", r.agrees(tolerance)},
          {"message", r.message},
          {"boundary", r.boundary},
          {"decisions", r.decisions},
          {"neighbour_lookups", r.neighbour_lookups},
          {"max_offset_cells", r.max_offset_cells}};
}

// "from t=9: d -2.25, v -1.5, charge -37.4; cost to go 1106.7, paid 1106.7"
std::string legend(const ClosedLoopRun& r) {
  std::ostringstream o;
  o << std::setprecision(4) << "from t=" << r.start_time << ": "
    << (r.perturbation.empty() ? std::string("the nominal state") : r.perturbation) << "; cost to go "
    << cost_text(r.table_cost) << ", paid " << cost_text(r.cost) << " (" << to_string(r.outcome) << ")";
  return o.str();
}

}  // namespace

void write_runs_svg(std::ostream& out, const core::Task& task, const std::vector<ClosedLoopRun>& runs,
                    const std::vector<std::string>& fluents, const std::string& title) {
  // One series per fluent over every run, for the axes; the lines are drawn per run.
  std::vector<Series> panels;
  std::vector<std::size_t> vars;
  for (const std::string& f : fluents) {
    for (std::size_t x = 0; x < task.numvar_names.size(); ++x) {
      if (task.numvar_names[x] != f) continue;
      Series s{f, {}, {}};
      for (const ClosedLoopRun& r : runs) {
        for (std::size_t k = 0; k < r.times.size(); ++k) {
          s.t.push_back(r.times[k]);
          s.y.push_back(r.values[k][x]);
        }
      }
      panels.push_back(s);
      vars.push_back(x);
    }
  }
  PlotOptions opt;
  opt.title = title;
  opt.time_label = "time (s)";
  const PlotGeometry geo(panels, opt);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << opt.width << "\" height=\"" << geo.height() + 16 * static_cast<double>(runs.size()) + 8 << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" << opt.margin_left
      << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" << title << "</text>\n";
  const double left = opt.margin_left, right = opt.width - opt.margin_right;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const double top = geo.panel_top(p), bottom = top + opt.panel_height;
    out << "<text x=\"" << left << "\" y=\"" << top - 6 << "\" font-weight=\"bold\">" << panels[p].name << "</text>\n"
        << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << right - left << "\" height=\""
        << opt.panel_height << "\" fill=\"none\" stroke=\"#888\"/>\n";
    for (double v : geo.value_axis(p).ticks) {
      out << "<text x=\"" << left - 6 << "\" y=\"" << geo.y_of(p, v) + 4 << "\" text-anchor=\"end\">"
          << format_number(v) << "</text>\n";
    }
    for (double t : geo.time_axis().ticks) {
      out << "<line x1=\"" << geo.x_of(t) << "\" y1=\"" << bottom << "\" x2=\"" << geo.x_of(t) << "\" y2=\""
          << bottom + 4 << "\" stroke=\"#888\"/>\n";
      if (p + 1 == panels.size()) {
        out << "<text x=\"" << geo.x_of(t) << "\" y=\"" << bottom + 16 << "\" text-anchor=\"middle\">"
            << format_number(t) << "</text>\n";
      }
    }
    // The nominal run (black) last, on top of the others.
    for (std::size_t n = runs.size(); n-- > 0;) {
      const std::size_t i = (n + 1) % runs.size();
      const ClosedLoopRun& r = runs[i];
      out << "<polyline fill=\"none\" stroke-width=\"" << (i == 0 ? 2.5 : 1.5) << "\" stroke=\"" << kColours[i % 10]
          << "\" points=\"";
      for (std::size_t k = 0; k < r.times.size(); ++k) {
        out << geo.x_of(r.times[k]) << "," << geo.y_of(p, r.values[k][vars[p]]) << " ";
      }
      out << "\"/>\n";
      if (i > 0) {
        out << "<circle cx=\"" << geo.x_of(r.start_time) << "\" cy=\"" << geo.y_of(p, r.start_state.values[vars[p]])
            << "\" r=\"3\" fill=\"" << kColours[i % 10] << "\"/>\n";
      }
    }
  }
  out << "<text x=\"" << (left + right) / 2 << "\" y=\"" << geo.height() - 8 << "\" text-anchor=\"middle\">"
      << opt.time_label << "</text>\n";
  // The legend: one line per run, in its colour, under the plot.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out << "<text x=\"" << left << "\" y=\"" << geo.height() + 16 * static_cast<double>(i) + 10 << "\" fill=\""
        << kColours[i % 10] << "\">" << (i == 0 ? std::string("nominal run") : legend(runs[i])) << "</text>\n";
  }
  out << "</svg>\n";
}

int run_policy(const core::Task& task, const PolicyArgs& a, core::SimOptions sim, const std::string& json_out,
               const std::string& plot_out, const std::vector<std::string>& fluents, std::ostream& out,
               std::ostream& err) {
  try {
    const core::policy::PolicyTable table = core::policy::PolicyTable::read(a.table);
    const core::policy::PolicyLookup lookup(table, task);
    ClosedLoopOptions options = loop_options(task, a, sim);
    options.record = !plot_out.empty();
    ClosedLoop loop(task, lookup, options);
    const std::vector<ClosedLoopRun> runs = loop.run_all();
    std::size_t covered = 0, plans = 0, reached = 0, dead = 0, agree = 0, boundary = 0, invalid = 0;
    json jr = json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const ClosedLoopRun& r = runs[i];
      if (runs.size() <= 50 || !r.agrees(a.cost_tolerance)) print_run(out, i, r, a.cost_tolerance);
      covered += r.start_in_table;
      invalid += r.start_invalid;
      plans += r.start_in_table && std::isfinite(r.table_cost);
      reached += r.start_in_table && std::isfinite(r.table_cost) && r.outcome == RunOutcome::GOAL;
      dead += r.start_in_table && !std::isfinite(r.table_cost);
      agree += r.start_in_table && r.agrees(a.cost_tolerance);
      boundary += r.start_in_table && !r.agrees(a.cost_tolerance) && r.boundary;
      jr.push_back(run_json(task, r, a.cost_tolerance));
    }
    out << "closed loop: " << runs.size() << " runs, " << covered << " starts in the table (" << plans
        << " with a plan: goal reached in " << reached << "; " << dead << " with none), "
        << runs.size() - covered - invalid << " outside, " << invalid << " not states of the task (a global constraint "
        << "fails at the start); " << agree << " of " << covered << " agree with the table";
    if (boundary > 0) out << " (" << boundary << " of the others failed a comparison on its exact boundary by rounding)";
    out << "\n";
    if (!json_out.empty()) {
      std::ofstream f(json_out);
      f << json{{"table", a.table}, {"runs", jr}, {"covered", covered}, {"agree", agree}, {"boundary", boundary}}.dump(1)
        << '\n';
      if (!f) err << "validate: cannot write " << json_out << '\n';
    }
    if (!plot_out.empty()) {
      std::vector<std::string> panels = fluents;
      if (panels.empty()) {
        for (const auto& f : table.spec.fluents) panels.push_back(f.name);
      }
      std::ofstream f(plot_out);
      const std::vector<ClosedLoopRun> shown(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(std::min(runs.size(), a.plot_runs)));
      write_runs_svg(f, task, shown, panels, "closed loop: " + table.problem_name + ", the table as controller");
      if (!f) err << "validate: cannot write " << plot_out << '\n';
    }
    return agree == covered ? EXIT_SOLVED : EXIT_PLAN_INVALID;
  } catch (const core::policy::PolicyError& e) {
    err << "validate: " << e.what() << '\n';
    return EXIT_INPUT;
  }
}

}  // namespace pddl::validator
