// Time integration of dy/dt = f(t, y) with SUNDIALS (not hand-written error control):
//   cvode_bdf    CVODE, variable-order BDF with Newton iterations and a dense direct linear
//                solver (CVODE's difference-quotient Jacobian): the accurate default for this
//                stiff system (stiff tendons);
//   arkode_erk   ARKODE ERKStep, adaptive explicit Runge-Kutta (Dormand-Prince 5(4));
//   fixed_step   ARKODE ERKStep at a fixed step (classical-order-4 Zonneveld table).
// advance_to() returns y at any requested time by the integrator's own interpolation (dense
// output), independent of the internal steps. An optional step hook sees every accepted step
// (the solution history that delayed controllers read).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace allmin {

enum class IntegratorKind { cvode_bdf, arkode_erk, fixed_step };

std::string_view to_string(IntegratorKind kind);

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::cvode_bdf;
  double rtol = 1e-6;
  double atol = 1e-8;
  double fixed_step = 1e-4;  // s, fixed_step only
  double max_step = 0;       // s, 0 = no limit
  long max_steps = 1000000;  // internal steps per advance_to
};

// f(t, y, ydot); may throw NonFiniteState (or any exception), which stops the integration.
using RhsFunction = std::function<void(double t, const double* y, double* ydot)>;

// The integration failed: a solver error, or a non-finite derivative.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(double time, const std::string& message)
      : std::runtime_error(message), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

struct IntegratorStats {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, error_test_failures = 0;
};

class Integrator {
 public:
  // `state_name(i)` names state i in error messages (e.g. "q/elbow_r_flex_ext").
  Integrator(int size, RhsFunction rhs, const IntegratorSettings& settings,
             std::function<std::string(int)> state_name = {});
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  // Called after every accepted internal step with its time t, y(t) and dy/dt there as the
  // integrator's interpolant gives it (GetDky, k = 1; for BDF this is f(t, y) to within the
  // Newton tolerance, for ERK the first-same-as-last stage). With a hook, advance_to takes
  // single steps (ONE_STEP mode) until it reaches t_out and then interpolates y(t_out), as the
  // NORMAL mode does internally. An empty hook removes it.
  using StepHook = std::function<void(double t, const double* y, const double* dydt)>;
  void set_step_hook(StepHook hook);
  // The limit on the internal step [s] (0: none), from the next reset().
  void set_max_step(double max_step);
  const IntegratorSettings& settings() const;
  // Integrates to t_out > time() and writes y(t_out). Throws IntegrationError.
  void advance_to(double t_out, Eigen::Ref<Eigen::VectorXd> y_out);
  double time() const;
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace allmin
