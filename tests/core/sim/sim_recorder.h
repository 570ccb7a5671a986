// A TraceSink that records what happened, for the simulator tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/sim/simulator.h"

namespace pddl::core::testing {

struct Recorder : TraceSink {
  struct Entry {
    Subject subject;
    std::int32_t index;
    double time;
  };
  std::vector<Entry> happenings;
  std::vector<double> samples;
  void on_sample(double t, const State&) override { samples.push_back(t); }
  void on_happening(Subject s, std::int32_t i, double t, const State&) override {
    happenings.push_back({s, i, t});
  }
  double first(Subject s, std::int32_t i) const {
    for (const Entry& e : happenings) {
      if (e.subject == s && e.index == i) return e.time;
    }
    return NAN;
  }
};

}  // namespace pddl::core::testing
