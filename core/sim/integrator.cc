// The integrators of integrator.h. One class does all four methods because
// they share everything but the stepping rule: the split of the fluents into
// "exact" (a polynomial trajectory, computed by Taylor series once per step)
// and "numeric" (stepped by a Runge-Kutta rule, reading the exact ones as
// known functions of time), and the checkpoints that let the zero-crossing
// search ask for x(t) at many t without integrating from t0 each time.
#include "core/sim/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/task/expression.h"
#include "core/sim/taylor.h"

namespace pddl::core {

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::AUTO: return "auto";
    case IntegratorKind::EXACT: return "exact";
    case IntegratorKind::DORMAND_PRINCE: return "dormand-prince";
    case IntegratorKind::RK4: return "rk4";
    case IntegratorKind::EULER: return "euler";
  }
  return "?";
}

const char* to_string(IntegrationStatus status) {
  switch (status) {
    case IntegrationStatus::OK: return "ok";
    case IntegrationStatus::NON_FINITE: return "a value or rate became NaN or infinite";
    case IntegrationStatus::STEP_UNDERFLOW: return "adaptive step underflow";
    case IntegrationStatus::TOO_MANY_STEPS: return "too many integration substeps";
  }
  return "?";
}

void flow_derivative(const Flow& flow, std::span<const double> x, double t,
                     std::span<double> dxdt) {
  std::fill(dxdt.begin(), dxdt.end(), 0.0);
  EvalContext ctx{x, t, 0.0, flow.externals};
  for (const FlowTerm& term : flow.terms) {
    ctx.duration = term.duration;
    dxdt[term.var.index()] += evaluate(*term.rate, ctx);
  }
}

namespace {

// Dormand-Prince 5(4) tableau (Hairer, Norsett, Wanner, Table II.5.2).
constexpr double kC[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
// Fifth-order weights are row 6 of kA (FSAL); the error is b5 - b4.
constexpr double kE[7] = {35.0 / 384 - 5179.0 / 57600, 0.0, 500.0 / 1113 - 7571.0 / 16695,
                          125.0 / 192 - 393.0 / 640, -2187.0 / 6784 + 92097.0 / 339200,
                          11.0 / 84 - 187.0 / 2100, -1.0 / 40};

constexpr std::size_t kMaxCheckpoints = 48;

class StepIntegrator final : public Integrator {
 public:
  StepIntegrator(IntegratorKind kind, const IntegratorOptions& options)
      : kind_(kind), options_(options) {}

  IntegratorKind kind() const override { return kind_; }
  std::size_t exact_vars() const override { return exact_.size(); }
  std::size_t numeric_vars() const override { return numeric_.size(); }

  IntegrationStatus begin(const Flow& flow, std::span<const double> x0, double t0) override {
    flow_ = &flow;
    t0_ = t0;
    n_ = flow.num_vars;
    x0_.assign(x0.begin(), x0.end());
    for (double v : x0_) {
      if (std::isnan(v)) continue;  // undefined fluents are allowed if nothing reads them
      if (!std::isfinite(v)) return IntegrationStatus::NON_FINITE;
    }
    // The split into exact and numeric fluents depends only on which terms
    // the flow has; the planner's flows repeat, so it is computed once per set.
    if (!same_terms(flow)) {
      classify();
      cached_terms_.clear();
      for (const FlowTerm& t : flow.terms) cached_terms_.push_back({t.var, t.rate});
      cached_n_ = n_;
    }
    checkpoint_t_.clear();
    checkpoint_x_.clear();
    last_h_ = 0.0;
    if (!exact_.empty()) {
      if (!taylor_.expand(flow, x0_, t0_, exact_, degree_)) return IntegrationStatus::NON_FINITE;
    }
    return IntegrationStatus::OK;
  }

  IntegrationStatus state_at(double t, std::span<double> x) override {
    if (numeric_.empty()) {
      std::copy(x0_.begin(), x0_.end(), x.begin());
      taylor_.evaluate(t - t0_, x);
      return check_finite(x);
    }
    // Start from the latest checkpoint at or before t.
    double ts = t0_;
    const double* xs = x0_.data();
    for (std::size_t i = 0; i < checkpoint_t_.size(); ++i) {
      if (checkpoint_t_[i] <= t && checkpoint_t_[i] > ts) {
        ts = checkpoint_t_[i];
        xs = checkpoint_x_.data() + i * n_;
      }
    }
    std::copy(xs, xs + n_, x.begin());
    if (t > ts) {
      IntegrationStatus st = IntegrationStatus::OK;
      switch (kind_) {
        case IntegratorKind::EULER:
        case IntegratorKind::RK4: st = fixed_steps(ts, t, x); break;
        default: st = adaptive_steps(ts, t, x); break;
      }
      if (st != IntegrationStatus::OK) return st;
      remember(t, x);
    }
    if (!exact_.empty()) taylor_.evaluate(t - t0_, x);
    return check_finite(x);
  }

 private:
  bool same_terms(const Flow& flow) const {
    if (cached_n_ != n_ || cached_terms_.size() != flow.terms.size()) return false;
    for (std::size_t i = 0; i < flow.terms.size(); ++i) {
      if (cached_terms_[i].first != flow.terms[i].var || cached_terms_[i].second != flow.terms[i].rate) {
        return false;
      }
    }
    return true;
  }

  // Which flowing fluents have polynomial trajectories (EXACT/AUTO only).
  void classify() {
    exact_.clear();
    numeric_.clear();
    flowing_.assign(n_, 0);
    for (const FlowTerm& term : flow_->terms) flowing_[term.var.index()] = 1;
    if (kind_ == IntegratorKind::EXACT || kind_ == IntegratorKind::AUTO) {
      polynomial_degrees(*flow_, options_.max_taylor_degree, degree_);
    } else {
      degree_.assign(n_, kNotPolynomial);
    }
    for (std::size_t v = 0; v < n_; ++v) {
      if (!flowing_[v]) continue;
      if (degree_[v] != kNotPolynomial) {
        exact_.push_back(v);
      } else {
        numeric_.push_back(v);
      }
    }
    numeric_terms_.clear();
    for (std::size_t i = 0; i < flow_->terms.size(); ++i) {
      if (degree_[flow_->terms[i].var.index()] == kNotPolynomial) numeric_terms_.push_back(i);
    }
  }

  // f(t, x) for the numeric fluents, with the exact fluents first set to
  // their value at t. The steppers read only the numeric entries of dxdt,
  // so only their terms are evaluated (the rover: 2 of 7).
  bool derivative(double t, std::span<double> x, std::span<double> dxdt) {
    if (!exact_.empty()) taylor_.evaluate(t - t0_, x);
    for (std::size_t v : numeric_) dxdt[v] = 0.0;
    EvalContext ctx{x, t, 0.0, flow_->externals};
    for (std::size_t i : numeric_terms_) {
      const FlowTerm& term = flow_->terms[i];
      ctx.duration = term.duration;
      dxdt[term.var.index()] += evaluate(*term.rate, ctx);
    }
    for (std::size_t v : numeric_) {
      if (!std::isfinite(dxdt[v])) return false;
    }
    return true;
  }

  IntegrationStatus fixed_steps(double ts, double t, std::span<double> x) {
    const double span = t - ts;
    const double want = std::max(options_.fixed_step, 1e-12);
    const std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(span / want - 1e-9)));
    if (n > options_.max_substeps) return IntegrationStatus::TOO_MANY_STEPS;
    const double h = span / static_cast<double>(n);
    grow(5);
    std::span<double> k1 = buf(0), k2 = buf(1), k3 = buf(2), k4 = buf(3), y = buf(4);
    for (std::int64_t i = 0; i < n; ++i) {
      // Time of the substep start computed from i, not accumulated.
      const double tau = ts + span * static_cast<double>(i) / static_cast<double>(n);
      if (!derivative(tau, x, k1)) return IntegrationStatus::NON_FINITE;
      if (kind_ == IntegratorKind::EULER) {
        for (std::size_t v : numeric_) x[v] += h * k1[v];
        continue;
      }
      std::copy(x.begin(), x.end(), y.begin());
      for (std::size_t v : numeric_) y[v] = x[v] + 0.5 * h * k1[v];
      if (!derivative(tau + 0.5 * h, y, k2)) return IntegrationStatus::NON_FINITE;
      for (std::size_t v : numeric_) y[v] = x[v] + 0.5 * h * k2[v];
      if (!derivative(tau + 0.5 * h, y, k3)) return IntegrationStatus::NON_FINITE;
      for (std::size_t v : numeric_) y[v] = x[v] + h * k3[v];
      if (!derivative(tau + h, y, k4)) return IntegrationStatus::NON_FINITE;
      for (std::size_t v : numeric_) x[v] += h / 6.0 * (k1[v] + 2.0 * k2[v] + 2.0 * k3[v] + k4[v]);
    }
    return IntegrationStatus::OK;
  }

  IntegrationStatus adaptive_steps(double ts, double t, std::span<double> x) {
    grow(9);
    std::span<double> k[7] = {buf(0), buf(1), buf(2), buf(3), buf(4), buf(5), buf(6)};
    std::span<double> y = buf(7), xn = buf(8);
    double tau = ts;
    double h = last_h_ > 0.0 ? std::min(last_h_, t - ts) : t - ts;
    std::int64_t steps = 0;
    bool have_k0 = false;
    while (tau < t) {
      if (++steps > options_.max_substeps) return IntegrationStatus::TOO_MANY_STEPS;
      const double remaining = t - tau;
      bool last = false;
      if (h >= remaining * (1.0 - 1e-12)) {
        h = remaining;
        last = true;
      }
      const double tiny = 1e-15 * std::max(1.0, std::fabs(tau));
      if (last && h <= tiny) {
        // A sliver left by rounding of the grid: one Euler step is exact enough.
        if (!derivative(tau, x, k[0])) return IntegrationStatus::NON_FINITE;
        for (std::size_t v : numeric_) x[v] += h * k[0][v];
        break;
      }
      if (h <= tiny) return IntegrationStatus::STEP_UNDERFLOW;
      if (!have_k0) {
        if (!derivative(tau, x, k[0])) return IntegrationStatus::NON_FINITE;
        have_k0 = true;
      }
      bool finite = true;
      std::copy(x.begin(), x.end(), y.begin());
      for (int s = 1; s < 7 && finite; ++s) {
        for (std::size_t v : numeric_) {
          double acc = 0.0;
          for (int j = 0; j < s; ++j) acc += kA[s][j] * k[j][v];
          y[v] = x[v] + h * acc;
        }
        if (s == 6) std::copy(y.begin(), y.end(), xn.begin());
        finite = derivative(tau + kC[s] * h, y, k[s]);
      }
      double err = 0.0;
      if (finite) {
        for (std::size_t v : numeric_) {
          double e = 0.0;
          for (int j = 0; j < 7; ++j) e += kE[j] * k[j][v];
          e *= h;
          const double scale = options_.atol + options_.rtol * std::max(std::fabs(x[v]), std::fabs(xn[v]));
          err = std::max(err, std::fabs(e) / scale);
        }
      }
      if (!finite || !std::isfinite(err)) {
        h *= 0.2;
        continue;
      }
      if (err <= 1.0) {
        tau = last ? t : tau + h;
        for (std::size_t v : numeric_) x[v] = xn[v];
        std::copy(k[6].begin(), k[6].end(), k[0].begin());  // first same as last
        if (!last) last_h_ = h;
      }
      const double factor = err == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0);
      h *= factor;
    }
    return IntegrationStatus::OK;
  }

  void remember(double t, std::span<const double> x) {
    if (checkpoint_t_.size() >= kMaxCheckpoints) {
      checkpoint_t_.back() = t;
      std::copy(x.begin(), x.end(), checkpoint_x_.end() - static_cast<std::ptrdiff_t>(n_));
      return;
    }
    checkpoint_t_.push_back(t);
    checkpoint_x_.insert(checkpoint_x_.end(), x.begin(), x.end());
  }

  IntegrationStatus check_finite(std::span<const double> x) const {
    for (std::size_t v = 0; v < n_; ++v) {
      if (flowing_[v] && !std::isfinite(x[v])) return IntegrationStatus::NON_FINITE;
    }
    return IntegrationStatus::OK;
  }

  void grow(std::size_t k) {
    if (scratch_.size() < k * n_) scratch_.resize(k * n_);
  }
  std::span<double> buf(std::size_t i) { return {scratch_.data() + i * n_, n_}; }

  IntegratorKind kind_;
  IntegratorOptions options_;
  const Flow* flow_ = nullptr;
  double t0_ = 0.0;
  std::size_t n_ = 0;
  std::vector<double> x0_;
  std::vector<char> flowing_;
  std::vector<int> degree_;
  std::vector<std::size_t> exact_, numeric_;
  std::vector<std::size_t> numeric_terms_;  // indices into flow_->terms
  TaylorPolynomials taylor_;
  std::vector<double> checkpoint_t_, checkpoint_x_;
  std::vector<double> scratch_;
  double last_h_ = 0.0;
  std::vector<std::pair<NumVarId, const NumExpr*>> cached_terms_;
  std::size_t cached_n_ = static_cast<std::size_t>(-1);
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, const IntegratorOptions& options) {
  return std::make_unique<StepIntegrator>(kind, options);
}

}  // namespace pddl::core
