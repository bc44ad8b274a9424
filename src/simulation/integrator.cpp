#include "allmin/simulation/integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "allmin/simulation/block_schur_solver.hpp"
#include "simulation/serial_vector_ops.hpp"

namespace allmin {

namespace {

// BlockSchurSolver as a SUNDIALS direct linear solver (setup and solve are Integrator::Impl's):
// CVODE keeps its own logic of when to evaluate J and refactor, only the factorization and the
// solves are ours.
SUNLinearSolver_Type schur_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID schur_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
int schur_initialize(SUNLinearSolver) {
  return SUNLS_SUCCESS;
}
int schur_free(SUNLinearSolver solver) {
  solver->content = nullptr;  // owned by Integrator::Impl
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

// The solver's counters of one stretch of integration added to a total (not `events`).
void add_counts(IntegratorStats& total, const IntegratorStats& part) {
  total.steps += part.steps;
  total.rhs_evaluations += part.rhs_evaluations;
  total.jacobian_evaluations += part.jacobian_evaluations;
  total.error_test_failures += part.error_test_failures;
  total.linear_setups += part.linear_setups;
  total.nonlinear_iterations += part.nonlinear_iterations;
  total.nonlinear_failures += part.nonlinear_failures;
  total.event_evaluations += part.event_evaluations;
}

}  // namespace

struct Integrator::Impl {
  int size;
  RhsFunction rhs;
  IntegratorSettings settings;
  std::function<std::string(int)> state_name;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  N_Vector dydt = nullptr;  // the step hook's derivative
  StepHook step_hook;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  double t = 0;
  JacobianSupport jacobian;
  std::unique_ptr<BlockSchurSolver> schur;
  // With our Jacobian (structured_jacobian()): J, kept here between evaluations (CVODE keeps
  // no copy), and the gamma of the Newton matrix I - gamma J of the last setup.
  Eigen::MatrixXd jacobian_matrix;
  bool have_jacobian = false;
  bool jacobian_factored = false;  // the Schur solver has factored with this J (its pattern)
  double newton_gamma = 0;
  long jacobian_rhs_evaluations = 0;  // right-hand sides inside jacobian.evaluate
  EventSupport events;
  std::vector<int> falling;  // the root finder's report, one entry per event function
  // CVodeReInit zeroes CVODE's counters: those of the integration since reset(), before the
  // last restart.
  IntegratorStats before_restart;
  long events_located = 0;
  bool reuse_jacobian_once = false;  // after a mode switch's restart (switch_modes_at)
  // A mode switch found past the last output (single steps may run ahead of it): handled at
  // the start of the next advance_to, from the interpolant.
  bool switch_pending = false;
  double pending_time = 0;
  // Why the right-hand side failed, reported after the solver returns.
  std::string rhs_failure;
  double rhs_failure_time = 0;

  bool cvode() const { return settings.kind == IntegratorKind::cvode_bdf; }
  // stop_time: infinite for none (always for the fixed step, whose steps are its grid).
  void switch_modes_at(double t_event, double stop_time);
  void reinit(double t_start, double stop_time);  // at (t_start, y)
  IntegratorStats solver_counts() const;          // since the last (re)initialisation
  bool root_return(int flag) const { return flag == (cvode() ? CV_ROOT_RETURN : ARK_ROOT_RETURN); }
  // The k-th derivative of the solver's interpolant at `at` (within its last step) into out.
  void interpolate(double at, int k, N_Vector out) const {
    check(cvode() ? CVodeGetDky(memory, at, k, out) : ERKStepGetDky(memory, at, k, out), "GetDky");
  }
  // Shows the step hook the state y at `at` (the interpolant's derivative as dy/dt).
  void show_step(double at) {
    interpolate(at, 1, dydt);
    step_hook(at, N_VGetArrayPointer(y), N_VGetArrayPointer(dydt));
  }

  // The SUNDIALS callback: calls rhs, turns exceptions and non-finite derivatives into an
  // unrecoverable failure (-1) with a message naming time and state.
  static int callback(double t, N_Vector y, N_Vector ydot, void* user) {
    Impl& self = *static_cast<Impl*>(user);
    const double* in = N_VGetArrayPointer(y);
    double* out = N_VGetArrayPointer(ydot);
    try {
      self.rhs(t, in, out);
    } catch (const std::exception& e) {
      self.fail(t, e.what());
      return -1;
    }
    for (int i = 0; i < self.size; ++i) {
      if (!std::isfinite(out[i])) {
        std::ostringstream message;
        message << "the derivative of state " << self.name(i) << " is " << out[i];
        if (!std::isfinite(in[i])) message << " (the state itself is " << in[i] << ")";
        self.fail(t, message.str());
        return -1;
      }
    }
    return 0;
  }

  // CVODE's linear-system function with our Jacobian: J is evaluated into jacobian_matrix
  // unless CVODE allows the last one (jok). The Schur solver then factors I - gamma J straight
  // from J; for the dense LU it is formed in A. (CVODE's own version keeps a copy of J and,
  // at every setup, copies it into A and scales it: two passes over n^2 entries, 6 % of
  // braking's samples in perf.)
  static int linear_system_callback(double t, N_Vector y, N_Vector fy, SUNMatrix A, booleantype jok,
                                    booleantype* jcur, double gamma, void* user, N_Vector, N_Vector,
                                    N_Vector) {
    Impl& self = *static_cast<Impl*>(user);
    *jcur = SUNFALSE;
    try {
      if (self.reuse_jacobian_once && self.have_jacobian) {
        // The first Newton matrix after a restart: the Jacobian from before the switch (a
        // switch changes only the pairs' friction terms). Not current: if Newton fails
        // with it, CVODE evaluates a fresh one before it cuts the step.
      } else if (!jok || !self.have_jacobian) {
        self.have_jacobian = self.jacobian_factored = false;  // until the evaluation completes
        self.jacobian_rhs_evaluations += self.jacobian.evaluate(
            t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), self.jacobian_matrix.data());
        self.have_jacobian = true;
        *jcur = SUNTRUE;
      }
      self.reuse_jacobian_once = false;
    } catch (const std::exception& e) {
      self.fail(t, e.what());
      return -1;
    }
    self.newton_gamma = gamma;
    if (!self.schur_solver()) {
      // A = I - gamma J, in the order of SUNMatScaleAddI (the same values as CVODE's).
      const Eigen::Index n = self.size;
      Eigen::Map<Eigen::MatrixXd> matrix(SUNDenseMatrix_Data(A), n, n);
      matrix = -gamma * self.jacobian_matrix;
      matrix.diagonal().array() += 1.0;
    }
    return 0;
  }

  // The Schur solver's setup and solve (its SUNLinearSolver's content is this Impl). With our
  // Jacobian it factors I - gamma J from J; with CVODE's difference quotients, the matrix A
  // CVODE formed.
  static int schur_setup(SUNLinearSolver solver, SUNMatrix A) {
    Impl& self = *static_cast<Impl*>(solver->content);
    if (!self.structured_jacobian())
      return self.schur->factorize(SUNDenseMatrix_Data(A)) ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
    self.jacobian_factored = self.schur->factorize_newton(
        self.jacobian_matrix.data(), self.newton_gamma, self.jacobian_factored);
    // Recoverable: CVODE retries with a smaller step.
    return self.jacobian_factored ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  }
  static int schur_solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    N_VScale(1.0, b, x);
    static_cast<Impl*>(solver->content)->schur->solve(N_VGetArrayPointer(x));
    return SUNLS_SUCCESS;
  }

  static int event_callback(double t, N_Vector y, double* g, void* user) {
    Impl& self = *static_cast<Impl*>(user);
    try {
      self.events.evaluate(t, N_VGetArrayPointer(y), g);
    } catch (const std::exception& e) {
      self.fail(t, e.what());
      return -1;
    }
    return 0;
  }
  bool structured_jacobian() const {
    return settings.jacobian == JacobianMethod::structured && jacobian.evaluate;
  }
  bool schur_solver() const {
    return settings.linear_solver == LinearSolverKind::schur && !jacobian.local_blocks.empty();
  }

  std::string name(int i) const {
    std::ostringstream out;  // (string operator+ chains trip GCC 12's false -Wrestrict)
    if (state_name) {
      out << "'" << state_name(i) << "'";
    } else {
      out << "#" << i;
    }
    return out.str();
  }

  void fail(double time, const std::string& message) {
    if (!rhs_failure.empty()) return;
    std::ostringstream out;
    out << "at t = " << time << " s: " << message;
    rhs_failure = out.str();
    rhs_failure_time = time;
  }

  void check(int flag, const char* call) const {
    if (flag < 0) {
      std::ostringstream message;
      message << "SUNDIALS " << call << " failed (" << flag << ")";
      throw IntegrationError(t, message.str());
    }
  }

  // settings.atol_per_state as an N_Vector (the solvers copy it).
  N_Vector absolute_tolerances() {
    if (static_cast<int>(settings.atol_per_state.size()) != size) {
      std::ostringstream message;
      message << "atol_per_state has " << settings.atol_per_state.size() << " entries, the state "
              << size;
      throw IntegrationError(t, message.str());
    }
    if (!atol) {
      atol = N_VNew_Serial(size, context);
      install_fast_serial_ops(atol);
    }
    std::copy(settings.atol_per_state.begin(), settings.atol_per_state.end(),
              N_VGetArrayPointer(atol));
    return atol;
  }

  void destroy() {
    if (memory) cvode() ? CVodeFree(&memory) : ERKStepFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (atol) N_VDestroy(atol);
    if (dydt) N_VDestroy(dydt);
    memory = nullptr, solver = nullptr, matrix = nullptr, y = nullptr, atol = nullptr,
    dydt = nullptr;
  }
};

Integrator::Integrator(int size, RhsFunction rhs, const IntegratorSettings& settings,
                       std::function<std::string(int)> state_name)
    : impl_(std::make_unique<Impl>()) {
  impl_->size = size;
  impl_->rhs = std::move(rhs);
  impl_->settings = settings;
  impl_->state_name = std::move(state_name);
  if (SUNContext_Create(nullptr, &impl_->context) != 0) {
    throw IntegrationError(0, "SUNDIALS context could not be created");
  }
}

Integrator::~Integrator() {
  impl_->destroy();
  if (impl_->context) SUNContext_Free(&impl_->context);
}

void Integrator::set_events(EventSupport events) {
  impl_->events = std::move(events);
}

void Integrator::set_jacobian(JacobianSupport jacobian) {
  impl_->jacobian = std::move(jacobian);
  impl_->schur.reset();
}

void Integrator::reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0) {
  Impl& s = *impl_;
  s.destroy();
  s.t = t0;
  s.jacobian_rhs_evaluations = 0;
  s.rhs_failure.clear();
  s.before_restart = IntegratorStats{};
  s.events_located = 0;
  s.switch_pending = false;
  s.reuse_jacobian_once = s.have_jacobian = s.jacobian_factored = false;
  if (s.cvode() && s.structured_jacobian()) s.jacobian_matrix.resize(s.size, s.size);
  s.y = N_VNew_Serial(s.size, s.context);
  install_fast_serial_ops(s.y);  // the integrators' work vectors are clones of y
  s.dydt = N_VNew_Serial(s.size, s.context);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size) = y0;
  const IntegratorSettings& o = s.settings;
  if (s.cvode()) {
    s.memory = CVodeCreate(CV_BDF, s.context);
    s.check(CVodeInit(s.memory, &Impl::callback, t0, s.y), "CVodeInit");
    s.check(CVodeSetUserData(s.memory, &s), "CVodeSetUserData");
    s.check(CVodeSetErrFile(s.memory, nullptr), "CVodeSetErrFile");  // we report errors
    if (o.atol_per_state.empty()) {
      s.check(CVodeSStolerances(s.memory, o.rtol, o.atol), "CVodeSStolerances");
    } else {
      s.check(CVodeSVtolerances(s.memory, o.rtol, s.absolute_tolerances()), "CVodeSVtolerances");
    }
    // With CVODE's difference-quotient Jacobian, CVODE copies it and forms I - gamma J at
    // every Newton-matrix setup; SUNDIALS' dense versions index column by column (about 27 %
    // of a run of the bundled model).
    s.matrix = SUNDenseMatrix(s.size, s.size, s.context);
    install_fast_dense_ops(s.matrix);  // and its clone, CVODE's saved Jacobian
    if (s.schur_solver()) {
      if (!s.schur) {
        s.schur = std::make_unique<BlockSchurSolver>(s.size, s.jacobian.local_blocks,
                                                     s.jacobian.kinematic_pairs);
      }
      s.solver = SUNLinSolNewEmpty(s.context);
      s.solver->content = &s;
      s.solver->ops->gettype = schur_type;
      s.solver->ops->getid = schur_id;
      s.solver->ops->initialize = schur_initialize;
      s.solver->ops->setup = &Impl::schur_setup;
      s.solver->ops->solve = &Impl::schur_solve;
      s.solver->ops->free = schur_free;
    } else {
      s.solver = SUNLinSol_Dense(s.y, s.matrix, s.context);
    }
    s.check(CVodeSetLinearSolver(s.memory, s.solver, s.matrix), "CVodeSetLinearSolver");
    if (s.structured_jacobian())
      s.check(CVodeSetLinSysFn(s.memory, &Impl::linear_system_callback), "CVodeSetLinSysFn");
    s.check(CVodeSetMaxNumSteps(s.memory, o.max_steps), "CVodeSetMaxNumSteps");
    if (o.max_step > 0) s.check(CVodeSetMaxStep(s.memory, o.max_step), "CVodeSetMaxStep");
    if (o.max_order > 0) s.check(CVodeSetMaxOrd(s.memory, o.max_order), "CVodeSetMaxOrd");
    if (o.jacobian_interval > 0) {
      s.check(CVodeSetJacEvalFrequency(s.memory, o.jacobian_interval), "CVodeSetJacEvalFrequency");
    }
  } else {
    s.memory = ERKStepCreate(&Impl::callback, t0, s.y, s.context);
    if (!s.memory) throw IntegrationError(t0, "SUNDIALS ERKStepCreate failed");
    s.check(ERKStepSetUserData(s.memory, &s), "ERKStepSetUserData");
    s.check(ERKStepSetErrFile(s.memory, nullptr), "ERKStepSetErrFile");  // we report errors
    s.check(ERKStepSetMaxNumSteps(s.memory, o.max_steps), "ERKStepSetMaxNumSteps");
    if (o.kind == IntegratorKind::arkode_erk) {
      s.check(ERKStepSetTableNum(s.memory, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
      if (o.atol_per_state.empty()) {
        s.check(ERKStepSStolerances(s.memory, o.rtol, o.atol), "ERKStepSStolerances");
      } else {
        s.check(ERKStepSVtolerances(s.memory, o.rtol, s.absolute_tolerances()),
                "ERKStepSVtolerances");
      }
      if (o.max_step > 0) s.check(ERKStepSetMaxStep(s.memory, o.max_step), "ERKStepSetMaxStep");
    } else {
      s.check(ERKStepSetTableNum(s.memory, ARKODE_ZONNEVELD_5_3_4), "ERKStepSetTableNum");
      s.check(ERKStepSetFixedStep(s.memory, o.fixed_step), "ERKStepSetFixedStep");
    }
  }
  if (s.events.count > 0) {
    // Only falls through 0 are switches (a margin may start a mode at 0 and rise).
    s.falling.assign(s.events.count, -1);
    if (s.cvode()) {
      s.check(CVodeRootInit(s.memory, s.events.count, &Impl::event_callback), "CVodeRootInit");
      s.check(CVodeSetRootDirection(s.memory, s.falling.data()), "CVodeSetRootDirection");
      s.check(CVodeSetNoInactiveRootWarn(s.memory), "CVodeSetNoInactiveRootWarn");
    } else {
      s.check(ERKStepRootInit(s.memory, s.events.count, &Impl::event_callback), "ERKStepRootInit");
      s.check(ERKStepSetRootDirection(s.memory, s.falling.data()), "ERKStepSetRootDirection");
      s.check(ERKStepSetNoInactiveRootWarn(s.memory), "ERKStepSetNoInactiveRootWarn");
    }
  }
}

void Integrator::restart(double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  Impl& s = *impl_;
  if (!s.memory) return;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size) = y;
  s.t = t;
  s.switch_pending = false;  // a switch past t is located again from (t, y)
  // An infinite stop replaces one reached at t (SUNDIALS 6.4 cannot clear it), now behind t.
  s.reinit(t, s.settings.kind == IntegratorKind::fixed_step ? NAN : INFINITY);
}

void Integrator::Impl::reinit(double t_start, double stop_time) {
  // CVodeReInit zeroes the counters (kept here), ERKStepReset keeps them; stop time (NaN: none).
  if (cvode()) add_counts(before_restart, solver_counts());
  check(cvode() ? CVodeReInit(memory, t_start, y) : ERKStepReset(memory, t_start, y), "ReInit");
  if (!std::isnan(stop_time))
    check(cvode() ? CVodeSetStopTime(memory, stop_time) : ERKStepSetStopTime(memory, stop_time),
          "SetStopTime");
}

// At a located zero of the event functions (the solver returned ROOT_RETURN with y at t):
// switches the modes and, if any changed, restarts the integrator at (t, y).
void Integrator::Impl::switch_modes_at(double t_event, double stop_time) {
  check(cvode() ? CVodeGetRootInfo(memory, falling.data())
                : ERKStepGetRootInfo(memory, falling.data()),
        "GetRootInfo");
  for (int& f : falling) f = f < 0;  // the solver reports a fall as -1
  if (!events.switch_modes(t_event, N_VGetArrayPointer(y), falling.data())) return;
  ++events_located;
  reinit(t_event, std::isfinite(stop_time) ? stop_time : NAN);
  // CVODE evaluates a Jacobian on the first step after a (re)start; the one from just before
  // the switch serves as the Newton matrix (a switch changes only the pairs' friction terms,
  // and a Newton failure brings a fresh one): about 45 right-hand sides saved per switch.
  if (cvode()) reuse_jacobian_once = true;
}

void Integrator::advance_to(double t_out, Eigen::Ref<Eigen::VectorXd> y_out, double stop_time) {
  Impl& s = *impl_;
  if (!s.memory) throw IntegrationError(s.t, "advance_to before reset");
  // SUNDIALS clears a stop time once reached, so it is set again on every call.
  const bool stops = std::isfinite(stop_time) && s.settings.kind != IntegratorKind::fixed_step;
  if (stops) {
    s.check(
        s.cvode() ? CVodeSetStopTime(s.memory, stop_time) : ERKStepSetStopTime(s.memory, stop_time),
        "SetStopTime");
  }
  double t_reached = s.t;
  const auto solver_failure = [&](int flag) {
    if (!s.rhs_failure.empty()) throw IntegrationError(s.rhs_failure_time, s.rhs_failure);
    char* name = s.cvode() ? CVodeGetReturnFlagName(flag) : ERKStepGetReturnFlagName(flag);
    std::ostringstream message;
    message << to_string(s.settings.kind) << " failed at t = " << t_reached << " s: " << name;
    std::free(name);  // SUNDIALS allocates the name
    throw IntegrationError(t_reached, message.str());
  };
  const double stop_or_inf = stops ? stop_time : std::numeric_limits<double>::infinity();
  if (s.switch_pending && t_out < s.pending_time) {
    // Still before the switch found past an earlier output: within the step already taken.
    s.interpolate(t_out, 0, s.y);
    s.t = t_out;
    y_out = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size);
    return;
  }
  if (s.switch_pending) {
    // The switch found past an earlier output: its state from the same interpolant.
    s.switch_pending = false;
    s.interpolate(s.pending_time, 0, s.y);
    s.switch_modes_at(s.pending_time, stop_or_inf);
  }
  if (!s.step_hook) {
    // Goes on after a located mode switch (ROOT_RETURN) and after a stop time reached exactly at
    // an earlier t_out, which stays set and is returned first (TSTOP_RETURN before t_out).
    long switches = 0;
    do {
      const int flag = s.cvode() ? CVode(s.memory, t_out, s.y, &t_reached, CV_NORMAL)
                                 : ERKStepEvolve(s.memory, t_out, s.y, &t_reached, ARK_NORMAL);
      if (flag < 0) solver_failure(flag);
      if (s.root_return(flag)) {
        // Each switch restarts the solver's own step budget: bound them as steps (a cascade of
        // switches must end in an error, not a hang).
        if (++switches > s.settings.max_steps)
          solver_failure(s.cvode() ? CV_TOO_MUCH_WORK : ARK_TOO_MUCH_WORK);
        s.switch_modes_at(t_reached, stop_or_inf);
      }
    } while (t_reached < t_out);
  } else {
    // One accepted step at a time, each shown to the hook, until the internal time passes
    // t_out; then y(t_out) from the same interpolant the NORMAL mode uses.
    double t_internal = t_reached;
    s.check(s.cvode() ? CVodeGetCurrentTime(s.memory, &t_internal)
                      : ERKStepGetCurrentTime(s.memory, &t_internal),
            "GetCurrentTime");
    long steps = 0;
    bool switched_at_t_out = false;
    while (t_internal < t_out) {
      if (++steps > s.settings.max_steps) {
        t_reached = t_internal;
        solver_failure(s.cvode() ? CV_TOO_MUCH_WORK : ARK_TOO_MUCH_WORK);
      }
      const double t_before = t_internal;
      double t_returned = t_internal;
      const int flag = s.cvode() ? CVode(s.memory, t_out, s.y, &t_returned, CV_ONE_STEP)
                                 : ERKStepEvolve(s.memory, t_out, s.y, &t_returned, ARK_ONE_STEP);
      if (flag < 0) {
        t_reached = t_returned;
        solver_failure(flag);
      }
      if (s.root_return(flag)) {
        // y is at the located switch, inside the step just taken: the hook sees that state
        // (the solution up to the switch), then the integration restarts there. Past t_out,
        // y(t_out) comes first from the step's interpolant and the switch waits for the next call.
        if (t_returned > t_before) s.show_step(t_returned);
        if (t_returned > t_out) {
          s.switch_pending = true;
          s.pending_time = t_returned;
          break;
        }
        s.switch_modes_at(t_returned, stop_or_inf);
        t_internal = t_returned;
        switched_at_t_out = t_returned >= t_out;
        continue;
      }
      t_internal = t_returned;                 // ONE_STEP: the new internal time
      if (!(t_internal > t_before)) continue;  // a stop time reached before: no new step
      s.show_step(t_internal);
    }
    // y(t_out) from the interpolant; after a restart exactly at t_out, y is already there.
    if (!switched_at_t_out) s.interpolate(t_out, 0, s.y);
    t_reached = t_out;
  }
  s.t = t_reached;
  y_out = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size);
}

void Integrator::set_step_hook(StepHook hook) {
  impl_->step_hook = std::move(hook);
}

void Integrator::set_max_step(double max_step) {
  impl_->settings.max_step = max_step;
}

void Integrator::set_max_steps(long max_steps) {
  Impl& s = *impl_;
  s.settings.max_steps = max_steps;
  if (s.memory)
    s.check(s.cvode() ? CVodeSetMaxNumSteps(s.memory, max_steps)
                      : ERKStepSetMaxNumSteps(s.memory, max_steps),
            "SetMaxNumSteps");
}

const IntegratorSettings& Integrator::settings() const {
  return impl_->settings;
}

double Integrator::time() const {
  return impl_->t;
}

Eigen::VectorXd Integrator::weighted_local_errors() const {
  const Impl& s = *impl_;
  if (!s.memory) return {};
  N_Vector error = N_VNew_Serial(s.size, s.context);
  N_Vector weight = N_VNew_Serial(s.size, s.context);
  const int flag = s.cvode() ? CVodeGetEstLocalErrors(s.memory, error)
                             : ERKStepGetEstLocalErrors(s.memory, error);
  const int wflag =
      s.cvode() ? CVodeGetErrWeights(s.memory, weight) : ERKStepGetErrWeights(s.memory, weight);
  Eigen::VectorXd out;
  if (flag == 0 && wflag == 0) {
    out = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(error), s.size)
              .cwiseProduct(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(weight), s.size));
  }
  N_VDestroy(error);
  N_VDestroy(weight);
  return out;
}

IntegratorStats Integrator::Impl::solver_counts() const {
  IntegratorStats out;
  long value = 0;
  if (cvode()) {
    CVodeGetNumSteps(memory, &value), out.steps = value;
    CVodeGetNumRhsEvals(memory, &value), out.rhs_evaluations = value;
    CVodeGetNumJacEvals(memory, &value), out.jacobian_evaluations = value;
    CVodeGetNumErrTestFails(memory, &value), out.error_test_failures = value;
    // The Jacobian's own evaluations (CVODE's difference quotients; the caller's are counted
    // in jacobian_rhs_evaluations).
    CVodeGetNumLinRhsEvals(memory, &value), out.rhs_evaluations += value;
    CVodeGetNumLinSolvSetups(memory, &value), out.linear_setups = value;
    CVodeGetNumNonlinSolvIters(memory, &value), out.nonlinear_iterations = value;
    CVodeGetNumNonlinSolvConvFails(memory, &value), out.nonlinear_failures = value;
    if (events.count > 0) CVodeGetNumGEvals(memory, &value), out.event_evaluations = value;
  } else {
    ERKStepGetNumSteps(memory, &value), out.steps = value;
    ERKStepGetNumRhsEvals(memory, &value), out.rhs_evaluations = value;
    ERKStepGetNumErrTestFails(memory, &value), out.error_test_failures = value;
    if (events.count > 0) ERKStepGetNumGEvals(memory, &value), out.event_evaluations = value;
  }
  return out;
}

IntegratorStats Integrator::stats() const {
  const Impl& s = *impl_;
  if (!s.memory) return {};
  IntegratorStats out = s.before_restart;
  add_counts(out, s.solver_counts());
  out.rhs_evaluations += s.jacobian_rhs_evaluations;
  out.events = s.events_located;
  return out;
}

}  // namespace allmin
