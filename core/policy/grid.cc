#include "core/policy/grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pddl::core::policy {

bool goal_counts(GoalReading reading, Arrival arrival) {
  if (reading == GoalReading::ANY) return true;
  return arrival != Arrival::WAIT;
}

bool goal_reached(const Simulator& sim, const State& state, GoalReading reading, Arrival arrival) {
  for (const RunningAction& r : state.running) {
    if (r.open) return false;
  }
  return goal_counts(reading, arrival) && sim.goal_holds(state);
}

std::size_t GridSpec::field_count() const { return fired_field() + fired_words(); }

namespace {

// A cell index: exact for values that lie on the grid, the nearest cell
// centre otherwise (halves away from zero, whatever the sign).
std::int64_t cell_of(double value, double precision) { return std::llround(value / precision); }

bool is_safe(const FluentGrid& f, double value, double deadline, double time) {
  if (!f.has_safe_level) return false;
  const double margin = f.safe_rate * std::max(0.0, deadline - time);
  return f.higher_better ? value >= f.safe_bound + margin : value <= f.safe_bound - margin;
}

}  // namespace

bool key_of(const GridSpec& spec, const State& state, bool goal_reached, Fields& out) {
  if (state.running.size() > spec.running_slots) return false;
  out.assign(spec.field_count(), 0);
  out[0] = std::llround(state.time / spec.dt);
  out[1] = goal_reached ? 1 : 0;
  for (std::size_t i = 0; i < spec.atoms.size(); ++i) {
    if (state.atoms[spec.atoms[i].index()]) out[spec.atom_field() + i / 32] |= std::int64_t{1} << (i % 32);
  }
  out[spec.timed_field()] = state.next_timed_effect;
  out[spec.running_field()] = static_cast<std::int64_t>(state.running.size());
  for (std::size_t k = 0; k < state.running.size(); ++k) {
    const RunningAction& r = state.running[k];
    const std::size_t f = spec.running_field() + 1 + GridSpec::kSlotFields * k;
    const bool unbounded = !std::isfinite(r.duration);  // an open instance with no longest duration
    out[f] = r.action.value() + 1;
    out[f + 1] = (r.open ? 1 : 0) | (r.min_open ? 2 : 0) | (r.max_open ? 4 : 0) | (unbounded ? 8 : 0);
    out[f + 2] = unbounded ? 0 : cell_of(r.duration, spec.duration_precision);
    out[f + 3] = cell_of(state.time - r.start, spec.duration_precision);
    out[f + 4] = r.open ? cell_of(r.min_duration, spec.duration_precision) : 0;
  }
  for (std::size_t i = 0; i < spec.fluents.size(); ++i) {
    const FluentGrid& g = spec.fluents[i];
    const double v = state.values[g.var.index()];
    const std::size_t f = spec.fluent_field() + 2 * i;
    if (std::isnan(v)) {
      out[f] = static_cast<std::int64_t>(FluentStatus::UNDEFINED);
    } else if (is_safe(g, v, spec.deadline, state.time)) {
      out[f] = static_cast<std::int64_t>(FluentStatus::SAFE);
    } else {
      out[f + 1] = cell_of(v, g.precision);
    }
  }
  for (EventId e : state.fired_now) {
    const std::size_t i = e.index();
    out[spec.fired_field() + i / 32] |= std::int64_t{1} << (i % 32);
  }
  return true;
}

int clock_mismatch(const GridSpec& spec, const State& state) {
  for (std::size_t i = 0; i < spec.clocks.size(); ++i) {
    const ClockFluent& c = spec.clocks[i];
    const double expected = c.initial + c.rate * state.time;
    const double v = state.values[c.var.index()];
    if (!(std::fabs(v - expected) <= 1e-9 * std::max(1.0, std::fabs(expected)))) return static_cast<int>(i);
  }
  return -1;
}

int dead_bound_violated(const GridSpec& spec, const State& state) {
  for (std::size_t i = 0; i < spec.dead_bounds.size(); ++i) {
    const DeadBound& b = spec.dead_bounds[i];
    const double margin = b.rate * std::max(0.0, spec.deadline - state.time);
    const double v = state.values[b.var.index()];
    if (b.upper ? v > b.bound + margin : v < b.bound - margin) return static_cast<int>(i);
  }
  return -1;
}

std::string describe_dead_bound(const GridSpec& spec, int bound, const State& state) {
  const DeadBound& b = spec.dead_bounds[static_cast<std::size_t>(bound)];
  std::ostringstream o;
  o.precision(10);
  o << "no goal is reachable: every achiever of the goal needs " << b.name << (b.upper ? " <= " : " >= ") << b.bound
    << ", and " << b.name << " moves towards it at most " << b.rate << " a second; here " << b.name << " = "
    << state.values[b.var.index()] << " at t=" << state.time;
  return o.str();
}

std::vector<double> cell_offsets(const GridSpec& spec, const State& state) {
  std::vector<double> off(spec.fluents.size(), 0.0);
  for (std::size_t i = 0; i < spec.fluents.size(); ++i) {
    const FluentGrid& g = spec.fluents[i];
    const double v = state.values[g.var.index()];
    if (std::isnan(v) || is_safe(g, v, spec.deadline, state.time)) continue;
    const double d = v - cell_centre(g, cell_of(v, g.precision));
    // Rounding of the centre (cell * precision) is not being off the grid.
    off[i] = std::fabs(d) <= 1e-12 * std::max(1.0, std::fabs(v)) ? 0.0 : d;
  }
  return off;
}

std::string describe_key(const GridSpec& spec, const Fields& key) {
  std::ostringstream o;
  o.precision(10);
  o << "tick " << key[0] << " (t=" << static_cast<double>(key[0]) * spec.dt << ")";
  if (key[1] != 0) o << ", goal";
  o << ", atoms {";
  const char* sep = "";
  for (std::size_t i = 0; i < spec.atoms.size(); ++i) {
    if ((key[spec.atom_field() + i / 32] >> (i % 32)) & 1) {
      o << sep << spec.atom_names[i];
      sep = " ";
    }
  }
  o << "}";
  if (key[spec.timed_field()] != 0) o << ", timed effects applied " << key[spec.timed_field()];
  for (std::int64_t k = 0; k < key[spec.running_field()]; ++k) {
    const std::size_t f = spec.running_field() + 1 + GridSpec::kSlotFields * static_cast<std::size_t>(k);
    const double p = spec.duration_precision;
    o << ", running " << spec.durative_names[static_cast<std::size_t>(key[f] - 1)] << " [";
    if (key[f + 1] & 1) o << "open, at least " << static_cast<double>(key[f + 4]) * p << ", ";
    if (key[f + 1] & 8) o << "no longest"; else o << "at most " << static_cast<double>(key[f + 2]) * p;
    o << ", " << static_cast<double>(key[f + 3]) * p << " elapsed]";
  }
  for (std::size_t i = 0; i < spec.fluents.size(); ++i) {
    const std::size_t f = spec.fluent_field() + 2 * i;
    o << ", " << spec.fluents[i].name;
    switch (static_cast<FluentStatus>(key[f])) {
      case FluentStatus::SAFE: o << " safe"; break;
      case FluentStatus::UNDEFINED: o << " undefined"; break;
      case FluentStatus::VALUE:
        o << "=" << cell_centre(spec.fluents[i], key[f + 1]) << " (cell " << key[f + 1] << ")";
        break;
    }
  }
  sep = ", fired ";
  for (std::size_t i = 0; i < spec.event_names.size(); ++i) {
    if ((key[spec.fired_field() + i / 32] >> (i % 32)) & 1) {
      o << sep << spec.event_names[i];
      sep = " ";
    }
  }
  return o.str();
}

}  // namespace pddl::core::policy
