// The bytes between MPI ranks (planner/search/mpi/mpi_wire.h): a successor
// written and read back is the same state with the same Parent, several in
// one batch, and a short batch is an error rather than a wrong state.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/search/mpi/mpi_wire.h"

namespace pddl::planner::mpi {
namespace {

HdaMessage sample(int k) {
  HdaMessage m;
  m.state.atoms = {true, false, k % 2 == 0, true, false};
  m.state.values = {1.5 * k, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e300};
  m.state.time = 12.25 + k;
  m.state.running.push_back(core::RunningAction{core::DurativeId(3), 1.0, 2.5, 0.5, true, false, true});
  m.state.next_timed_effect = 7;
  m.state.fired_now = {core::EventId(1), core::EventId(4)};
  m.state.snapped_now = {1u << 30 | 2u};
  m.state.fired_before_snaps = 2;
  m.from.g = 3.75 * k;
  m.from.parent = 41 + k;
  m.from.parent_thread = 2;
  m.from.label.kind = Label::Kind::SNAP;
  m.from.label.snap = core::Snap::start(core::DurativeId(3), 2.5);
  m.from.label.at = 11.0;
  m.from.ends_now = true;
  return m;
}

// == on State treats NaN as unequal: compare it apart.
void expect_same(const HdaMessage& a, const HdaMessage& b) {
  EXPECT_EQ(a.state.atoms, b.state.atoms);
  ASSERT_EQ(a.state.values.size(), b.state.values.size());
  for (std::size_t i = 0; i < a.state.values.size(); ++i) {
    if (std::isnan(a.state.values[i])) {
      EXPECT_TRUE(std::isnan(b.state.values[i]));
    } else {
      EXPECT_EQ(a.state.values[i], b.state.values[i]);
    }
  }
  EXPECT_EQ(a.state.time, b.state.time);
  EXPECT_EQ(a.state.running, b.state.running);
  EXPECT_EQ(a.state.next_timed_effect, b.state.next_timed_effect);
  EXPECT_EQ(a.state.fired_now, b.state.fired_now);
  EXPECT_EQ(a.state.snapped_now, b.state.snapped_now);
  EXPECT_EQ(a.state.fired_before_snaps, b.state.fired_before_snaps);
  EXPECT_EQ(a.from.g, b.from.g);
  EXPECT_EQ(a.from.parent, b.from.parent);
  EXPECT_EQ(a.from.parent_thread, b.from.parent_thread);
  EXPECT_EQ(a.from.label.kind, b.from.label.kind);
  EXPECT_EQ(a.from.label.snap, b.from.label.snap);
  EXPECT_EQ(a.from.label.at, b.from.label.at);
  EXPECT_EQ(a.from.ends_now, b.from.ends_now);
}

TEST(MpiWire, ABatchOfSuccessorsReadsBackAsWritten) {
  WireWriter w;
  for (int k = 0; k < 3; ++k) put_message(w, sample(k));
  WireReader r(w.bytes().data(), w.bytes().size());
  for (int k = 0; k < 3; ++k) {
    HdaMessage m;
    get_message(r, m);
    expect_same(sample(k), m);
  }
  EXPECT_TRUE(r.done());
}

TEST(MpiWire, AShortBatchIsAnError) {
  WireWriter w;
  put_message(w, sample(1));
  WireReader r(w.bytes().data(), w.bytes().size() - 1);
  HdaMessage m;
  EXPECT_THROW(get_message(r, m), std::runtime_error);
}

}  // namespace
}  // namespace pddl::planner::mpi
