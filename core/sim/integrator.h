// Integration of the continuous change over one stretch of time passing.
//
// While no discrete change happens, the active processes and running
// durative actions are fixed, so the fluents follow an ODE system
// dx/dt = f(x, t), the sum of the owners' #t rates per fluent (a Flow). An
// Integrator solves it from (t0, x0) and answers x(t) for any t >= t0, which
// is what the zero-crossing search needs (it asks for many t in one step).
//
// Methods:
//   EXACT           Taylor series on the compiled rate expressions. Exact (up
//                   to rounding) when a fluent's trajectory is a polynomial in
//                   t: rates constant, or polynomial in fluents whose own
//                   trajectories are polynomials (e.g. jerk -> a -> v -> d).
//                   Fluents for which this does not hold (dx/dt = k x, P^2/(T-t),
//                   external functions of changing arguments) are integrated
//                   by Dormand-Prince, with the exact fluents fed in as known
//                   functions of time. `AUTO` is the same method.
//   DORMAND_PRINCE  adaptive Runge-Kutta 5(4) with error control, on all fluents.
//   RK4             classic Runge-Kutta, fixed substep, on all fluents.
//   EULER           forward Euler, fixed substep; only for comparison with the
//                   discretised planners that use it.
//
// One Integrator object reuses its buffers between steps; it is not thread
// safe. Nothing here allocates once the buffers have grown to the task size.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/task/task.h"
#include "core/task/tolerance.h"

namespace pddl::core {

enum class IntegratorKind : std::uint8_t { AUTO, EXACT, DORMAND_PRINCE, RK4, EULER };

const char* to_string(IntegratorKind kind);

// One contribution d(var)/dt += rate, evaluated with ?duration = duration
// (0 for processes).
struct FlowTerm {
  NumVarId var;
  const NumExpr* rate = nullptr;  // points into the Task, which outlives the flow
  double duration = 0.0;
};

// The right-hand side of the ODE for one step. Fluents without a term are
// constant. Terms are grouped by nothing in particular; they are summed.
struct Flow {
  std::vector<FlowTerm> terms;
  const std::vector<ExternalFunction>* externals = nullptr;
  std::size_t num_vars = 0;
};

// dxdt = f(x, t); dxdt has num_vars entries and is overwritten.
void flow_derivative(const Flow& flow, std::span<const double> x, double t,
                     std::span<double> dxdt);

struct IntegratorOptions {
  double rtol = tol::kAdaptiveRtol;         // DORMAND_PRINCE, and the non-exact part of EXACT
  double atol = tol::kAdaptiveAtol;
  double fixed_step = tol::kFixedStep;      // RK4, EULER substep (s)
  std::int64_t max_substeps = 10'000'000;   // per state_at() call, against runaway steps
  int max_taylor_degree = 24;               // EXACT: longer polynomials count as not exact
};

enum class IntegrationStatus : std::uint8_t {
  OK,
  NON_FINITE,      // a value or a rate became NaN or infinite
  STEP_UNDERFLOW,  // the adaptive step shrank below what double time can resolve
  TOO_MANY_STEPS,  // max_substeps exceeded
};

const char* to_string(IntegrationStatus status);

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual IntegratorKind kind() const = 0;

  // Starts a step at (t0, x0) under `flow`. The flow (and the task it points
  // into) must stay alive and unchanged until the next begin().
  virtual IntegrationStatus begin(const Flow& flow, std::span<const double> x0, double t0) = 0;

  // Writes x(t) for t >= t0 into x (num_vars entries). May be called many
  // times per step, for any t in any order; numerical methods integrate from
  // t0 (or from the latest point they already computed below t).
  virtual IntegrationStatus state_at(double t, std::span<double> x) = 0;

  // For EXACT/AUTO after begin(): how many fluents with a nonzero flow are
  // integrated exactly, and how many fell back to Dormand-Prince. Numerical
  // methods report (0, all).
  virtual std::size_t exact_vars() const { return 0; }
  virtual std::size_t numeric_vars() const { return 0; }
};

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind,
                                            const IntegratorOptions& options = {});

}  // namespace pddl::core
