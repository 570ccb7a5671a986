#include "planner/search/bounded/beam.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/search/bounded/weight_schedule.h"

namespace pddl::planner {

BeamSearch::BeamSearch(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                       const SearchOptions& options, std::size_t width, double weight)
    : SearchEngine(task, sim, facts, heuristic, options), width_(std::max<std::size_t>(width, 1)), weight_(weight) {}

void BeamSearch::initialize() {
  core::State s0;
  if (!start_state(s0)) return;
  metric0_ = path_metric(s0);
  consider(-1, Label{}, s0, false);
  select_layer();
}

void BeamSearch::consider(std::int32_t parent, const Label& label, const core::State& s, bool ends_now) {
  ++stats_.generated;
  const double g = path_metric(s) - metric0_;
  if (space_.dominated(s, g)) {
    ++stats_.dominated;
    return;
  }
  ++stats_.evaluated;
  const double h = heuristic_.estimate(s);
  if (h == kDeadEnd || g + h >= upper_bound_ - 1e-9) {
    ++stats_.dead_ends;
    return;
  }
  candidates_.push_back({s, g, h, parent, label, ends_now});
}

void BeamSearch::select_layer() {
  layer_.clear();
  next_ = 0;
  const double w = weight_;
  const auto better = [w](const Candidate& a, const Candidate& b) {
    if (a.g + w * a.h != b.g + w * b.h) return a.g + w * a.h < b.g + w * b.h;
    return a.h < b.h;
  };
  // More than the width are sorted: some of the best may turn out to be
  // duplicates of one another, and their places go to the next ones.
  std::sort(candidates_.begin(), candidates_.end(), better);
  for (const Candidate& c : candidates_) {
    if (layer_.size() == width_) break;
    if (c.g + c.h >= upper_bound_ - 1e-9) continue;  // a plan found in this layer's parents
    if (space_.dominated(c.state, c.g)) continue;    // by an earlier one of this layer
    NodeInfo info{c.g, c.h, c.state.time, c.parent, c.label, false, false, !c.state.fired_now.empty(), c.ends_now};
    layer_.push_back(space_.add(c.state, info));
  }
  candidates_.clear();
  ++depth_;
}

SearchEngine::Step BeamSearch::step() {
  while (next_ < layer_.size()) {
    const StateId id = layer_[next_++];
    if (space_.node(id).dead) continue;  // a later state of its layer dominates it
    space_.node(id).closed = true;
    space_.state(id, current_);
    space_.release(id);
    stats_.last_f = space_.node(id).g + space_.node(id).h;
    if (is_goal(id, current_)) {
      const double g = space_.node(id).g;
      if (g < best_g_) {
        best_g_ = g;
        best_goal_ = id;
        best_goal_state_ = current_;
        upper_bound_ = std::min(upper_bound_, g);
      }
      continue;  // with non-negative increments a goal's successors cost no less
    }
    ++stats_.expanded;
    successors_.generate(current_, prunes_, [&](const Label& label, const core::State& succ) {
      consider(id.value(), label, succ, ends_now(current_, succ));
    });
    return Step::CONTINUE;
  }
  if (candidates_.empty()) return Step::DONE;
  select_layer();
  return Step::CONTINUE;
}

void BeamSearch::finish(bool /*stopped*/) {
  if (!best_goal_.valid()) return;
  const double metric = task_.metric ? sim_.metric_value(best_goal_state_) : best_goal_state_.time;
  space_.extract(best_goal_, best_goal_state_, metric, result_);
  result_.status = SearchStatus::SOLVED;
  report_progress(true);
}

BeamPlans::BeamPlans(const core::Task& task, core::Simulator& sim, const TaskFacts& facts, Heuristic& heuristic,
                     const SearchOptions& options)
    : task_(task), sim_(sim), facts_(facts), heuristic_(heuristic), options_(options), say_(options.progress),
      weight_(WeightSchedule::first_weight(std::max(options.bound, 0.0))) {
  options_.mode = SearchMode::SATISFICING;
  options_.bound = -1.0;
  options_.progress = nullptr;  // one line a beam, from here
  options_.time_limit = std::numeric_limits<double>::infinity();  // the bounded search's limit ends them
  options_.share = nullptr;
}

BeamPlans::~BeamPlans() = default;

void BeamPlans::start(double incumbent) {
  beam_ = std::make_unique<BeamSearch>(task_, sim_, facts_, heuristic_, options_, width_, weight_);
  beam_->set_upper_bound(incumbent);
  beam_->begin();
}

bool BeamPlans::advance(double incumbent) {
  if (done_) return false;
  if (!beam_) start(incumbent);
  beam_->set_upper_bound(incumbent);
  if (beam_->advance() == SearchEngine::Step::CONTINUE) return false;
  SearchResult r = beam_->end();
  const std::size_t depth = beam_->depth();
  beam_.reset();  // its store is freed before the next one grows
  const bool cheaper = r.status == SearchStatus::SOLVED && r.cost < incumbent - 1e-9;
  if (cheaper && (!best_ || r.cost < best_->cost)) best_ = r;
  add_work(counts_, r.stats);  // not the stores: each is freed before the next
  if (say_) {
    std::ostringstream line;
    line.precision(8);
    line << "[bound] beam of width " << width_ << ": ";
    if (cheaper) {
      line << "plan of cost " << r.cost;
    } else {
      line << (r.status == SearchStatus::SOLVED ? "nothing cheaper" : "no plan");
    }
    line << " (" << depth << " layers, " << r.stats.expanded << " expanded)";
    say_(line.str());
  }
  if (is_stop(r.status) || width_ >= kLastWidth) {
    done_ = true;
  } else {
    width_ *= 2;
  }
  return cheaper;
}

}  // namespace pddl::planner
