// A running simulation of one model for users' own loops: the state, the stimulation, the
// workspace and an integrator, stepped in time (C++ and Python stepping API). Contact,
// controllers and scenario files build on this (simulation issue).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "contact/contact.hpp"
#include "model/data.hpp"
#include "muscles/equilibrium.hpp"
#include "simulation/integrator.hpp"
#include "simulation/jacobian.hpp"
#include "simulation/rhs.hpp"

namespace allmin {

// Absolute tolerances by state type, for IntegratorSettings::atol_per_state: the states are
// in different units, and the velocities of light, lightly damped DoFs (wrists, neck) would
// otherwise set the step size (docs/simulation.md, "Tolerances").
struct StateTolerances {
  double q = 1e-5;       // rad (m for a free root's position)
  double qd = 1e-3;      // rad/s, m/s
  double lce = 1e-6;     // m
  double gamma = 1e-5;   // calcium level, 0-1
  double anchor = 1e-5;  // m
};
std::vector<double> absolute_tolerances(const StateLayout& layout, const StateTolerances& atol);

class Simulation {
 public:
  // `model` must outlive the simulation. The stimulation starts at 0 for every muscle.
  // `contacts` (copied) adds contact pairs; options.contacts / contact_data are set from it.
  explicit Simulation(const Model& model, const IntegratorSettings& settings = {},
                      const RhsOptions& options = {}, const ContactModel& contacts = {});

  // A state at rest: posture q (nq entries), zero velocities, every muscle at calcium level
  // gamma with its static-equilibrium CE length (equilibrium_lce_for_calcium), contact
  // anchors at the contact points. `statuses`, if given, receives each muscle's equilibrium
  // status.
  Eigen::VectorXd rest_state(const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                             std::vector<EquilibriumStatus>* statuses = nullptr) const;

  // Starts (or restarts) the integration from y0 at t0 (data() and contact_data() then hold
  // the stages' results at y0). Throws std::invalid_argument on a wrong size or non-finite
  // entry.
  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  // Advances by dt > 0 (or to t > time()) and returns the state there; data() and
  // contact_data() then hold the stages' results at that state. Throws IntegrationError
  // (time, state name) on failure; the last good state stays available.
  const Eigen::VectorXd& step(double dt);
  const Eigen::VectorXd& advance_to(double t);

  double time() const { return time_; }
  const Eigen::VectorXd& state() const { return y_; }
  // The stimulation u of each muscle, held constant between steps (a change is a jump the
  // error control sees; reset() afterwards for a clean restart).
  Eigen::VectorXd& excitation() { return data_.muscle_excitation; }
  // Or a stimulation that varies in time: `schedule(t, u)` writes u(t) before every
  // right-hand side (and at every returned state). Empty: the constant excitation().
  using Schedule = std::function<void(double t, Eigen::VectorXd& u)>;
  void set_stimulation_schedule(Schedule schedule) { schedule_ = std::move(schedule); }
  const Model& model() const { return model_; }
  Data& data() { return data_; }
  IntegratorStats stats() const { return integrator_.stats(); }
  const Integrator& integrator() const { return integrator_; }
  const StateLayout& layout() const { return layout_; }
  const ContactData& contact_data() const { return contact_data_; }

 private:
  const Model& model_;
  ContactModel contacts_;
  ContactData contact_data_;
  RhsOptions options_;
  StateLayout layout_;
  Data data_;
  Integrator integrator_;
  StructuredJacobian jacobian_;
  Schedule schedule_;
  Eigen::VectorXd y_, scratch_;
  double time_ = 0;
  bool started_ = false;

  // The right-hand side with its inputs at t (the stimulation schedule), on data_.
  void evaluate(double t, const double* y, double* ydot);
};

}  // namespace allmin
