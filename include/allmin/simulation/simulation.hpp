// A running simulation of one model for users' own loops: the model and its compiled
// environment (immutable), one workspace (the state, the stimulation, the friction modes, the
// controllers) and Data, and an integrator, stepped in time (C++ and Python stepping API).
// Scenario files build on this (simulation issue).
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/controllers/controller.hpp"
#include "allmin/model/data.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/simulation/environment.hpp"
#include "allmin/simulation/integrator.hpp"
#include "allmin/simulation/jacobian.hpp"
#include "allmin/simulation/rhs.hpp"

namespace allmin {

class Simulation {
 public:
  // `model` must outlive the simulation. `environment` is compiled (compile_environment: throws
  // std::invalid_argument on a bad contact entry) and kept; its controllers are added as by
  // add_controller. The stimulation starts at 0 for every muscle.
  explicit Simulation(const Model& model, Environment environment = {});

  // A state at rest (rest_state.hpp) in this simulation's environment: posture q (nq
  // entries), zero velocities, every muscle at calcium level gamma with its static-equilibrium
  // CE length, contact anchors at the contact points (a prescribed root at its pose at t = 0).
  // `statuses`, if given, receives each muscle's equilibrium status.
  Eigen::VectorXd rest_state(const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                             std::vector<EquilibriumStatus>* statuses = nullptr) const;

  // Starts (or restarts) the integration from y0 at t0 (data() and contact_data() then hold
  // the stages' results at y0). Each contact pair's friction mode is set from y0 alone: sliding
  // out of contact and where the spring-damper force reaches mu_s F_n, else sticking
  // (contact/contact.hpp). Throws std::invalid_argument on a wrong size or non-finite entry.
  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  // Advances by dt > 0 (or to t > time()) and returns the state there; data() and
  // contact_data() then hold the stages' results at that state. Throws IntegrationError
  // (time, state name) on failure; the last good state stays available.
  const Eigen::VectorXd& step(double dt);
  const Eigen::VectorXd& advance_to(double t);
  // Times where an input (stimulation, vehicle motion, loads) has a kink: advance_to stops the
  // integrator at each one it passes, so that no step straddles a kink (a step across one is
  // accurate only to first order in its distance from the step's ends, whatever the
  // tolerance). Any order; duplicates and times <= 0 are ignored; a non-finite time throws
  // std::invalid_argument. The belts' lock times are always added (also without a call).
  void set_breakpoints(std::vector<double> times);

  double time() const { return workspace_.time; }
  const Eigen::VectorXd& state() const { return workspace_.y; }
  // The open-loop stimulation u of each muscle, held constant between steps. A change takes
  // effect at time(): the next advance_to sees it and restarts the integrator from the current
  // state (which may have stepped past time() and interpolated back to it). Muscles with a
  // controller get its command instead (hybrid: on top of this); data().muscle_excitation
  // holds the u the muscles received at the current state.
  Eigen::VectorXd& excitation() { return workspace_.open_loop; }
  // The target lambda [m] and dlambda [m/s] of `muscle` under a lambda (or hybrid) controller,
  // from time() on, as a change of excitation(). Throws std::invalid_argument for a muscle
  // without one or a lambda that is not a positive length.
  void set_lambda(int muscle, double lambda, double dlambda);
  // Or a stimulation that varies in time: `schedule(t, u)` writes the open-loop u(t) before
  // every right-hand side (and at every returned state). Empty: the constant excitation().
  using Schedule = std::function<void(double t, Eigen::VectorXd& u)>;
  void set_stimulation_schedule(Schedule schedule) {
    schedule_ = std::move(schedule);
    inputs_changed_ = true;  // from time() on, as a change of excitation()
  }
  // Adds a muscle-level controller (controllers/) to the workspace. Its delayed signals come from
  // the accepted steps; the internal step is limited to the shortest positive delay so that t -
  // delay always lies in the accepted history (a fixed step longer than it is an
  // std::invalid_argument). Lambdas left at their default take the l_CE of the state of the
  // first reset() after the controller was added; added after reset(), the simulation restarts
  // from its current state. Throws std::invalid_argument for a muscle already controlled.
  void add_controller(std::shared_ptr<Controller> controller);
  const ControllerSet& controllers() const { return workspace_.controllers; }
  // Called after every accepted internal step with its time and state (e.g. to log steps or,
  // with integrator().weighted_local_errors(), to see which states limit them). Setting one
  // makes the integrator take single steps; an empty observer removes it.
  using StepObserver = std::function<void(double t, const double* y)>;
  void set_step_observer(StepObserver observer);

  // Bounds on the integration from the next advance_to on, for runs that must end: at most
  // `max_steps` internal steps since reset() in all (stats().steps; 0: none; each advance_to
  // gets what is left, so the whole run is bounded, not one advance), and no right-hand side
  // after `deadline` (the clock is read at every 16th). Reaching one throws IntegrationError
  // from advance_to and limit_reached() says which (until the next reset()).
  enum class Limit { none, max_steps, deadline };
  using Clock = std::chrono::steady_clock;
  void set_limits(long max_steps, Clock::time_point deadline = Clock::time_point::max());
  Limit limit_reached() const { return limit_reached_; }

  const Model& model() const { return model_; }
  const Environment& environment() const { return environment_; }
  const Workspace& workspace() const { return workspace_; }
  Data& data() { return data_; }
  // The integrator's counts since reset(); rhs_evaluations includes the one per accepted step
  // that feeds the controllers' history.
  IntegratorStats stats() const;
  const Integrator& integrator() const { return integrator_; }
  const StateLayout& layout() const { return layout_; }
  const ContactData& contact_data() const { return workspace_.contact; }

 private:
  void install_step_hook();
  // reset(), keeping the friction modes if `keep_friction_modes` (a restart from the current
  // state, e.g. after adding a controller).
  void restart(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0, bool keep_friction_modes);
  // The friction modes' switching events for the integrator (contact pairs only).
  EventSupport friction_events();

  const Model& model_;
  const Environment environment_;
  Workspace workspace_;  // every mutable piece besides data_
  StateLayout layout_;
  Data data_;
  Integrator integrator_;
  StructuredJacobian jacobian_;
  Schedule schedule_;
  StepObserver step_observer_;
  double user_max_step_ = 0;      // the settings' max_step, before the delays limit it
  long history_evaluations_ = 0;  // right-hand sides of the step hook since reset()
  Eigen::VectorXd hook_ydot_, scratch_;
  Eigen::VectorXd event_anchor_rates_;  // scratch of the event functions
  std::vector<double> breakpoints_;     // sorted, unique, > 0
  bool started_ = false;
  // The inputs the integrator's history was computed with: a change restarts it at time().
  Eigen::VectorXd integrated_open_loop_;
  bool inputs_changed_ = false;
  long step_limit_ = 0;  // set_limits
  Clock::time_point deadline_ = Clock::time_point::max();
  unsigned rhs_count_ = 0;
  Limit limit_reached_ = Limit::none;
  // The integrator's right-hand side: evaluate(), with the deadline's check.
  void integrator_rhs(double t, const double* y, double* ydot);

  // The right-hand side at (t, y): the open-loop stimulation, then the stages (the
  // controllers' unless skipped; l_CE and dl_CE do not depend on them).
  // `same_positions`: y has the q of the last evaluation at t (evaluate_rhs_same_positions).
  void evaluate(double t, const double* y, double* ydot,
                ControllerStage controllers = ControllerStage::run, bool same_positions = false);
};

}  // namespace allmin
