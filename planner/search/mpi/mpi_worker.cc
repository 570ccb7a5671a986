#include "planner/search/mpi/mpi_worker.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>
#include <utility>

namespace pddl::planner::mpi {

namespace {

// A batch goes when it holds this many states, or after this many
// expansions: fewer, larger messages against a little latency.
constexpr int kBatchStates = 256;
constexpr int kFlushEvery = 16;

int rank_in(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int size_of(MPI_Comm comm) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

Ending ending_of(SearchStatus s) {
  switch (s) {
    case SearchStatus::TIME_LIMIT: return Ending::TIME_LIMIT;
    case SearchStatus::MEMORY_LIMIT: return Ending::MEMORY_LIMIT;
    case SearchStatus::INTERRUPTED: return Ending::INTERRUPTED;
    default: return Ending::OVER;
  }
}

}  // namespace

MpiWorker::MpiWorker(MPI_Comm comm, const core::Task& task, core::Simulator& sim, const TaskFacts& facts,
                     Heuristic& heuristic, const SearchOptions& options)
    : OwnerWorker(rank_in(comm), size_of(comm), task, sim, facts, heuristic, options), comm_(comm) {
  const auto n = static_cast<std::size_t>(workers_);
  outbox_.resize(n);
  outbox_states_.assign(n, 0);
  sent_to_.assign(n, 0);
  received_from_.assign(n, 0);
}

void MpiWorker::initialize() {
  // An invalid start is invalid on every rank.
  if (start_root()) flush_all();
}

void MpiWorker::send_away(int owner, const core::State& s, const Parent& from) {
  put_message(outbox_[static_cast<std::size_t>(owner)], HdaMessage{s, from});
  if (++outbox_states_[static_cast<std::size_t>(owner)] >= kBatchStates) flush(owner);
}

void MpiWorker::after_expand() {
  if (++since_flush_ >= kFlushEvery) flush_all();
}

void MpiWorker::offer_goal(StateId id, const core::State& s) {
  const double g = space_.node(id).g;
  if (g >= incumbent_) return;
  incumbent_ = goal_g_ = g;
  goal_id_ = id.value();
  goal_state_ = s;
  for (int r = 0; r < workers_; ++r)
    if (r != me_) send_value(r, INCUMBENT, g);
}

void MpiWorker::send(int to, Tag tag, std::vector<char> bytes) {
  request_bytes_.push_back(std::move(bytes));
  std::vector<char>& b = request_bytes_.back();
  requests_.emplace_back();
  MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_BYTE, to, tag, comm_, &requests_.back());
  ++sent_to_[static_cast<std::size_t>(to)];
}

void MpiWorker::flush(int to) {
  const auto t = static_cast<std::size_t>(to);
  if (outbox_states_[t] == 0) return;
  ++batches_sent_;  // counted before it can be received (the header)
  send(to, STATES, std::move(outbox_[t].bytes()));
  outbox_[t].bytes().clear();
  outbox_states_[t] = 0;
}

void MpiWorker::flush_all() {
  for (int r = 0; r < workers_; ++r) flush(r);
  since_flush_ = 0;
  reclaim_sends();
}

// Drops the bytes of the sends that have completed (the rest must stay).
void MpiWorker::reclaim_sends() {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < requests_.size(); ++i) {
    int complete = 0;
    MPI_Test(&requests_[i], &complete, MPI_STATUS_IGNORE);
    if (complete) continue;
    if (kept != i) {
      requests_[kept] = requests_[i];
      request_bytes_[kept] = std::move(request_bytes_[i]);
    }
    ++kept;
  }
  requests_.resize(kept);
  request_bytes_.resize(kept);
}

void MpiWorker::poll(bool working) {
  for (;;) {
    int arrived = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm_, &arrived, &st);
    if (!arrived) return;
    int size = 0;
    MPI_Get_count(&st, MPI_BYTE, &size);
    incoming_.resize(static_cast<std::size_t>(size));
    MPI_Recv(incoming_.data(), size, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, comm_, MPI_STATUS_IGNORE);
    ++received_from_[static_cast<std::size_t>(st.MPI_SOURCE)];
    handle(st.MPI_SOURCE, st.MPI_TAG, incoming_, working);
  }
}

void MpiWorker::handle(int from, int tag, const std::vector<char>& bytes, bool working) {
  WireReader in(bytes.data(), bytes.size());
  switch (tag) {
    case STATES: {
      ++batches_received_;
      if (!working) return;  // stopped: counted only
      HdaMessage m;
      while (!in.done()) {
        get_message(in, m);
        consider(m.state, m.from, false);
      }
      return;
    }
    case INCUMBENT: incumbent_ = std::min(incumbent_, in.get<double>()); return;
    case PROBE: {
      // Batches still in the outbox would be neither counted nor work.
      if (working) flush_all();
      const Counts c{in.get<std::int64_t>(), batches_sent_, batches_received_, working && !has_work()};
      send_value(0, REPLY, c);
      return;
    }
    case REPLY: answer(in.get<Counts>()); return;
    case DONE:
      done_ = true;
      ending_ = in.get<Ending>();
      return;
    case STOP: end_all(in.get<Ending>()); return;
    default: throw std::runtime_error("MPI search: a message with unknown tag " + std::to_string(tag) +
                                      " from rank " + std::to_string(from));
  }
}

void MpiWorker::start_wave() {
  wave_ = Counts{wave_.wave + 1, batches_sent_, batches_received_, 1};
  wave_open_ = true;
  wave_answers_ = 0;
  for (int r = 1; r < workers_; ++r) send_value(r, PROBE, wave_.wave);
  if (workers_ == 1) answer(Counts{wave_.wave, 0, 0, 1});  // no one else to ask
}

void MpiWorker::answer(const Counts& c) {
  if (done_ || !wave_open_ || c.wave != wave_.wave) return;
  wave_.sent += c.sent;
  wave_.received += c.received;
  wave_.idle = wave_.idle && c.idle;
  if (++wave_answers_ < (workers_ == 1 ? 1 : workers_ - 1)) return;
  wave_open_ = false;
  const bool quiet = wave_.idle && wave_.sent == wave_.received;
  if (quiet && last_wave_quiet_ && wave_.sent == last_wave_.sent && wave_.received == last_wave_.received) {
    end_all(Ending::OVER);  // two consecutive quiet waves, the same counts: over (the header)
    return;
  }
  last_wave_ = wave_;
  last_wave_quiet_ = quiet;
}

// Rank 0: DONE to every rank, once.
void MpiWorker::end_all(Ending how) {
  if (done_) return;
  done_ = true;
  ending_ = how;
  for (int r = 1; r < workers_; ++r) send_value(r, DONE, how);
}

SearchEngine::Step MpiWorker::step() {
  poll(true);
  if (done_) return Step::DONE;
  if (work_once()) {
    idle_spins_ = 0;
    return Step::CONTINUE;
  }
  // Idle: send what is waiting, let rank 0 ask whether all are, and give
  // the core to busy ranks after a few spins.
  flush_all();
  if (me_ == 0 && !wave_open_) start_wave();
  if (++idle_spins_ > 64) std::this_thread::sleep_for(std::chrono::microseconds(50));
  return Step::CONTINUE;
}

Ending MpiWorker::search_until_done() {
  begin();
  while (advance() == Step::CONTINUE) {
  }
  if (done_) return ending_;
  // Stopped here by a budget: result_.status says which.
  return wait_for_done(ending_of(result_.status));
}

Ending MpiWorker::wait_for_done(Ending mine) {
  if (me_ == 0) {
    end_all(mine);
  } else if (!done_) {
    send_value(0, STOP, mine);
  }
  while (!done_) {
    poll(false);
    if (!done_) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return ending_;
}

void MpiWorker::drain() {
  std::vector<std::int64_t> expected(sent_to_.size());
  MPI_Alltoall(sent_to_.data(), 1, MPI_INT64_T, expected.data(), 1, MPI_INT64_T, comm_);
  for (int r = 0; r < workers_; ++r) {
    const auto i = static_cast<std::size_t>(r);
    while (received_from_[i] < expected[i]) {
      MPI_Status st;
      MPI_Probe(r, MPI_ANY_TAG, comm_, &st);
      int size = 0;
      MPI_Get_count(&st, MPI_BYTE, &size);
      incoming_.resize(static_cast<std::size_t>(size));
      MPI_Recv(incoming_.data(), size, MPI_BYTE, r, st.MPI_TAG, comm_, MPI_STATUS_IGNORE);
      ++received_from_[i];
    }
  }
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  request_bytes_.clear();
}

}  // namespace pddl::planner::mpi
