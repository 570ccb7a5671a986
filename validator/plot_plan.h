// From a checked plan to pictures and tables: the `--trace` CSV (every
// fluent at the trace resolution plus a row per discrete change) and the
// `--plot` SVG/PNG (chosen fluents against time, happenings as dashed lines,
// the first violation in red; the style of Figures 3 and 4 of the rover
// paper). Works on the TraceRecord that check_plan() fills when asked.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/task/task.h"
#include "validator/check.h"
#include "validator/trace.h"

namespace pddl::validator {

// Columns: time, happening (empty for samples), then one per fluent,
// named "(charge)", "(energy rover1)". Rows in time order.
void write_trace_csv(std::ostream& out, const core::Task& task, const CheckResult& result);

// The fluents to draw: those named in `wanted` ("charge" or "(charge)";
// unknown names are returned in `unknown`), or, when `wanted` is empty,
// every fluent whose value changes along the trace.
std::vector<Series> plot_series(const core::Task& task, const CheckResult& result,
                                const std::vector<std::string>& wanted,
                                std::vector<std::string>& unknown);

// Happenings of the plan and of the domain's events as markers (process
// switches, and events that fire more than 12 times, such as a control
// clock, are left out: they would crowd the picture), and the first
// violation as the red one.
PlotOptions plot_options(const CheckResult& result, const std::string& title);

}  // namespace pddl::validator
