#include "planner/search/mpi/mpi_wire.h"

namespace pddl::planner::mpi {

void put_state(WireWriter& w, const core::State& s) {
  // Atoms a byte each: a state is sent once, and the key packing that
  // would make them bits lives in the registry (state_registry.h).
  w.put(static_cast<std::uint32_t>(s.atoms.size()));
  for (bool a : s.atoms) w.put(static_cast<std::uint8_t>(a));
  w.put_vector(s.values);
  w.put(s.time);
  w.put_vector(s.running);
  w.put(s.next_timed_effect);
  w.put_vector(s.fired_now);
  w.put_vector(s.snapped_now);
  w.put(s.fired_before_snaps);
}

void get_state(WireReader& r, core::State& s) {
  s.atoms.resize(r.get<std::uint32_t>());
  for (std::size_t i = 0; i < s.atoms.size(); ++i) s.atoms[i] = r.get<std::uint8_t>() != 0;
  r.get_vector(s.values);
  s.time = r.get<double>();
  r.get_vector(s.running);
  s.next_timed_effect = r.get<std::uint32_t>();
  r.get_vector(s.fired_now);
  r.get_vector(s.snapped_now);
  s.fired_before_snaps = r.get<std::uint32_t>();
}

void put_message(WireWriter& w, const HdaMessage& m) {
  put_state(w, m.state);
  w.put(m.from);
}

void get_message(WireReader& r, HdaMessage& m) {
  get_state(r, m.state);
  m.from = r.get<Parent>();
}

}  // namespace pddl::planner::mpi
