// A plan as read from a file: timed steps naming ground actions, before any
// domain is consulted. The plan reader (plan_reader.h) fills it from any of
// the dialects planners write; the validator resolves the names against the
// grounded task and replays the steps.
//
// Nothing here knows which names are actions. ENHSP's console logs list the
// processes and events it saw alongside the actions it chose (`(move)`,
// `(idle)` in a "Found Plan:" section), so the validator, which has the
// domain, drops the steps that name processes or events.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parser/ast.h"

namespace pddl::validator {

// Names recorded in Plan::dialect.
inline constexpr std::string_view DIALECT_VAL = "val";                // 0.5: (a x) [2]
inline constexpr std::string_view DIALECT_SEQUENTIAL = "sequential";  // (a x), no times
inline constexpr std::string_view DIALECT_ENHSP = "enhsp";            // -----waiting---- [t], @PlanEND
inline constexpr std::string_view DIALECT_ENHSP_LOG = "enhsp-log";    // console log, "Found Plan:"
inline constexpr std::string_view DIALECT_UPMURPHI = "upmurphi";      // UPMurphi/DiNo: ( a x), ; --Plan
inline constexpr std::string_view DIALECT_NYX = "nyx";                // 0.000:<TAB>a<TAB>[0.0]

struct PlanStep {
  double time = 0.0;
  // Lower-case "name arg1 arg2", single spaces, no parentheses.
  std::string action;
  // The `[d]` of a durative action. Nyx writes `[0.0]` after every
  // instantaneous action; the reader drops that zero so it does not read as a
  // zero-length durative action.
  std::optional<double> duration;
  ast::SourceLocation loc;
  bool operator==(const PlanStep&) const = default;
};

struct Plan {
  std::vector<PlanStep> steps;  // in file order (the validator orders by time)
  // False for an untimed sequential plan; its steps get times 0, 1, 2, ...
  bool timed = true;
  // Where the plan says time stops: ENHSP's `t: @PlanEND`, or the target of
  // its last `-----waiting---- [t]` line. The goal is checked there.
  std::optional<double> end_time;
  // `; t: @PlanEND` (a comment, so VAL ignores it), as our planner writes it
  // when the goal holds only after waiting past the last step: the plan
  // declares that time passes to t before the goal is checked. Used without
  // --end-time; VAL checks the goal at the last step instead.
  std::optional<double> declared_end;
  std::string dialect;  // one of the DIALECT_* names
  // `t: [event] (name args)` lines: events a plan's author expects to fire.
  // Not steps to execute; kept so that a report can compare them.
  std::vector<PlanStep> annotated_events;
};

}  // namespace pddl::validator
