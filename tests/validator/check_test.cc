// check_plan(): verdicts, causes and times on the rover, the between-steps
// ball and a small durative heater; mutation tests (shift, drop, change a
// duration, swap) each reported with the right kind and subject.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/load/load.h"
#include "validator/check.h"
#include "validator/plan_reader.h"
#include "validator/plot_plan.h"

namespace pddl::validator {
namespace {

namespace fs = std::filesystem;
const std::string ROOT = PDDL_SOURCE_DIR;

core::Task load(const std::string& domain, const std::string& problem) {
  DiagnosticSink sink;
  core::LoadOptions lo;
  lo.external_path = {ROVER_LIBRARY_DIR};
  lo.use_environment = false;
  std::optional<core::Task> task = core::load_task(domain, problem, lo, sink);
  std::ostringstream msg;
  sink.print(msg);
  if (!task) throw std::runtime_error("cannot load " + domain + ":\n" + msg.str());
  return std::move(*task);
}

// One file name per process: ctest runs the tests of this executable in
// parallel processes, and two of them writing one file raced (the Heater
// suite then failed to load and its tests showed as skipped).
std::string write_temp(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() /
               ("validator_check_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

Plan plan_of(const std::string& text) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read_plan(text, "plan.txt", sink);
  if (!plan) throw std::runtime_error("plan text not read: " + text);
  return *plan;
}

Plan plan_file(const std::string& path) {
  DiagnosticSink sink;
  std::optional<Plan> plan = read_plan_file(path, sink);
  if (!plan) throw std::runtime_error("plan not read: " + path);
  return *plan;
}

CheckResult check(const core::Task& task, const Plan& plan, CheckOptions options = {}) {
  DiagnosticSink sink;
  return check_plan(task, plan, options, sink);
}

// The mutations, on the steps in file order.
Plan shifted(Plan p, std::size_t i, double to) { p.steps.at(i).time = to; return p; }
Plan dropped(Plan p, std::size_t i) { p.steps.erase(p.steps.begin() + static_cast<std::ptrdiff_t>(i)); return p; }
Plan with_duration(Plan p, std::size_t i, double d) { p.steps.at(i).duration = d; return p; }
Plan swapped(Plan p, std::size_t i, std::size_t j) {
  std::swap(p.steps.at(i).time, p.steps.at(j).time);
  return p;
}

Violation first(const CheckResult& r) {
  EXPECT_FALSE(r.report.valid);
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_TRUE(r.report.first_violation.has_value());
  return r.report.first_violation.value_or(Violation{});
}

double value_of(const core::Task& task, const std::vector<double>& values, const std::string& name) {
  for (std::size_t v = 0; v < task.numvar_names.size(); ++v) {
    if (task.numvar_names[v] == name) return values[v];
  }
  ADD_FAILURE() << "no fluent " << name;
  return NAN;
}

const HappeningRecord* find_event(const CheckResult& r, const std::string& label) {
  for (const HappeningRecord& h : r.happenings) {
    if (h.label == label) return &h;
  }
  return nullptr;
}

// ---------------------------------------------------------------- the rover

class RoverCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    task_ = new core::Task(load(ROOT + "/domains/rover-domain.pddl", ROOT + "/problems/rover-problem.pddl"));
  }
  static void TearDownTestSuite() { delete task_; }
  static const core::Task& task() { return *task_; }
  static Plan hand_plan() { return plan_file(ROOT + "/tests/validator/data/rover-hand.plan"); }
  static core::Task* task_;
};
core::Task* RoverCheck::task_ = nullptr;

// MODEL.md's test vector in VAL's reading: the events at the times of its
// table, and the values at the restart.
TEST_F(RoverCheck, TestVectorEventTimesAndValues) {
  Plan plan = plan_of("0.000: (start-engine)\n0.001: (accelerate)\n1.001: (accelerate)\n"
                      "3.001: (decelerate)\n4.001: (decelerate)\n");
  plan.end_time = 26.0;
  CheckOptions opt;
  opt.use_end_time = true;
  CheckResult r = check(task(), plan, opt);
  // No arrive: the goal fails, after time has passed to the plan's end.
  EXPECT_EQ(first(r).kind, "goal");
  EXPECT_DOUBLE_EQ(*r.report.end_time, 26.0);
  const HappeningRecord* md = find_event(r, "event (max-distance)");
  const HappeningRecord* arrest = find_event(r, "event (arrest)");
  const HappeningRecord* restart = find_event(r, "event (restart)");
  ASSERT_TRUE(md && arrest && restart);
  EXPECT_NEAR(md->time, 16.445444, 1e-6);
  EXPECT_NEAR(arrest->time, 16.445444 + std::sqrt(12.0), 1e-6);
  EXPECT_NEAR(arrest->time, 19.909546, 1e-6);
  EXPECT_NEAR(restart->time, 25.909546, 1e-6);
  EXPECT_NEAR(value_of(task(), arrest->values, "d"), 150.784610, 1e-5);
  EXPECT_NEAR(value_of(task(), restart->values, "d"), 150.784610, 1e-5);
  EXPECT_NEAR(value_of(task(), restart->values, "charge"), 17962.980753, 1e-5);
  EXPECT_NEAR(value_of(task(), restart->values, "cost"), 908.212957, 1e-5);
}

TEST_F(RoverCheck, HandPlanIsValidAndStopsWithinTolerance) {
  CheckResult r = check(task(), hand_plan());
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_TRUE(r.report.metric);
  EXPECT_NEAR(*r.report.metric, value_of(task(), r.final_state.values, "cost"), 1e-12);
  EXPECT_NEAR(value_of(task(), r.final_state.values, "d"), 200.0, 1.0);
  EXPECT_EQ(value_of(task(), r.final_state.values, "v"), 0.0);
  const HappeningRecord* halt = find_event(r, "event (halt)");
  ASSERT_TRUE(halt);
  EXPECT_NEAR(halt->time, 37.001, 1e-6);  // v = 7.5 - 1.5 (t - 32.001)
}

TEST_F(RoverCheck, PlannerPlanValidatesAndNeedsItsEpsilonAfterTheHalt) {
  Plan p = plan_file(ROOT + "/tests/validator/data/rover-planner.plan");
  CheckResult r = check(task(), p);
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  EXPECT_DOUBLE_EQ(*r.report.end_time, 35.002);
  EXPECT_NEAR(value_of(task(), r.final_state.values, "d"), 200.0, 1.0);
  const HappeningRecord* halt = find_event(r, "event (halt)");
  ASSERT_TRUE(halt);
  EXPECT_NEAR(halt->time, 35.001, 1e-6);
  // arrive at the halt's own instant: VAL's reading applies it first, so
  // it meets a = -4.5; VAL's 1e-4 slack fires the halt just before.
  Plan same_instant = shifted(p, p.steps.size() - 1, 35.001);
  const Violation v = first(check(task(), same_instant));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "arrive");
  ASSERT_TRUE(v.lhs);
  EXPECT_NEAR(*v.lhs, -4.5, 1e-9);
  CheckOptions val;
  val.slack = 1e-4;
  EXPECT_TRUE(check(task(), same_instant, val).report.valid);
}

TEST_F(RoverCheck, MutationShiftACommandBeforeTheTick) {
  // 1.001 -> 0.5: `ready` was used up at 0.001 and comes back at 1.
  const Violation v = first(check(task(), shifted(hand_plan(), 2, 0.5)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "accelerate");
  EXPECT_DOUBLE_EQ(v.time, 0.5);
}

// Issue #12: a hand-written step at the instant of the event it needs is
// rejected (VAL's order: the steps first), and the report says why and
// which time works.
TEST_F(RoverCheck, HintWhenTheEventFiresAfterTheStepsAtItsInstant) {
  const Violation v = first(check(task(), shifted(hand_plan(), 2, 1.0)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.hint, "(ready) becomes true at t=1 by event control-tick, which fires after the steps at "
                    "t=1; schedule it at 1.001");
}

TEST_F(RoverCheck, HintWhenTheStepIsJustBeforeTheEvent) {
  const Violation v = first(check(task(), shifted(hand_plan(), 2, 0.9995)));
  EXPECT_EQ(v.hint, "(ready) becomes true at t=1 by event control-tick, 0.0005 s after the step at "
                    "t=0.9995; schedule it at 1.001");
  // Earlier than the plan tolerance before the event: nothing to suggest.
  EXPECT_EQ(first(check(task(), shifted(hand_plan(), 2, 0.5))).hint, "");
}

TEST_F(RoverCheck, MutationDropTheEngineStart) {
  const Violation v = first(check(task(), dropped(hand_plan(), 0)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "accelerate");
  EXPECT_DOUBLE_EQ(v.time, 0.001);
}

TEST_F(RoverCheck, MutationDropTheLastDecelerate) {
  // Never stops: arrive meets v = 7.5.
  const Violation v = first(check(task(), dropped(hand_plan(), 9)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "arrive");
  ASSERT_TRUE(v.lhs && v.rhs);
  EXPECT_NEAR(*v.lhs, 7.5, 1e-9);
  EXPECT_EQ(*v.rhs, 0.0);
}

TEST_F(RoverCheck, MutationSwapArriveWithTheLastCommand) {
  const Violation v = first(check(task(), swapped(hand_plan(), 9, 10)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "arrive");
  EXPECT_DOUBLE_EQ(v.time, 32.001);
}

TEST_F(RoverCheck, MutationShiftIntoTheCooling) {
  const Violation v = first(check(task(), shifted(hand_plan(), 5, 24.001)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "accelerate");
  EXPECT_DOUBLE_EQ(v.time, 24.001);
}

TEST_F(RoverCheck, ExtraAccelerateBlowsTheEngineAtTheCrossing) {
  // a = 4.5 from 2.001 (v = 4.5 there), 3 from 3.001 (v = 9): v = 10 at 3.001 + 1/3.
  Plan p = hand_plan();
  PlanStep extra = p.steps[2];
  extra.time = 2.001;
  p.steps.insert(p.steps.begin() + 3, extra);
  CheckResult r = check(task(), p);
  const Violation v = first(r);
  EXPECT_EQ(v.kind, "global-constraint");
  EXPECT_NEAR(v.time, 3.001 + 1.0 / 3.0, 1e-6);
  ASSERT_TRUE(v.lhs && v.rhs);
  EXPECT_NEAR(*v.lhs, 10.0, 1e-6);
  EXPECT_EQ(*v.rhs, 10.0);
  EXPECT_FALSE(v.state.empty());
}

TEST_F(RoverCheck, SameTimeCommandsAreOneHappeningAndInterfere) {
  // Written the ENHSP way (start and accelerate at 0): one happening in
  // VAL's reading, and accelerate reads `running`, which start-engine sets.
  Plan p = hand_plan();
  p.steps[1].time = 0.0;
  const Violation v = first(check(task(), p));
  EXPECT_TRUE(v.kind == "mutex" || v.kind == "precondition") << v.kind;
}

TEST_F(RoverCheck, WholeSecondPlanNeedsTheSequentialReading) {
  // The planner's own steps (start and accelerate at 0, commands on the
  // ticks): VAL's reading applies a command before the tick event of its
  // instant; the sequential reading fires the tick first.
  Plan p = hand_plan();
  for (PlanStep& st : p.steps) st.time = std::floor(st.time);
  const Violation v = first(check(task(), p));
  EXPECT_TRUE(v.kind == "mutex" || v.kind == "precondition") << v.kind;
  CheckOptions opt;
  opt.ordering = core::Ordering::SEQUENTIAL;
  CheckResult r = check(task(), p, opt);
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  const HappeningRecord* md = find_event(r, "event (max-distance)");
  ASSERT_TRUE(md);
  EXPECT_NEAR(md->time, 4 + 112.0 / 9, 1e-6);  // MODEL.md, the whole-second reading
}

TEST_F(RoverCheck, WaitLetsTimePassBeforeTheGoal) {
  Plan p = hand_plan();
  p.steps.pop_back();  // no arrive: the goal cannot hold however long we wait
  CheckOptions opt;
  opt.wait = 5;
  CheckResult r = check(task(), p, opt);
  EXPECT_EQ(first(r).kind, "goal");
  EXPECT_NEAR(*r.report.end_time, 32.001 + 5, 1e-9);
}

// ------------------------------------------------- the ball between steps

class BetweenSteps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    task_ = new core::Task(load(ROOT + "/domains/between-steps-domain.pddl",
                                ROOT + "/problems/between-steps-problem.pddl"));
  }
  static void TearDownTestSuite() { delete task_; }
  static const core::Task& task() { return *task_; }
  static core::Task* task_;
};
core::Task* BetweenSteps::task_ = nullptr;

TEST_F(BetweenSteps, HoldsAtWholeSecondsButIsCaughtBetweenThem) {
  Plan plan = plan_file(ROOT + "/problems/between-steps.plan");
  CheckOptions opt;
  opt.record_trace = true;
  opt.trace_step = 0.05;
  CheckResult r = check(task(), plan, opt);
  const Violation v = first(r);
  EXPECT_EQ(v.kind, "global-constraint");
  // h(t) = v0 t - g t^2 / 2 reaches the ceiling c at (v0 - sqrt(v0^2 - 2 g c)) / g,
  // with the problem's numbers (static, so folded away by the grounder).
  const double v0 = 4, g = 8, c = 0.75;
  double crossing = (v0 - std::sqrt(v0 * v0 - 2 * g * c)) / g;
  EXPECT_NEAR(crossing, 0.25, 1e-12);
  EXPECT_NEAR(v.time, crossing, opt.tolerance);
  EXPECT_GE(v.time, crossing);  // located on the violated side
  ASSERT_TRUE(v.lhs && v.rhs);
  EXPECT_GT(*v.lhs, *v.rhs);
  EXPECT_NEAR(*v.lhs, c, 1e-6);

  // The planner's view at 1 s: the same kicks with the ceiling lifted hold,
  // and at every whole second the ball is on the ground, under the ceiling.
  core::Task lifted = task();
  lifted.global_constraints.clear();
  CheckResult free_flight = check(lifted, plan, opt);
  EXPECT_TRUE(free_flight.report.valid) << render_text(free_flight.report);
  int whole_seconds = 0;
  for (std::size_t row = 0; row < free_flight.trace.times.size(); ++row) {
    double t = free_flight.trace.times[row];
    if (std::fabs(t - std::round(t)) > 1e-9) continue;
    ++whole_seconds;
    EXPECT_LE(value_of(task(), free_flight.trace.values[row], "h"), c) << "t = " << t;
  }
  EXPECT_GE(whole_seconds, 5);
}

TEST_F(BetweenSteps, ValidAtTheDiscretisedPlannersStep) {
  // What a planner with a 1 s step (conditions at step ends) sees:
  // nothing wrong. The default continuous-time check reports the ceiling.
  Plan plan = plan_file(ROOT + "/problems/between-steps.plan");
  CheckOptions opt;
  opt.discretise = 1.0;
  opt.ordering = core::Ordering::SEQUENTIAL;
  CheckResult coarse = check(task(), plan, opt);
  EXPECT_TRUE(coarse.report.valid) << render_text(coarse.report);
  EXPECT_EQ(first(check(task(), plan)).kind, "global-constraint");
}

TEST_F(BetweenSteps, CrossingTimeDoesNotDependOnTheScanStep) {
  Plan plan = plan_file(ROOT + "/problems/between-steps.plan");
  for (double step : {0.001, 0.01, 0.1, 0.3}) {
    CheckOptions opt;
    opt.step = step;
    const Violation v = first(check(task(), plan, opt));
    EXPECT_EQ(v.kind, "global-constraint") << step;
    EXPECT_NEAR(v.time, 0.25, opt.tolerance) << step;
  }
}

TEST_F(BetweenSteps, TapsAreValid) {
  CheckResult r = check(task(), plan_file(ROOT + "/problems/between-steps-tap.plan"));
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  const HappeningRecord* land = find_event(r, "event (land)");
  ASSERT_TRUE(land);
  EXPECT_NEAR(land->time, 2 * 3.0 / 8.0, 1e-9);  // 2 v0 / g
}

TEST_F(BetweenSteps, Mutations) {
  Plan p = plan_file(ROOT + "/problems/between-steps-tap.plan");
  {  // shift the second tap into the first flight
    const Violation v = first(check(task(), shifted(p, 1, 0.5)));
    EXPECT_EQ(v.kind, "precondition");
    EXPECT_EQ(v.subject, "tap");
    EXPECT_DOUBLE_EQ(v.time, 0.5);
  }
  {  // drop a tap: one hop is not enough
    const Violation v = first(check(task(), dropped(p, 0)));
    EXPECT_EQ(v.kind, "precondition");
    EXPECT_EQ(v.subject, "finish");
    ASSERT_TRUE(v.lhs && v.rhs);
    EXPECT_EQ(*v.lhs, 1.0);
    EXPECT_EQ(*v.rhs, 2.0);
  }
  {  // swap the second tap and finish
    const Violation v = first(check(task(), swapped(p, 1, 2)));
    EXPECT_EQ(v.kind, "precondition");
    EXPECT_EQ(v.subject, "finish");
    EXPECT_DOUBLE_EQ(v.time, 2.0);
  }
}

TEST_F(BetweenSteps, UnknownActionIsALocatedPlanError) {
  DiagnosticSink sink;
  CheckResult r = check_plan(task(), plan_of("0: (tap)\n2: (jump high)\n4: (finish)\n"), {}, sink);
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(first(r).kind, "unknown-action");
  ASSERT_TRUE(sink.has_errors());
  EXPECT_EQ(format_diagnostic(sink.diagnostics().back()).rfind("plan.txt:2:", 0), 0u)
      << format_diagnostic(sink.diagnostics().back());
}

TEST_F(BetweenSteps, ProcessAndEventStepsAreDropped) {
  CheckResult r = check(task(), plan_of("0: (tap)\n0.5: (fly)\n0.75: (land)\n2: (tap)\n4: (finish)\n"));
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  ASSERT_EQ(r.report.warnings.size(), 1u);
  EXPECT_NE(r.report.warnings[0].find("2 step(s)"), std::string::npos);
}

TEST_F(BetweenSteps, GoalReachedByWaitingNeedsEndTime) {
  // A variant whose goal is reached by the landing, after the last step.
  std::string problem = write_temp("two-hops-wait.pddl",
      "(define (problem wait) (:domain between-steps)\n"
      " (:init (= (h) 0) (= (vh) 0) (= (g) 8) (= (ceiling) 0.75) (= (kick-speed) 4)\n"
      "        (= (tap-speed) 3) (= (hops) 0))\n"
      " (:goal (>= (hops) 2)))\n");
  core::Task t = load(ROOT + "/domains/between-steps-domain.pddl", problem);
  Plan p = plan_of("0: (tap)\n2: (tap)\n2: -----waiting---- [3.0]\n3: @PlanEND\n");
  ASSERT_EQ(p.end_time, 3.0);
  CheckResult val = check(t, p);
  EXPECT_EQ(first(val).kind, "goal");
  ASSERT_TRUE(val.goal_at_plan_end);
  EXPECT_TRUE(*val.goal_at_plan_end);
  CheckOptions opt;
  opt.use_end_time = true;
  CheckResult enhsp = check(t, p, opt);
  EXPECT_TRUE(enhsp.report.valid) << render_text(enhsp.report);
  EXPECT_DOUBLE_EQ(*enhsp.report.end_time, 3.0);
}

TEST_F(BetweenSteps, TraceCsvAndPlotSeries) {
  CheckOptions opt;
  opt.record_trace = true;
  opt.trace_step = 0.25;
  CheckResult r = check(task(), plan_file(ROOT + "/problems/between-steps-tap.plan"), opt);
  std::ostringstream csv;
  write_trace_csv(csv, task(), r);
  std::istringstream in(csv.str());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time,happening,(h),(vh),(hops)");
  std::string line;
  double last = -1;
  int rows = 0;
  while (std::getline(in, line)) {
    double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, last);
    last = t;
    ++rows;
  }
  EXPECT_GE(rows, 12);
  EXPECT_NE(csv.str().find(",event (land),"), std::string::npos);
  std::vector<std::string> unknown;
  std::vector<Series> all = plot_series(task(), r, {}, unknown);
  ASSERT_EQ(all.size(), 3u);  // h, vh, hops all change
  std::vector<Series> one = plot_series(task(), r, {"h", "(nope)"}, unknown);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "(h)");
  EXPECT_EQ(unknown, std::vector<std::string>{"(nope)"});
}

// ------------------------------------------------------ a durative heater

class Heater : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string domain = write_temp("heater-domain.pddl", R"(
(define (domain heater)
  (:requirements :fluents :durative-actions :continuous-effects :duration-inequalities
                 :negative-preconditions)
  (:predicates (on) (warm) (served))
  (:functions (temp) (limit))
  (:durative-action heat
    :parameters ()
    :duration (and (>= ?duration 2) (<= ?duration 20))
    :condition (and (at start (not (on))) (over all (<= (temp) (limit))))
    :effect (and (at start (on)) (at end (not (on))) (at end (warm))
                 (increase (temp) (* #t 10))))
  (:action serve
    :parameters ()
    :precondition (and (warm) (>= (temp) 50))
    :effect (served)))
)");
    std::string problem = write_temp("heater-problem.pddl",
        "(define (problem cup) (:domain heater)\n"
        " (:init (= (temp) 20) (= (limit) 100)) (:goal (served)))\n");
    task_ = new core::Task(load(domain, problem));
  }
  static void TearDownTestSuite() { delete task_; }
  static const core::Task& task() { return *task_; }
  static Plan plan() { return plan_of("0: (heat) [5]\n10: (serve)\n"); }
  static core::Task* task_;
};
core::Task* Heater::task_ = nullptr;

TEST_F(Heater, ValidPlan) {
  CheckResult r = check(task(), plan());
  EXPECT_TRUE(r.report.valid) << render_text(r.report);
  EXPECT_DOUBLE_EQ(value_of(task(), r.final_state.values, "temp"), 70.0);
}

TEST_F(Heater, LongerDurationBreaksTheInvariantAtTheCrossing) {
  const Violation v = first(check(task(), with_duration(plan(), 0, 9)));
  EXPECT_EQ(v.kind, "invariant");
  EXPECT_EQ(v.subject, "heat");
  EXPECT_NEAR(v.time, 8.0, 1e-6);  // 20 + 10 t = 100
}

TEST_F(Heater, DurationOutsideItsConstraint) {
  const Violation v = first(check(task(), with_duration(plan(), 0, 1)));
  EXPECT_EQ(v.kind, "duration");
  EXPECT_EQ(v.subject, "heat");
  EXPECT_DOUBLE_EQ(v.time, 0.0);
}

// [DurationNonNegative], as the planner's own check sees it (the plan reader
// rejects `[-2]` in plan text before it gets here).
TEST_F(Heater, NegativeDurationIsNoDuration) {
  const Violation v = first(check(task(), with_duration(plan(), 0, -2)));
  EXPECT_EQ(v.kind, "duration");
  EXPECT_EQ(v.detail, "duration constraint violated: start of 'heat' at t=0: ?duration >= 0 is -2 >= 0 (off by 2)");
}

TEST_F(Heater, ShorterDurationLeavesTheWaterCold) {
  const Violation v = first(check(task(), with_duration(plan(), 0, 2)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "serve");
  ASSERT_TRUE(v.lhs && v.rhs);
  EXPECT_NEAR(*v.lhs, 40.0, 1e-9);
  EXPECT_EQ(*v.rhs, 50.0);
}

TEST_F(Heater, ShiftServeIntoTheHeating) {
  const Violation v = first(check(task(), shifted(plan(), 1, 4.0)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "serve");
}

TEST_F(Heater, DropTheHeating) {
  const Violation v = first(check(task(), dropped(plan(), 0)));
  EXPECT_EQ(v.kind, "precondition");
  EXPECT_EQ(v.subject, "serve");
  EXPECT_DOUBLE_EQ(v.time, 10.0);
}

TEST_F(Heater, Horizon) {
  CheckOptions opt;
  opt.horizon = 10;
  EXPECT_TRUE(check(task(), plan(), opt).report.valid);
  opt.horizon = 9.5;
  const Violation v = first(check(task(), plan(), opt));
  EXPECT_EQ(v.kind, "horizon");
  EXPECT_EQ(v.subject, "serve");
  opt.horizon = 4;  // the heating itself ends at 5
  const Violation w = first(check(task(), plan(), opt));
  EXPECT_EQ(w.kind, "horizon");
  EXPECT_EQ(w.subject, "heat");
  EXPECT_DOUBLE_EQ(w.time, 5.0);
}

TEST_F(Heater, JsonReportParses) {
  CheckResult r = check(task(), with_duration(plan(), 0, 9));
  nlohmann::json j = nlohmann::json::parse(to_json(r.report).dump());
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["first_violation"]["kind"], "invariant");
  EXPECT_EQ(j["first_violation"]["subject"], "heat");
  EXPECT_NEAR(j["first_violation"]["time"].get<double>(), 8.0, 1e-6);
  EXPECT_EQ(j["settings"]["tolerance"], "0.001");
  EXPECT_FALSE(j["first_violation"]["state"].empty());
}

}  // namespace
}  // namespace pddl::validator
