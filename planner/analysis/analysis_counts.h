// How often each analysis of a task has run in this process. The planner
// computes every fact about a task once per run (task_facts.h) and hands it
// to the search and the heuristics; these counters are how a test proves
// that nothing recomputes one behind its back. Statistics only: nothing
// reads them to decide anything, which is why a process-wide counter is
// acceptable here (relaxed atomics: exact in a single-threaded run).
#pragma once

#include <atomic>

namespace pddl::planner {

struct AnalysisCounts {
  std::atomic<int> constraint_box{0};
  std::atomic<int> clock_rates{0};
  std::atomic<int> exactly_one_groups{0};
  std::atomic<int> variable_roles{0};
  std::atomic<int> time_shift{0};
  std::atomic<int> safe_levels{0};
  std::atomic<int> progress_facts{0};
  std::atomic<int> metric_sign{0};
  std::atomic<int> task_facts{0};

  void reset() {
    for (std::atomic<int>* c : {&constraint_box, &clock_rates, &exactly_one_groups, &variable_roles, &time_shift,
                                &safe_levels, &progress_facts, &metric_sign, &task_facts}) {
      c->store(0);
    }
  }
};

AnalysisCounts& analysis_counts();

}  // namespace pddl::planner
