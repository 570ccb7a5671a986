#include "planner/output/plan_report.h"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

namespace pddl::planner {

namespace {

class Collector final : public core::TraceSink {
 public:
  explicit Collector(const core::Task& task) : task_(task) {}

  void on_sample(double time, const core::State& state) override {
    samples_.push_back({time, state});
  }
  void on_happening(core::Subject subject, std::int32_t index, double time,
                    const core::State& state) override {
    std::string name;
    auto i = static_cast<std::size_t>(index);
    switch (subject) {
      case core::Subject::ACTION: name = task_.actions[i].name; break;
      case core::Subject::DURATIVE_START: name = "start " + task_.durative_actions[i].name; break;
      case core::Subject::DURATIVE_END: name = "end " + task_.durative_actions[i].name; break;
      case core::Subject::EVENT: name = "event " + task_.events[i].name; break;
      case core::Subject::TIMED_EFFECT: name = "timed effect"; break;
      default: return;  // process switches show as the processes of each row
    }
    happenings_.push_back({time, name});
    samples_.push_back({time, state});
  }

  struct Sample {
    double time;
    core::State state;
  };
  std::vector<std::pair<double, std::string>> happenings_;
  std::vector<Sample> samples_;

 private:
  const core::Task& task_;
};

}  // namespace

PlanReport make_plan_report(const core::Task& task, const std::vector<core::ResolvedStep>& plan,
                            const core::SimOptions& options, double same_instant, double step,
                            const std::vector<double>& clocks) {
  core::SimOptions o = options;
  o.trace_step = step / 2;
  Collector collector(task);
  core::ReplayResult r = core::replay(task, plan, o, same_instant, &collector);
  core::Simulator sim(task, o);

  PlanReport report;
  report.duration = r.end_time;
  report.metric = r.metric;
  auto rows = static_cast<std::size_t>(std::ceil(r.end_time / step - 1e-9));
  rows = std::max<std::size_t>(rows, 1);
  report.rows.resize(rows);
  for (std::size_t k = 0; k < rows; ++k) report.rows[k].start = static_cast<double>(k) * step;
  auto row_of = [&](double t) {
    auto k = static_cast<std::size_t>(std::max(0.0, std::floor(t / step + 1e-9)));
    return std::min(k, rows - 1);
  };
  for (const auto& [t, name] : collector.happenings_) report.rows[row_of(t)].rules.push_back(name);
  // Processes (other than those that always run) active at some sample in the row.
  for (const auto& sample : collector.samples_) {
    TimelineRow& row = report.rows[row_of(sample.time)];
    for (const core::Process& p : task.processes) {
      if (p.precondition.kind == core::Condition::Kind::TRUE) continue;
      if (!sim.holds(p.precondition, sample.state)) continue;
      if (std::find(row.rules.begin(), row.rules.end(), p.name) == row.rules.end()) {
        row.rules.push_back(p.name);
      }
    }
  }
  std::vector<std::size_t> shown;
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x) {
    double a = task.initial_values[x], b = r.final_state.values.empty() ? a : r.final_state.values[x];
    if (a != b) report.changes.push_back({task.numvar_names[x], a, b});
    // A column for every fluent that moves at some point (the rover's v and
    // a end where they started), except clock-like ones.
    bool moves = a != b;
    for (const auto& sample : collector.samples_) moves = moves || sample.state.values[x] != a;
    if (moves && std::isnan(clocks[x])) {
      shown.push_back(x);
      report.columns.push_back(task.numvar_names[x]);
    }
  }
  // Each row's values: the last sample at or before its end (the final
  // state for the last row).
  std::size_t next = 0;
  const core::State* last = nullptr;
  for (std::size_t k = 0; k < rows; ++k) {
    const double end = static_cast<double>(k + 1) * step;
    while (next < collector.samples_.size() && collector.samples_[next].time <= end + 1e-9) {
      last = &collector.samples_[next++].state;
    }
    const core::State* at = k + 1 == rows && !r.final_state.values.empty() ? &r.final_state : last;
    for (std::size_t x : shown) {
      report.rows[k].values.push_back(at ? at->values[x] : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return report;
}

void print_plan_report(std::ostream& out, const PlanReport& report) {
  char buf[128];
  out << "; step  ";
  for (const std::string& c : report.columns) {
    std::snprintf(buf, sizeof buf, " %11.11s", c.c_str());
    out << buf;
  }
  out << "   rules (values at the end of the step)\n";
  for (const TimelineRow& row : report.rows) {
    std::snprintf(buf, sizeof buf, "; %6.2f ", row.start);
    out << buf;
    for (double v : row.values) {
      std::snprintf(buf, sizeof buf, " %11.3f", v);
      out << buf;
    }
    out << "  ";
    for (std::size_t i = 0; i < row.rules.size(); ++i) out << (i ? ", " : " ") << row.rules[i];
    out << '\n';
  }
  std::snprintf(buf, sizeof buf, "; plan duration %.6f s, metric %.6f\n", report.duration, report.metric);
  out << buf;
  out << "; fluent          initial          final         change\n";
  for (const auto& c : report.changes) {
    std::snprintf(buf, sizeof buf, "; %-12s %14.6f %14.6f %14.6f\n", c.fluent.c_str(), c.initial,
                  c.final, c.final - c.initial);
    out << buf;
  }
}

}  // namespace pddl::planner
