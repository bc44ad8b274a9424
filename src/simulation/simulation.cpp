#include "simulation/simulation.hpp"

#include <cmath>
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
      y_(Eigen::VectorXd::Zero(layout_.size)),
      scratch_(layout_.size) {
  // The Newton matrix from the model's structure (jacobian.hpp, block_schur_solver.hpp).
  JacobianSupport support;
  support.local_blocks = jacobian_.local_blocks();
  support.evaluate = [this](double t, const double* y, const double*, double* jacobian) {
    return jacobian_.evaluate(
        data_, [this](double tt, const double* yy, double* ydot) { evaluate(tt, yy, ydot); }, t, y,
        jacobian);
  };
  integrator_.set_jacobian(std::move(support));
}

void Simulation::evaluate(double t, const double* y, double* ydot) {
  if (schedule_) schedule_(t, data_.muscle_excitation);
  evaluate_rhs(model_, data_, options_, t, y, ydot);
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
  integrator_.reset(t0, y_);
  started_ = true;
  if (schedule_) schedule_(t0, data_.muscle_excitation);
  evaluate_rhs(model_, data_, options_, t0, y_.data(), scratch_.data());  // stage results at y0
}

const Eigen::VectorXd& Simulation::step(double dt) {
  if (!(dt > 0))
    throw std::invalid_argument("step: dt must be positive, got " + std::to_string(dt));
  return advance_to(time_ + dt);
}

const Eigen::VectorXd& Simulation::advance_to(double t) {
  if (!started_) throw std::logic_error("advance_to before reset");
  if (!(t > time_)) {
    throw std::invalid_argument("advance_to: t = " + std::to_string(t) +
                                " is not after the current time " + std::to_string(time_));
  }
  integrator_.advance_to(t, scratch_);  // throws; y_ and time_ keep the last good state
  y_ = scratch_;
  time_ = t;
  // The integrator's last evaluation may lie past t; evaluate once at (t, y) so that data()
  // and contact_data() describe the returned state.
  if (schedule_) schedule_(t, data_.muscle_excitation);
  evaluate_rhs(model_, data_, options_, t, y_.data(), scratch_.data());
  return y_;
}

}  // namespace allmin
