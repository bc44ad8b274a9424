#include "allmin/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "allmin/controllers/controller_spec.hpp"
#include "allmin/controllers/lambda_controller.hpp"
#include "allmin/simulation/rest_state.hpp"

namespace allmin {
namespace {

std::string steps_limit_message(long limit, double t) {
  std::ostringstream out;
  out << "at t = " << t << " s: the run reached its limit of " << limit
      << " internal steps (integrator.max_steps)";
  return out.str();
}

}  // namespace

Simulation::Simulation(const Model& model, Environment environment)
    : model_(model),
      environment_(compile_environment(model, std::move(environment))),
      workspace_(model, environment_),
      layout_(state_layout(model, environment_)),
      data_(model),
      integrator_(
          layout_.size,
          [this](double t, const double* y, double* ydot) { integrator_rhs(t, y, ydot); },
          environment_.integrator, [this](int i) { return state_name(model_, layout_, i); }),
      jacobian_(model_, environment_, workspace_),
      user_max_step_(environment_.integrator.max_step),
      hook_ydot_(layout_.size),
      scratch_(layout_.size),
      event_anchor_rates_(environment_.contacts.nstate()),
      integrated_open_loop_(workspace_.open_loop) {
  // The Newton matrix from the model's structure (jacobian.hpp, block_schur_solver.hpp).
  JacobianSupport support;
  support.local_blocks = jacobian_.local_blocks();
  support.kinematic_pairs = jacobian_.kinematic_pairs();
  support.evaluate = [this](double t, const double* y, const double*, double* jacobian) {
    return jacobian_.evaluate(
        data_, [this](double tt, const double* yy, double* ydot) { evaluate(tt, yy, ydot); },
        [this](double tt, Eigen::VectorXd& u) {
          u = workspace_.open_loop;  // as evaluate() starts
          if (schedule_) schedule_(tt, u);
        },
        t, y, jacobian,
        [this](double tt, const double* yy, double* ydot) {
          evaluate(tt, yy, ydot, ControllerStage::run, true);
        });
  };
  integrator_.set_jacobian(std::move(support));
  if (environment_.has_contacts()) integrator_.set_events(friction_events());
  for (const ControllerSpec& spec : environment_.controllers) add_controller(make_controller(spec));
}

EventSupport Simulation::friction_events() {
  EventSupport events;
  events.count = static_cast<int>(environment_.contacts.pairs.size());
  events.evaluate = [this](double t, const double* y, double* g) {
    evaluate_friction_switch_margins(model_, environment_, data_, workspace_, t, y,
                                     event_anchor_rates_.data(), g);
  };
  events.switch_modes = [this](double, const double*, const int* falling) {
    bool changed = false;
    std::vector<char>& sliding = workspace_.contact.sliding;
    for (size_t i = 0; i < sliding.size(); ++i) {
      if (!falling[i]) continue;
      sliding[i] = !sliding[i];
      changed = true;
    }
    return changed;
  };
  return events;
}

void Simulation::evaluate(double t, const double* y, double* ydot, ControllerStage controllers,
                          bool same_positions) {
  data_.muscle_excitation = workspace_.open_loop;  // same size: no allocation
  if (schedule_) schedule_(t, data_.muscle_excitation);
  const auto stages = same_positions ? evaluate_rhs_same_positions : evaluate_rhs;
  stages(model_, environment_, data_, workspace_, t, y, ydot, controllers);
}

void Simulation::integrator_rhs(double t, const double* y, double* ydot) {
  // Every 16th: a clock read costs about 20 ns, a right-hand side about 10 us.
  if ((++rhs_count_ & 15U) == 0 && deadline_ != Clock::time_point::max() &&
      Clock::now() > deadline_) {
    limit_reached_ = Limit::deadline;
    throw std::runtime_error("the wall-time limit was reached");
  }
  evaluate(t, y, ydot);
}

void Simulation::set_limits(long max_steps, Clock::time_point deadline) {
  step_limit_ = max_steps;
  deadline_ = deadline;
}

void Simulation::add_controller(std::shared_ptr<Controller> controller) {
  const double delay = controller ? controller->delay() : 0;
  const IntegratorSettings& settings = integrator_.settings();
  ControllerSet& controllers = workspace_.controllers;
  if (settings.kind == IntegratorKind::fixed_step && delay > 0 && settings.fixed_step > delay) {
    throw std::invalid_argument(
        "a controller delay of " + std::to_string(delay) + " s is shorter than the fixed step " +
        std::to_string(settings.fixed_step) + " s: delayed signals must come from accepted steps");
  }
  controllers.add(model_, std::move(controller));
  // Steps no longer than the shortest delay: then t - delay never lies past the last
  // accepted step when the integrator evaluates f at t.
  const double limit = controllers.min_positive_delay();
  double max_step = user_max_step_;
  if (limit > 0 && (max_step == 0 || limit < max_step)) max_step = limit;
  integrator_.set_max_step(max_step);
  install_step_hook();
  if (started_) restart(workspace_.time, workspace_.y, true);
}

void Simulation::set_step_observer(StepObserver observer) {
  step_observer_ = std::move(observer);
  install_step_hook();
}

// The integrator's per-step hook, only while someone reads accepted steps: it switches the
// integrator to single steps and costs one right-hand side per step.
void Simulation::install_step_hook() {
  const bool history = workspace_.controllers.needs_accepted_steps();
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
      evaluate(t, y, hook_ydot_.data(), ControllerStage::skip);
      ++history_evaluations_;
      workspace_.controllers.accept_step(model_, t, y + layout_.lce,
                                         hook_ydot_.data() + layout_.lce, data_);
    }
    if (step_observer_) step_observer_(t, y);
  });
}

Eigen::VectorXd Simulation::rest_state(const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                                       std::vector<EquilibriumStatus>* statuses) const {
  Data data(model_);
  return allmin::rest_state(model_, environment_, data, q, gamma, statuses);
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
  Eigen::VectorXd& y = workspace_.y;
  y = y0;
  workspace_.time = t0;
  if (environment_.has_contacts() && !keep_friction_modes) {
    // The modes from the forces at y0, first evaluated as if every pair stuck.
    std::vector<char>& sliding = workspace_.contact.sliding;
    std::fill(sliding.begin(), sliding.end(), 0);
    evaluate(t0, y.data(), scratch_.data(), ControllerStage::skip);
    set_friction_modes_from_forces(environment_.contacts, workspace_.contact);
  }
  integrator_.reset(t0, y);
  integrated_open_loop_ = workspace_.open_loop;
  inputs_changed_ = false;
  history_evaluations_ = 0;
  limit_reached_ = Limit::none;
  started_ = true;
  if (!workspace_.controllers.empty()) {
    // The controllers' history starts from l_CE and dl_CE at y0, which do not depend on u.
    evaluate(t0, y.data(), scratch_.data(), ControllerStage::skip);
    workspace_.controllers.start(model_, t0, data_);
  }
  evaluate(t0, y.data(), scratch_.data());  // stage results at y0
}

void Simulation::set_lambda(int muscle, double lambda, double dlambda) {
  for (const std::shared_ptr<Controller>& c : workspace_.controllers.controllers()) {
    auto* controller = dynamic_cast<LambdaController*>(c.get());
    if (controller == nullptr) continue;
    const std::vector<int>& muscles = controller->muscles();
    const auto at = std::find(muscles.begin(), muscles.end(), muscle);
    if (at == muscles.end()) continue;
    controller->set_lambda(static_cast<size_t>(at - muscles.begin()), lambda, dlambda);
    inputs_changed_ = true;
    return;
  }
  throw std::invalid_argument("set_lambda: muscle " + std::to_string(muscle) +
                              " has no lambda controller");
}

IntegratorStats Simulation::stats() const {
  IntegratorStats out = integrator_.stats();
  out.rhs_evaluations += history_evaluations_;
  return out;
}

const Eigen::VectorXd& Simulation::step(double dt) {
  if (!(dt > 0))
    throw std::invalid_argument("step: dt must be positive, got " + std::to_string(dt));
  return advance_to(workspace_.time + dt);
}

void Simulation::set_breakpoints(std::vector<double> times) {
  for (const double t : times) {
    // (NaN would also break the sort below.)
    if (!std::isfinite(t))
      throw std::invalid_argument("set_breakpoints: a time is " + std::to_string(t) +
                                  ", breakpoints must be finite");
  }
  // The environment's own discontinuities: the belts' retractors lock, controllers set in.
  for (const Belt& belt : environment_.belts.belts)
    if (std::isfinite(belt.retractor.lock_time)) times.push_back(belt.retractor.lock_time);
  for (const ControllerSpec& spec : environment_.controllers)  // and controllers set in
    if (std::isfinite(spec.onset)) times.push_back(spec.onset);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.erase(times.begin(), std::upper_bound(times.begin(), times.end(), 0.0));
  breakpoints_ = std::move(times);
}

const Eigen::VectorXd& Simulation::advance_to(double t) {
  if (!started_) throw std::logic_error("advance_to before reset");
  double& now = workspace_.time;
  if (!(t > now)) {
    throw std::invalid_argument("advance_to: t = " + std::to_string(t) +
                                " is not after the current time " + std::to_string(now));
  }
  if (inputs_changed_ || workspace_.open_loop != integrated_open_loop_) {
    // The integrator may have stepped past `now` with the old inputs and interpolated back:
    // a restart from (now, y) makes the new ones act from `now`, as after a breakpoint there.
    integrator_.restart(now, workspace_.y);
    integrated_open_loop_ = workspace_.open_loop;  // same size: no allocation
    inputs_changed_ = false;
  }
  // To each breakpoint on the way, then to t, always with the next breakpoint as the stop
  // time (the integrator may run ahead of its last output). A breakpoint within rounding of t
  // is t (output times k / rate meet knots such as 0.16 only so).
  const auto rounding = [](double time) { return 1e-12 * std::max(1.0, time); };
  while (now < t) {
    const auto next =
        std::upper_bound(breakpoints_.begin(), breakpoints_.end(), now + rounding(now));
    double stop = next == breakpoints_.end() ? std::numeric_limits<double>::infinity() : *next;
    if (std::abs(stop - t) <= rounding(t)) stop = t;
    const double target = std::min(stop, t);
    if (step_limit_ > 0) {
      // What is left of the run's budget, as this advance's (the integrator counts per call).
      const long left = step_limit_ - integrator_.stats().steps;
      if (left <= 0) {
        limit_reached_ = Limit::max_steps;
        throw IntegrationError(now, steps_limit_message(step_limit_, now));
      }
      integrator_.set_max_steps(std::min(left, environment_.integrator.max_steps));
    }
    // Throws; the workspace keeps the last good state.
    try {
      integrator_.advance_to(target, scratch_, stop);
    } catch (const IntegrationError& e) {
      if (step_limit_ > 0 && integrator_.stats().steps >= step_limit_) {
        limit_reached_ = Limit::max_steps;
        throw IntegrationError(e.time(), steps_limit_message(step_limit_, e.time()));
      }
      throw;
    }
    workspace_.y = scratch_;
    now = target;
  }
  // The integrator's last evaluation may lie past t; evaluate once at (t, y) so that data()
  // and contact_data() describe the returned state.
  evaluate(t, workspace_.y.data(), scratch_.data());
  return workspace_.y;
}

}  // namespace allmin
