#include "simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "multibody/kinematics.hpp"
#include "multibody/root_motion.hpp"
#include "muscles/muscle_path.hpp"

namespace allmin {

namespace {

RhsOptions with_contacts(RhsOptions options, const ContactModel& contacts, ContactData& data) {
  options.contacts = contacts.pairs.empty() ? nullptr : &contacts;
  options.contact_data = contacts.pairs.empty() ? nullptr : &data;
  return options;
}

// The contacts, checked and with unit normals (the member initialiser needs a value).
ContactModel validated(const Model& model, ContactModel contacts) {
  validate_contacts(model, contacts);
  return contacts;
}

}  // namespace

Simulation::Simulation(const Model& model, const IntegratorSettings& settings,
                       const RhsOptions& options, const ContactModel& contacts)
    : model_(model),
      contacts_(validated(model, contacts)),
      contact_data_(contacts_),
      options_(with_contacts(options, contacts_, contact_data_)),
      layout_(state_layout(model, options_)),
      data_(model),
      integrator_(
          layout_.size, [this](double t, const double* y, double* ydot) { evaluate(t, y, ydot); },
          settings, [this](int i) { return state_name(model_, i); }),
      jacobian_(model_, options_),
      user_max_step_(settings.max_step),
      open_loop_(Eigen::VectorXd::Zero(model.nmuscle())),
      y_(Eigen::VectorXd::Zero(layout_.size)),
      hook_ydot_(layout_.size),
      scratch_(layout_.size),
      event_anchor_rates_(contacts_.nstate()) {
  // The Newton matrix from the model's structure (jacobian.hpp, block_schur_solver.hpp).
  JacobianSupport support;
  support.local_blocks = jacobian_.local_blocks();
  support.kinematic_pairs = jacobian_.kinematic_pairs();
  support.evaluate = [this](double t, const double* y, const double*, double* jacobian) {
    return jacobian_.evaluate(
        data_, [this](double tt, const double* yy, double* ydot) { evaluate(tt, yy, ydot); },
        [this](double tt, Eigen::VectorXd& u) {
          u = open_loop_;  // as evaluate() starts
          if (schedule_) schedule_(tt, u);
        },
        t, y, jacobian,
        [this](double tt, const double* yy, double* ydot) { evaluate(tt, yy, ydot, true, true); });
  };
  integrator_.set_jacobian(std::move(support));
  if (options_.contacts) integrator_.set_events(friction_events());
}

EventSupport Simulation::friction_events() {
  EventSupport events;
  events.count = static_cast<int>(contacts_.pairs.size());
  events.evaluate = [this](double t, const double* y, double* g) {
    evaluate_friction_switch_margins(model_, data_, options_, t, y, event_anchor_rates_.data(), g);
  };
  events.switch_modes = [this](double, const double*, const int* falling) {
    bool changed = false;
    for (size_t i = 0; i < contacts_.pairs.size(); ++i) {
      if (!falling[i]) continue;
      contact_data_.sliding[i] = !contact_data_.sliding[i];
      changed = true;
    }
    return changed;
  };
  return events;
}

void Simulation::evaluate(double t, const double* y, double* ydot, bool with_controllers,
                          bool same_positions) {
  data_.muscle_excitation = open_loop_;  // same size: no allocation
  if (schedule_) schedule_(t, data_.muscle_excitation);
  const auto stages = same_positions ? evaluate_rhs_same_positions : evaluate_rhs;
  if (with_controllers) {
    stages(model_, data_, options_, t, y, ydot);
  } else {
    RhsOptions open_loop = options_;
    open_loop.controllers = nullptr;
    stages(model_, data_, open_loop, t, y, ydot);
  }
}

void Simulation::add_controller(std::shared_ptr<Controller> controller) {
  const double delay = controller ? controller->delay() : 0;
  const IntegratorSettings& settings = integrator_.settings();
  if (settings.kind == IntegratorKind::fixed_step && delay > 0 && settings.fixed_step > delay) {
    throw std::invalid_argument(
        "a controller delay of " + std::to_string(delay) + " s is shorter than the fixed step " +
        std::to_string(settings.fixed_step) + " s: delayed signals must come from accepted steps");
  }
  controllers_.add(model_, std::move(controller));
  options_.controllers = &controllers_;
  // Steps no longer than the shortest delay: then t - delay never lies past the last
  // accepted step when the integrator evaluates f at t.
  const double limit = controllers_.min_positive_delay();
  double max_step = user_max_step_;
  if (limit > 0 && (max_step == 0 || limit < max_step)) max_step = limit;
  integrator_.set_max_step(max_step);
  install_step_hook();
  if (started_) restart(time_, y_, true);
}

void Simulation::set_step_observer(StepObserver observer) {
  step_observer_ = std::move(observer);
  install_step_hook();
}

// The integrator's per-step hook, only while someone reads accepted steps: it switches the
// integrator to single steps and costs one right-hand side per step.
void Simulation::install_step_hook() {
  const bool history = controllers_.needs_accepted_steps();
  if (!history && !step_observer_) {
    integrator_.set_step_hook({});
    return;
  }
  // The history gets dl_CE = f(t, y) at each accepted state, what an undelayed controller sees
  // there, rather than the interpolant's derivative (for BDF that differs on stiff tendons by
  // up to 0.24 m/s at rtol 1e-6). One right-hand side per step, controllers off (dl_CE does
  // not depend on u).
  integrator_.set_step_hook([this, history](double t, const double* y, const double*) {
    if (history) {
      evaluate(t, y, hook_ydot_.data(), false);
      ++history_evaluations_;
      controllers_.accept_step(model_, t, y + layout_.lce, hook_ydot_.data() + layout_.lce, data_);
    }
    if (step_observer_) step_observer_(t, y);
  });
}

Eigen::VectorXd Simulation::rest_state(const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                                       std::vector<EquilibriumStatus>* statuses) const {
  if (q.size() != model_.nq) {
    throw std::invalid_argument("rest_state: q has " + std::to_string(q.size()) +
                                " entries, the model has nq = " + std::to_string(model_.nq));
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(layout_.size);
  y.head(model_.nq) = q;
  Data data(model_);
  if (options_.root_motion) options_.root_motion->apply(0, data);
  kinematics_position(model_, data, q);
  muscle_paths(model_, data);
  if (statuses) statuses->clear();
  for (int m = 0; m < model_.nmuscle(); ++m) {
    const Equilibrium e = equilibrium_lce_for_calcium(model_.muscle_constants[m], model_.activation,
                                                      data.muscle_length[m], gamma);
    y[layout_.lce + m] = e.l_CE;
    y[layout_.gamma + m] = gamma;
    if (statuses) statuses->push_back(e.status);
  }
  if (options_.contacts) initial_anchors(model_, contacts_, data, y.data() + layout_.contact);
  return y;
}

void Simulation::reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0) {
  restart(t0, y0, false);
}

void Simulation::restart(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0,
                         bool keep_friction_modes) {
  if (y0.size() != layout_.size) {
    throw std::invalid_argument("reset: the state has " + std::to_string(y0.size()) +
                                " entries, the model needs " + std::to_string(layout_.size));
  }
  for (int i = 0; i < layout_.size; ++i) {
    if (!std::isfinite(y0[i])) {
      throw std::invalid_argument("reset: state '" + state_name(model_, i) + "' is " +
                                  std::to_string(y0[i]));
    }
  }
  y_ = y0;
  time_ = t0;
  if (options_.contacts && !keep_friction_modes) {
    // The modes from the forces at y0, first evaluated as if every pair stuck.
    std::fill(contact_data_.sliding.begin(), contact_data_.sliding.end(), 0);
    evaluate(t0, y_.data(), scratch_.data(), false);
    set_friction_modes_from_forces(contacts_, contact_data_);
  }
  integrator_.reset(t0, y_);
  history_evaluations_ = 0;
  started_ = true;
  if (options_.controllers) {
    // The controllers' history starts from l_CE and dl_CE at y0, which do not depend on u.
    evaluate(t0, y_.data(), scratch_.data(), false);
    controllers_.start(model_, t0, data_);
  }
  evaluate(t0, y_.data(), scratch_.data());  // stage results at y0
}

IntegratorStats Simulation::stats() const {
  IntegratorStats out = integrator_.stats();
  out.rhs_evaluations += history_evaluations_;
  return out;
}

const Eigen::VectorXd& Simulation::step(double dt) {
  if (!(dt > 0))
    throw std::invalid_argument("step: dt must be positive, got " + std::to_string(dt));
  return advance_to(time_ + dt);
}

void Simulation::set_breakpoints(std::vector<double> times) {
  for (const double t : times) {
    // (NaN would also break the sort below.)
    if (!std::isfinite(t))
      throw std::invalid_argument("set_breakpoints: a time is " + std::to_string(t) +
                                  ", breakpoints must be finite");
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.erase(times.begin(), std::upper_bound(times.begin(), times.end(), 0.0));
  breakpoints_ = std::move(times);
}

const Eigen::VectorXd& Simulation::advance_to(double t) {
  if (!started_) throw std::logic_error("advance_to before reset");
  if (!(t > time_)) {
    throw std::invalid_argument("advance_to: t = " + std::to_string(t) +
                                " is not after the current time " + std::to_string(time_));
  }
  // To each breakpoint on the way, then to t, always with the next breakpoint as the stop
  // time (the integrator may run ahead of its last output). A breakpoint within rounding of t
  // is t (output times k / rate meet knots such as 0.16 only so).
  const auto rounding = [](double time) { return 1e-12 * std::max(1.0, time); };
  while (time_ < t) {
    const auto next =
        std::upper_bound(breakpoints_.begin(), breakpoints_.end(), time_ + rounding(time_));
    double stop = next == breakpoints_.end() ? std::numeric_limits<double>::infinity() : *next;
    if (std::abs(stop - t) <= rounding(t)) stop = t;
    const double target = std::min(stop, t);
    integrator_.advance_to(target, scratch_, stop);  // throws; y_, time_ keep the last good state
    y_ = scratch_;
    time_ = target;
  }
  // The integrator's last evaluation may lie past t; evaluate once at (t, y) so that data()
  // and contact_data() describe the returned state.
  evaluate(t, y_.data(), scratch_.data());
  return y_;
}

}  // namespace allmin
