// A small task for the core/policy tests: a heater whose temperature rises
// while it is on, a clock, and a battery that only the constraints read.
#pragma once

#include <string>

#include "tests/core/ground/ground_test_util.h"

namespace pddl::core::policy::testing {

inline const char* kHeaterDomain = R"(
(define (domain heater)
  (:requirements :fluents :processes :events :negative-preconditions)
  (:predicates (on) (done))
  (:functions (temp) (clock) (battery) (threshold))
  (:constraint reserve :parameters () :condition (>= (battery) 0))
  (:action switch-on :parameters () :precondition (not (on)) :effect (on))
  (:action switch-off :parameters () :precondition (on) :effect (not (on)))
  (:action finish :parameters () :precondition (and (>= (temp) (threshold)) (not (on))) :effect (done))
  (:process time :parameters () :precondition () :effect (increase (clock) (* #t 1)))
  (:process heat :parameters () :precondition (on)
    :effect (and (increase (temp) (* #t 1)) (decrease (battery) (* #t 1))))
  (:event overheat :parameters () :precondition (>= (temp) 10) :effect (assign (temp) 0)))
)";

// `threshold` is a static fluent: the grounder folds it into finish's
// precondition, so only the compiled code tells two such problems apart.
inline std::string heater_problem(const std::string& name = "warm", const std::string& goal_temp = "3",
                                  const std::string& threshold = "3") {
  return "(define (problem " + name + ") (:domain heater)"
         "  (:init (= (temp) 0) (= (clock) 0) (= (battery) 50) (= (threshold) " + threshold + "))"
         "  (:goal (and (done) (>= (temp) " + goal_temp + ")))"
         "  (:metric minimize (total-time)))";
}

inline Task heater_task(const std::string& name = "warm", const std::string& goal_temp = "3",
                        const std::string& threshold = "3") {
  core::testing::Loaded l = core::testing::ground_text(kHeaterDomain, heater_problem(name, goal_temp, threshold));
  if (!l.task) throw std::runtime_error("the heater task does not ground");
  return std::move(*l.task);
}

// A grid over the heater: temp and battery keyed (battery with a safe
// level), clock keyed by the tick.
inline GridSpec heater_grid(const Task& task, double precision = 1e-3) {
  GridSpec g;
  g.dt = 1.0;
  g.deadline = 20.0;
  for (std::size_t a = 0; a < task.atom_names.size(); ++a) {
    g.atoms.emplace_back(static_cast<std::int32_t>(a));
    g.atom_names.push_back(task.atom_names[a]);
  }
  for (const Event& e : task.events) g.event_names.push_back(e.name);
  g.duration_precision = 1e-6;
  for (std::size_t x = 0; x < task.numvar_names.size(); ++x) {
    const std::string& n = task.numvar_names[x];
    const NumVarId id(static_cast<std::int32_t>(x));
    if (n == "clock") {
      g.clocks.push_back({n, id, 0.0, 1.0});
    } else if (n == "battery") {
      g.fluents.push_back({n, id, precision, true, true, 0.0, 1.0});
    } else {
      g.fluents.push_back({n, id, precision});
    }
  }
  return g;
}

}  // namespace pddl::core::policy::testing
