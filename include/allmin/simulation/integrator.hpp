// Time integration of dy/dt = f(t, y) with SUNDIALS (not hand-written error control):
//   cvode_bdf    CVODE, variable-order BDF with Newton iterations: the accurate default for
//                this stiff system (stiff tendons). The Newton matrix comes from the caller's
//                Jacobian (set_jacobian) or CVODE's difference quotients, and is solved by
//                dense LU or, with the caller's block structure, by a Schur complement
//                (block_schur_solver.hpp);
//   arkode_erk   ARKODE ERKStep, adaptive explicit Runge-Kutta (Dormand-Prince 5(4));
//   fixed_step   ARKODE ERKStep at a fixed step (classical-order-4 Zonneveld table).
// advance_to() returns y at any requested time by the integrator's own interpolation (dense
// output), independent of the internal steps. An optional step hook sees every accepted step
// (the solution history that delayed controllers read).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace allmin {

enum class IntegratorKind { cvode_bdf, arkode_erk, fixed_step };

std::string_view to_string(IntegratorKind kind);

// cvode_bdf only. `structured` and `schur` take effect when set_jacobian supplied a Jacobian
// (for `structured`) and local blocks (for `schur`); otherwise CVODE's difference-quotient
// Jacobian and dense LU are used.
enum class JacobianMethod { difference_quotient, structured };
enum class LinearSolverKind { dense, schur };

std::string_view to_string(JacobianMethod method);
std::string_view to_string(LinearSolverKind kind);

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::cvode_bdf;
  double rtol = 1e-6;
  double atol = 1e-8;
  // Absolute tolerance per state, replacing atol when not empty (one entry per state). States
  // in different units (rad, rad/s, m, the calcium level) need different ones.
  std::vector<double> atol_per_state;
  double fixed_step = 1e-4;  // s, fixed_step only
  double max_step = 0;       // s, 0 = no limit
  long max_steps = 1000000;  // internal steps per advance_to
  // cvode_bdf: BDF order limit 1-5, 0 = CVODE's 5. Order <= 2 is A-stable: at loose
  // tolerances the lightly damped oscillations (joint-limit springs, tendons on light
  // segments) make higher orders fail (docs/simulation.md).
  int max_order = 0;
  // cvode_bdf: the most steps between two Jacobian evaluations (CVODE's msbj; 0 = CVODE's 51).
  // Newton converges in about 1.2 iterations per step on the examples, so the Jacobian can
  // be older: over 12 runs each, 100 against 51 cost 7-11 % less on the three examples with
  // contacts and 3-9 % more on the other three; 200 took 1.2x the steps on relaxed-sitting
  // (docs/simulation.md).
  int jacobian_interval = 100;
  JacobianMethod jacobian = JacobianMethod::structured;
  LinearSolverKind linear_solver = LinearSolverKind::schur;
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

// A Jacobian J = df/dy from the caller, and the block structure the Newton solver exploits.
struct JacobianSupport {
  // Writes J at (t, y) into `jacobian` (column-major, size x size, every entry); fy = f(t, y).
  // Returns how many right-hand sides it evaluated (counted in IntegratorStats). May throw.
  std::function<int(double t, const double* y, const double* fy, double* jacobian)> evaluate;
  // Disjoint groups of state indices (at most BlockSchurSolver::kMaxBlockSize each) with
  // J[a, b] = 0 for a and b in different groups: each couples only to itself and to the
  // indices in no group.
  std::vector<std::vector<int>> local_blocks;
  // (row p, column v) pairs of indices in no group whose J row p is exactly e_v^T (a hinge's
  // dq/dt = qd): the Schur solver then factors only the core without the p states, after
  // checking each such row at every factorization (block_schur_solver.hpp). May be empty.
  std::vector<std::pair<int, int>> kinematic_pairs;
};

// Events of a right-hand side with discrete modes (friction that sticks or slides): functions
// g(t, y), continuous within a mode, whose fall through 0 switches a mode. The integrators
// locate each such zero (SUNDIALS' root finding; rises are not reported), call `switch_modes`
// there, and restart at that state if it changed any mode: no step straddles a switch.
struct EventSupport {
  int count = 0;
  std::function<void(double t, const double* y, double* g)> evaluate;
  // Which g fell through 0 at (t, y) (falling[i] != 0). Returns whether any mode changed.
  std::function<bool(double t, const double* y, const int* falling)> switch_modes;
};

struct IntegratorStats {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, error_test_failures = 0;
  long events = 0;                // mode switches located (each a restart)
  long event_evaluations = 0;     // evaluations of the event functions
  long linear_setups = 0;         // Newton-matrix factorizations (cvode_bdf)
  long nonlinear_iterations = 0;  // Newton iterations (cvode_bdf)
  long nonlinear_failures = 0;    // Newton convergence failures (cvode_bdf)
};

class Integrator {
 public:
  // `state_name(i)` names state i in error messages (e.g. "q/elbow_r_flex_ext").
  Integrator(int size, RhsFunction rhs, const IntegratorSettings& settings,
             std::function<std::string(int)> state_name = {});
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Takes effect at the next reset (cvode_bdf only; see JacobianMethod, LinearSolverKind).
  void set_jacobian(JacobianSupport jacobian);
  // Takes effect at the next reset (every kind; the fixed-step integrator too restarts at the
  // located time, its grid then continuing from there).
  void set_events(EventSupport events);

  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  // Re-initialises the integration at (t, y), keeping the counters, options and Jacobian
  // support (as at a located mode switch): for an input that changed at t. Before any reset(),
  // does nothing.
  void restart(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  // Called after every accepted internal step with its time t, y(t) and dy/dt there as the
  // integrator's interpolant gives it (GetDky, k = 1; for BDF this is f(t, y) to within the
  // Newton tolerance, for ERK the first-same-as-last stage). With a hook, advance_to takes
  // single steps (ONE_STEP mode) until it reaches t_out and then interpolates y(t_out), as the
  // NORMAL mode does internally. An empty hook removes it.
  using StepHook = std::function<void(double t, const double* y, const double* dydt)>;
  void set_step_hook(StepHook hook);
  // The limit on the internal step [s] (0: none), from the next reset().
  void set_max_step(double max_step);
  // The most internal steps per advance_to (settings.max_steps), from now on (a run's whole
  // budget is the caller's: Simulation::set_limits). Throws IntegrationError if SUNDIALS does.
  void set_max_steps(long max_steps);
  const IntegratorSettings& settings() const;
  // Integrates to t_out > time() and writes y(t_out). Throws IntegrationError. With a
  // `stop_time` >= t_out the adaptive integrators take no step past it (SUNDIALS' stop time)
  // and land on it exactly: for an input with a kink there, no step straddles the kink. Set
  // it on every call until it is passed: internally they may run ahead of t_out. The
  // fixed-step integrator ignores it (its steps are its grid).
  void advance_to(double t_out, Eigen::Ref<Eigen::VectorXd> y_out,
                  double stop_time = std::numeric_limits<double>::infinity());
  double time() const;
  IntegratorStats stats() const;
  // The last step's estimated local error of each state times its error weight
  // 1 / (rtol |y_i| + atol_i): the error test accepts a step when the RMS norm is <= 1, so the
  // largest entries name the states that limit the step size (for tuning tolerances and for
  // profiling). Empty before the first step.
  Eigen::VectorXd weighted_local_errors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace allmin
