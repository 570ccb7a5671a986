#include "validator/step_limits.h"

#include <algorithm>
#include <sstream>

namespace pddl::validator {

namespace {

std::string readable(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

double replay_length(const Plan& plan, const CheckOptions& options) {
  double end = 0.0;
  for (const PlanStep& s : plan.steps) end = std::max(end, s.time + s.duration.value_or(0.0));
  if (options.use_end_time && plan.end_time) end = std::max(end, *plan.end_time);
  return end + options.wait;
}

std::string step_size_error(const Plan& plan, const CheckOptions& options) {
  const double length = replay_length(plan, options);
  auto too_many = [&](const char* option, double step, double cap, const char* what) -> std::string {
    if (step <= 0 || length / step <= cap) return "";
    return std::string(option) + " " + readable(step) + " over the plan's " + readable(length) +
           " s is " + readable(length / step) + " " + what + ", more than " + readable(cap) +
           "; give a larger " + option;
  };
  std::string why = too_many("--step", options.step, kMaxChecks, "checks");
  if (why.empty()) why = too_many("--discretise", options.discretise, kMaxChecks, "steps");
  if (why.empty() && options.record_trace) {
    why = too_many("--trace-step", options.trace_step, kMaxTraceSamples, "samples");
  }
  return why;
}

}  // namespace pddl::validator
