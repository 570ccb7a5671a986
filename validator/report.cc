#include "validator/report.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "validator/trace.h"

namespace pddl::validator {
namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v ? number_or_null(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string render_text(const Report& report, bool verbose) {
  std::string text = report.valid ? "Plan valid\n" : "Plan invalid\n";
  if (report.metric) {
    text += "Metric";
    if (!report.metric_expression.empty()) text += " (" + report.metric_expression + ")";
    text += ": " + format_number(*report.metric) + "\n";
  }
  if (report.end_time) text += "End time: " + format_number(*report.end_time) + "\n";
  if (const std::optional<Violation>& v = report.first_violation) {
    const std::string when = format_number(v->time);
    text += "First violation at time " + when + ": " + v->what + "\n";
    if (!v->detail.empty()) text += "  " + v->detail + "\n";
    if (!v->hint.empty()) text += "  hint: " + v->hint + "\n";
    if (!v->state.empty()) {
      text += "State at time " + when + ":\n";
      for (const auto& [name, value] : v->state) {
        text += "  " + name + " = " + format_number(value) + "\n";
      }
    }
  } else if (!report.valid) {
    text += "(no violation was recorded)\n";
  }
  for (const std::string& w : report.warnings) text += "Warning: " + w + "\n";
  if (verbose && !report.happenings.empty()) {
    text += "Happenings:\n";
    for (const std::string& h : report.happenings) text += "  " + h + "\n";
  }
  return text;
}

nlohmann::json to_json(const Report& report) {
  nlohmann::json j;
  j["valid"] = report.valid;
  j["metric"] = number_or_null(report.metric);
  j["metric_expression"] = report.metric_expression;
  j["end_time"] = number_or_null(report.end_time);
  j["plan_file"] = report.plan_file;
  j["plan_dialect"] = report.plan_dialect;
  if (const std::optional<Violation>& v = report.first_violation) {
    nlohmann::json state = nlohmann::json::array();
    for (const auto& [name, value] : v->state) {
      state.push_back({{"name", name}, {"value", number_or_null(value)}});
    }
    j["first_violation"] = {{"what", v->what},
                            {"kind", v->kind},
                            {"subject", v->subject},
                            {"time", number_or_null(v->time)},
                            {"detail", v->detail},
                            {"lhs", number_or_null(v->lhs)},
                            {"op", v->op},
                            {"rhs", number_or_null(v->rhs)},
                            {"hint", v->hint},
                            {"state", std::move(state)}};
  } else {
    j["first_violation"] = nullptr;
  }
  j["happenings"] = report.happenings;
  j["warnings"] = report.warnings;
  nlohmann::json settings = nlohmann::json::object();
  for (const auto& [name, value] : report.settings) settings[name] = value;
  j["settings"] = std::move(settings);
  return j;
}

}  // namespace pddl::validator
