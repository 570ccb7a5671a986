// One rank of the MPI search (mpi_search.h): HDA*'s worker (hda_worker.h)
// with ranks for threads. It owns the states whose key hash falls to it
// (OwnerWorker::owner_of over the ranks), with its own open list, search
// space, simulator and heuristic; a successor owned by another rank is
// serialised (mpi_wire.h) into that rank's batch, sent with MPI_Isend when
// the batch is full, every few expansions, and before the rank idles. A goal
// that improves the incumbent is sent to every rank; each prunes with the
// least incumbent it has heard of (a stale one only costs work).
//
// Termination (rank 0 asks, in waves). Every rank counts the state batches
// it has sent and taken in. Rank 0, when it is idle, reads its own counts
// and sends PROBE to every rank; a rank answers at once with its counts and
// whether it is idle (nothing open with f below its incumbent). Rank 0 ends
// the search when two consecutive waves both find every rank idle with
// sent == received, and the same sums in both. Why that is correct: counts
// only grow, so equal sums mean no rank's counts moved between its two
// answers; a rank idle at its first answer that takes in nothing stays
// idle (only a batch brings work: the incumbent only falls); so at the
// moment t of the last first-wave answer (before any second-wave answer)
// every rank is idle, everything sent by t was received by t (both sums
// are constant over those intervals, and equal), nothing is in flight, and
// nothing can start again. Conversely, once the search is over two waves
// succeed, so it ends. Incumbent, probe and answer messages need no
// counting: none of them creates work.
//
// Stops: a rank out of time or memory, interrupted, or failing sends STOP
// to rank 0 and keeps answering; rank 0 (or its own stop) sends DONE with
// the status to all, which ends every rank's loop. Messages of any kind
// still on their way are received afterwards (mpi_search.cc: every rank
// tells every other how many it sent it).
#pragma once

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "planner/search/hda_worker.h"
#include "planner/search/mpi/mpi_search.h"
#include "planner/search/mpi/mpi_wire.h"
#include "planner/search/owner_worker.h"

namespace pddl::planner::mpi {

class MpiWorker final : public OwnerWorker {
 public:
  MpiWorker(MPI_Comm comm, const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
            const SearchOptions& options);

  // begin/advance until this rank stops or hears DONE; if it stopped on its
  // own (a budget), it tells rank 0 and waits for DONE. Returns how the
  // search ended for all.
  Ending search_until_done();
  // After a stop or an error here: tell rank 0, answer until DONE comes.
  Ending wait_for_done(Ending mine);
  // Receives what the other ranks still sent this rank (see the header).
  void drain();

  double goal_cost() const { return goal_g_; }  // infinity: this rank found no goal
  std::int32_t goal_id() const { return goal_id_; }
  const core::State& goal_state() const { return goal_state_; }
  SearchResult result() { return end(); }

 private:
  enum Tag : int { STATES = 1, INCUMBENT, PROBE, REPLY, DONE, STOP };
  // A probe's answer: the counts of one rank.
  struct Counts {
    std::int64_t wave = 0;
    std::int64_t sent = 0;
    std::int64_t received = 0;
    std::int32_t idle = 0;
  };

  void initialize() override;
  Step step() override;
  void finish(bool) override {}

  double incumbent() const override { return incumbent_; }
  void send_away(int owner, const core::State& s, const Parent& from) override;
  void offer_goal(StateId id, const core::State& s) override;
  void after_expand() override;

  // Messages: every send is non-blocking and counted by destination.
  void send(int to, Tag tag, std::vector<char> bytes);
  template <class T>
  void send_value(int to, Tag tag, const T& v) {
    WireWriter w;
    w.put(v);
    send(to, tag, std::move(w.bytes()));
  }
  void flush(int to);
  void flush_all();
  void reclaim_sends();
  // Takes in every message that has arrived; `working`: batches are
  // searched (else, stopped, they are only counted).
  void poll(bool working);
  void handle(int from, int tag, const std::vector<char>& bytes, bool working);
  // Rank 0's waves.
  void start_wave();
  void answer(const Counts& c);
  void end_all(Ending how);

  MPI_Comm comm_;
  double incumbent_ = std::numeric_limits<double>::infinity();
  double goal_g_ = std::numeric_limits<double>::infinity();
  std::int32_t goal_id_ = -1;
  core::State goal_state_;

  std::vector<WireWriter> outbox_;     // by destination
  std::vector<int> outbox_states_;     // states in each
  std::int64_t batches_sent_ = 0;      // state batches (the termination counts)
  std::int64_t batches_received_ = 0;
  std::vector<std::int64_t> sent_to_;  // messages of every kind (drain())
  std::vector<std::int64_t> received_from_;
  std::vector<MPI_Request> requests_;  // sends in progress, with their bytes
  std::vector<std::vector<char>> request_bytes_;
  std::vector<char> incoming_;
  int since_flush_ = 0;
  int idle_spins_ = 0;

  bool done_ = false;
  Ending ending_ = Ending::OVER;
  // Rank 0: the wave in progress and the last one completed.
  bool wave_open_ = false;
  int wave_answers_ = 0;
  Counts wave_;
  Counts last_wave_;
  bool last_wave_quiet_ = false;
};

}  // namespace pddl::planner::mpi
