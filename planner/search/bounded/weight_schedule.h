// [WeightSchedule] How the bounded search (best_first.h) shares its
// expansions between weighted A* (which finds plans) and the heap of g + h
// (which raises the proven lower bound), and with what weights.
//
// Weighted A* runs at two weights at once, 1 + max(2 w, 0.1) and
// 1 + max(2 w, 0.3) (one when they agree), each with its own heap over the
// same records, taking turns: both greedier than the bound w asks, since
// the bound is proven on the second heap, not by a weight. No one weight
// serves every journey (the rover, --bound 0.05, one core, 2026-12-25):
// after the first plan of 1444.4 on 100 m, 1.1 found nothing cheaper in
// 270 s where 1.3 found 1403.0 within 2 s; on 50 m 1.3 found 1409.97 at
// once and nothing cheaper in 590 s, where 1.1 came down to 1395.3. On
// 10 m, 1.01 found no plan in 100 s where 1.1 found one in 7 s.
//
// Weighted A* is quiet once it has gone as many of its own pops (both
// heaps') without a cheaper plan as it had made when it last found one, and
// at least `quiet_pops` and kPopsPerTick for each tick of that plan (a dive
// to a goal takes more pops on a longer plan: on the 100 m rover, whose
// plans last 1,800 ticks, the weight 1.3 found its first cheaper plan after
// more than 65,536 pops, on 10 m, 180 ticks, after fewer): then each weight moves halfway to 1 (a nearer weight
// looks for the plans a greedier one passed by) and the share of g + h
// doubles (the time goes to the proof once plans stop coming), and the
// next quiet spell is measured from there. A weight below 1 + kLeastWeight
// is 1: its heap is retired, and once both are, every pop is of g + h.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pddl::planner {

class WeightSchedule {
 public:
  static constexpr double kLeastWeight = 0.01;
  static constexpr double kPopsPerTick = 256.0;

  // `bound` is w (>= 0); f_share 0: the second heap gets no pops (a second
  // thread proves the bound, bounded_pair.h).
  WeightSchedule(double bound, std::uint32_t f_share, std::uint64_t quiet_pops)
      : f_share_(f_share), quiet_pops_(std::max<std::uint64_t>(quiet_pops, 1)), floor_(quiet_pops_) {
    weights_.push_back(first_weight(bound));
    const double greedier = 1.0 + std::max(2.0 * bound, 0.3);
    if (greedier > weights_.front()) weights_.push_back(greedier);
    live_ = weights_.size();
  }

  // The first heap's weight at the start, 1 + max(2 w, 0.1); the beams of
  // the bounded search rank their layers with it too (beam.h).
  static double first_weight(double bound) { return 1.0 + std::max(2.0 * bound, 0.1); }

  // The weighted heaps, each with its weight (1: retired).
  std::size_t heaps() const { return weights_.size(); }
  double weight(std::size_t heap) const { return weights_[heap]; }
  bool live(std::size_t heap) const { return weights_[heap] > 1.0; }
  // How many heaps are live (counted when the weights change, not at each pop).
  std::size_t live_heaps() const { return live_; }
  bool stopped() const { return live_ == 0; }
  // Pops of g + h for each round of pops of the live weighted heaps.
  std::uint32_t f_share() const { return f_share_; }
  std::uint64_t pops() const { return pops_; }

  // Weighted A* popped a record (from either heap).
  void popped() { ++pops_; }
  // A cheaper plan (from any heap, or offered), `ticks` long: not quiet,
  // and the next quiet spell at least kPopsPerTick a tick.
  void found_plan(double ticks) {
    mark_ = pops_;
    floor_ = std::max<std::uint64_t>(quiet_pops_, static_cast<std::uint64_t>(std::max(0.0, ticks) * kPopsPerTick));
  }
  // Quiet for long enough? Then the next weights and share are in force
  // (the caller re-keys its heaps) and the spell is returned; else 0.
  std::uint64_t quiet() {
    if (stopped() || pops_ - mark_ < std::max(mark_, floor_)) return 0;
    const std::uint64_t spell = pops_ - mark_;
    mark_ = pops_;
    f_share_ *= 2;
    live_ = 0;
    for (double& w : weights_) {
      w = 1.0 + (w - 1.0) / 2;
      if (w < 1.0 + kLeastWeight) w = 1.0;
      live_ += w > 1.0 ? 1 : 0;
    }
    return spell;
  }

 private:
  std::vector<double> weights_;
  std::size_t live_ = 0;
  std::uint32_t f_share_;
  std::uint64_t quiet_pops_;
  std::uint64_t floor_;  // the shortest quiet spell after the last plan
  std::uint64_t pops_ = 0;
  std::uint64_t mark_ = 0;
};

}  // namespace pddl::planner
