// The validator's verdict as data, and its two renderings: text a person
// reads on the terminal (`Plan valid` / `Plan invalid` and why), and the JSON
// file `--json` writes for scripts. The checker fills a Report; `validate`
// prints it. Keeping the verdict separate from its printing means a test can
// check what was found without parsing prose.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace pddl::validator {

struct Violation {
  // What was violated: "precondition of (accelerate car)", "invariant of
  // (drive car start end)", "duration constraint of ...", "goal", "horizon".
  std::string what;
  double time = 0.0;
  // By how much, with both sides: "v = 10.5 > v-max = 10".
  std::string detail;
  // The state at that moment: fluent (or atom, as 0/1) and value.
  std::vector<std::pair<std::string, double>> state;
  // For scripts and tests: the kind ("precondition", "invariant",
  // "global-constraint", "mutex", "goal", "unknown-action", ...; see
  // check.h) and the name of the action, event or constraint at fault.
  std::string kind = {};
  std::string subject = {};
  // The two sides of the failed comparison, when there is one.
  std::optional<double> lhs = {};
  std::string op = {};
  std::optional<double> rhs = {};
  // When the failed condition would hold a little later or earlier (events
  // of the same instant fire after its steps; a window missed by less than
  // the plan tolerance): what happens when, and a time that works.
  std::string hint = {};
};

struct Report {
  bool valid = false;
  std::optional<double> metric;  // the final value of the plan's metric, if any
  std::string metric_expression;  // e.g. "minimize (total-time)"; empty when none
  std::optional<Violation> first_violation;  // set when !valid, unless the input was bad
  // What happened, in order: "0: (accelerate car)", "5.0012: event (overheat)".
  std::vector<std::string> happenings;
  // Things worth knowing that do not invalidate the plan (steps of an ENHSP
  // log that name processes, a plan end before the last happening, ...).
  std::vector<std::string> warnings;
  std::string plan_file;
  std::string plan_dialect;
  std::optional<double> end_time;  // when the goal was checked
  // The options the plan was checked with, for the JSON report
  // ("step", "tolerance", "slack", "integrator", "end_time_used").
  std::vector<std::pair<std::string, std::string>> settings;
};

// "Plan valid\n..." or "Plan invalid\n..."; with `verbose` the happenings too.
std::string render_text(const Report& report, bool verbose = false);

// Every field; absent optionals are null. NaN and infinities become null too
// (JSON has no spelling for them).
nlohmann::json to_json(const Report& report);

}  // namespace pddl::validator
