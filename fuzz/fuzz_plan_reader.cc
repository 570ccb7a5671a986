// libFuzzer target for the plan reader: any text must be read (or refused
// with located errors) without a crash, hang or sanitizer report, and a plan
// it accepts must be well formed: finite, non-negative times and durations,
// located steps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "validator/plan_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  pddl::DiagnosticSink sink;
  std::optional<pddl::validator::Plan> plan = pddl::validator::read_plan(text, "fuzz.plan", sink);
  if (!plan) {
    if (!sink.has_errors()) std::abort();  // refused without saying why
    return 0;
  }
  for (const pddl::validator::PlanStep& s : plan->steps) {
    if (!std::isfinite(s.time) || s.time < 0 || s.loc.line < 1) std::abort();
    if (s.duration && (!std::isfinite(*s.duration) || *s.duration < 0)) std::abort();
    if (s.action.empty()) std::abort();
  }
  return 0;
}
