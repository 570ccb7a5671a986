// libFuzzer target for the validator's replay: the input is plan text,
// checked against one small fixed PDDL+ task (a tank with a valve, a
// durative pump, a heater whose flow is not polynomial, and two events), so
// that every plan the reader accepts goes through name resolution,
// happenings, event cascades, integration and crossing location. The first
// byte picks the ordering and the integrator. No input may crash, hang or
// trip a sanitizer.
//
// Plans are bounded as validate bounds them (step_limits.h), and tighter:
// at most 1000 s of replay and 200 steps, so that one run stays well under
// libFuzzer's timeout; longer replays are the time limit's business.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "core/ground/grounder.h"
#include "core/typecheck/typecheck.h"
#include "parser/parse.h"
#include "validator/check.h"
#include "validator/plan_reader.h"
#include "validator/step_limits.h"

namespace {

constexpr std::string_view kDomain = R"(
(define (domain fuzz-tank)
  (:requirements :fluents :durative-actions :continuous-effects :negative-preconditions
                 :processes :events)
  (:predicates (open) (spilled) (heating))
  (:functions (level) (temp) (capacity))
  (:action open-valve :parameters () :precondition (and (not (open)) (not (spilled))) :effect (open))
  (:action close-valve :parameters () :precondition (open) :effect (not (open)))
  (:action heat :parameters () :precondition (not (heating)) :effect (heating))
  (:durative-action pump
    :parameters ()
    :duration (and (>= ?duration 0) (<= ?duration 50))
    :condition (and (at start (not (spilled))) (over all (<= (level) (capacity))))
    :effect (and (at start (increase (level) 1)) (increase (level) (* #t 2))
                 (at end (decrease (level) 0.5))))
  (:process fill :parameters () :precondition (open) :effect (increase (level) (* #t 1.5)))
  (:process warm :parameters () :precondition (heating)
    :effect (increase (temp) (* #t (* 0.1 (- 100 (temp))))))
  (:process evaporate :parameters () :precondition (and (heating) (> (level) 1))
    :effect (decrease (level) (* #t (* 0.01 (^ (temp) 0.5)))))
  (:event overflow :parameters () :precondition (and (open) (>= (level) (capacity)))
    :effect (and (not (open)) (spilled)))
  (:event boil :parameters () :precondition (and (heating) (>= (temp) 90))
    :effect (not (heating))))
)";

constexpr std::string_view kProblem = R"(
(define (problem fuzz-tank-1)
  (:domain fuzz-tank)
  (:init (= (level) 0) (= (temp) 20) (= (capacity) 30))
  (:goal (and (>= (level) 10) (not (spilled))))
  (:metric minimize (total-time)))
)";

const pddl::core::Task& task() {
  static const pddl::core::Task t = [] {
    pddl::DiagnosticSink sink;
    pddl::ast::File d = pddl::parse_text(kDomain, "fuzz-domain.pddl", sink);
    pddl::ast::File p = pddl::parse_text(kProblem, "fuzz-problem.pddl", sink);
    if (sink.has_errors() || d.domains.empty() || p.problems.empty()) std::abort();
    pddl::core::SymbolTable symbols = pddl::core::typecheck(d.domains[0], &p.problems[0], sink);
    pddl::core::GroundOptions options;
    options.use_environment = false;
    std::optional<pddl::core::Task> grounded =
        pddl::core::ground(d.domains[0], p.problems[0], symbols, options, sink);
    if (!grounded || sink.has_errors()) std::abort();
    return std::move(*grounded);
  }();
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  pddl::DiagnosticSink sink;
  std::optional<pddl::validator::Plan> plan = pddl::validator::read_plan(text, "fuzz.plan", sink);
  if (!plan || plan->steps.size() > 200) return 0;
  pddl::validator::CheckOptions options;
  options.ordering = (mode & 1) ? pddl::core::Ordering::SEQUENTIAL : pddl::core::Ordering::VAL;
  static constexpr pddl::core::IntegratorKind kinds[] = {
      pddl::core::IntegratorKind::AUTO, pddl::core::IntegratorKind::EXACT,
      pddl::core::IntegratorKind::DORMAND_PRINCE, pddl::core::IntegratorKind::RK4};
  options.integrator = kinds[(mode >> 1) & 3];
  options.record_trace = (mode & 8) != 0;
  options.use_end_time = (mode & 16) != 0;
  options.check_initial_events = (mode & 32) == 0;
  if (!pddl::validator::step_size_error(*plan, options).empty()) return 0;
  if (pddl::validator::replay_length(*plan, options) > 1000.0) return 0;
  pddl::DiagnosticSink check_sink;
  pddl::validator::CheckResult r = pddl::validator::check_plan(task(), *plan, options, check_sink);
  if (r.exit_code != 0 && r.exit_code != 7) std::abort();  // the only two verdicts
  return 0;
}
