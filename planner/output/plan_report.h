// A plan as a person reads it, like Tables 2 and 3 of Della Penna et al.:
// for each planning step, the value at its end of every fluent the plan
// moves (the rover's course length d, speed, charge, cost; clock-like fluents
// are left out, the step's time stands for them) and the rules that apply in
// it (the plan's actions, the events that fired, the processes that ran),
// then a summary of how the plan ends (duration, metric, how each fluent
// changed).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/sim/replay.h"
#include "core/sim/simulator.h"
#include "core/task/task.h"

namespace pddl::planner {

struct TimelineRow {
  double start = 0.0;
  std::vector<double> values;  // per PlanReport::columns, at the end of the row
  std::vector<std::string> rules;
};

struct PlanReport {
  std::vector<std::string> columns;  // fluents shown per row
  std::vector<TimelineRow> rows;
  double duration = 0.0;
  double metric = 0.0;
  struct Change {
    std::string fluent;
    double initial = 0.0, final = 0.0;
  };
  std::vector<Change> changes;  // fluents whose value changed
};

// Replays `plan` (VAL reading) and collects the report, one row per `step` s.
// clock_rate (analysis/task_bounds.h): the clock-like fluents get no column.
PlanReport make_plan_report(const core::Task& task, const std::vector<core::ResolvedStep>& plan,
                            const core::SimOptions& options, double same_instant, double step,
                            const std::vector<double>& clock_rate);

void print_plan_report(std::ostream& out, const PlanReport& report);

}  // namespace pddl::planner
