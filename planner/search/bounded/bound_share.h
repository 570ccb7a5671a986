// What the two threads of `--bound W --threads 2` (bounded_pair.h) tell each
// other: one looks for plans (weighted A*, best_first_bound.cc), the other
// proves the bound (A* pruned by the first one's plans). Written by one,
// read by the other at every step: plain atomics, no locks.
#pragma once

#include <atomic>
#include <limits>

namespace pddl::planner {

struct BoundShare {
  // The cheapest plan the finder has: the prover keeps no state with
  // g + h at or above it.
  std::atomic<double> incumbent{std::numeric_limits<double>::infinity()};
  // The prover's least f open: a lower bound on the optimum.
  std::atomic<double> proven{0.0};
  // The prover's open list reached the incumbent: nothing is cheaper.
  std::atomic<bool> incumbent_optimal{false};
  // Either one ended the search (a goal, the bound, a proof, a limit).
  std::atomic<bool> over{false};

  void offer(double cost) {
    double now = incumbent.load();
    while (cost < now && !incumbent.compare_exchange_weak(now, cost)) {
    }
  }
  void prove(double lower) {
    double now = proven.load();
    while (lower > now && !proven.compare_exchange_weak(now, lower)) {
    }
  }
};

}  // namespace pddl::planner
