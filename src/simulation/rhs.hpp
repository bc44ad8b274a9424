// The right-hand side dy/dt = f(t, y) of the whole model (seed eqs. 1-9), through the named
// stages: kinematics -> muscle paths & moment arms -> muscles -> controllers -> activation ->
// joint limits -> dynamics. Inputs besides (t, y): the (open-loop) stimulation u in
// data.muscle_excitation (controllers replace the entries of the muscles they control),
// external loads in data.body_external_wrench (set by the caller; prescribed loads and contact
// forces are added to them into data.body_applied_wrench), and for a prescribed root its
// motion, either from options.root_motion at t or as the caller left it in data.root_*. One
// evaluation, no allocation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/data.hpp"
#include "simulation/state.hpp"

namespace allmin {

struct ContactModel;
struct ContactData;
class ControllerSet;
struct PrescribedLoad;
class VehicleMotion;

struct RhsOptions {
  bool muscles = true;       // muscle forces act (their states evolve either way)
  bool joint_limits = true;  // seed eq. 2
  // Contact with the environment (contact/contact.hpp): y then ends with 3 anchor states per
  // pair, and the pair forces are written to *contact_data. Both or neither.
  const ContactModel* contacts = nullptr;
  ContactData* contact_data = nullptr;
  // A prescribed root's motion (sets data.root_* at t), and prescribed loads on bodies.
  const VehicleMotion* root_motion = nullptr;
  const std::vector<PrescribedLoad>* loads = nullptr;
  // Muscle-level controllers (controllers/controller.hpp): the stage between muscle_forces and
  // activation_rates, at time t. Their delay history is fed by the caller (Simulation).
  ControllerSet* controllers = nullptr;
};

// The state layout for a model with these options (contact anchors at the end).
StateLayout state_layout(const Model& model, const RhsOptions& options);

// Evaluates ydot = f(t, y). y and ydot have state_layout(model, options).size entries. Leaves every
// stage's results for state y in `data` (muscle forces, joint-limit forces, accelerations, and
// the stimulation the muscles received in muscle_excitation).
void evaluate_rhs(const Model& model, Data& data, const RhsOptions& options, double t,
                  const double* y, double* ydot);

// evaluate_rhs for a y whose q equals that of the last evaluate_rhs on `data` at the same t
// (velocities, muscle and contact states may differ): the position stages (root motion,
// kinematics_position, muscle paths and moment arms, world inertias, the mass-matrix factor)
// are reused, the rest recomputed. Bit for bit what evaluate_rhs gives, at about half the cost
// (the Jacobian's velocity columns).
void evaluate_rhs_same_positions(const Model& model, Data& data, const RhsOptions& options,
                                 double t, const double* y, double* ydot);

// The contact pairs' friction switch margins at (t, y) (ContactData::switch_margin, copied to
// g): the root motion, kinematics and contact stages only, for the integrators' event location
// (about a tenth of a right-hand side). anchor_rates: scratch of options.contacts->nstate().
void evaluate_friction_switch_margins(const Model& model, Data& data, const RhsOptions& options,
                                      double t, const double* y, double* anchor_rates, double* g);

}  // namespace allmin
