// The right-hand side dy/dt = f(t, y) of the whole model (seed eqs. 1-9), through the named
// stages: kinematics -> muscle paths & moment arms -> muscles -> controllers -> activation ->
// joint limits -> dynamics. Inputs besides (t, y): the model and its environment (contacts,
// vehicle motion, loads, flags; simulation/environment.hpp), the (open-loop) stimulation u in
// data.muscle_excitation (controllers replace the entries of the muscles they control),
// external loads in data.body_external_wrench (set by the caller; prescribed loads and contact
// forces are added to them into data.body_applied_wrench), and for a prescribed root its
// motion, either from environment.root_motion at t or as the caller left it in data.root_*.
// The workspace's friction modes and controllers are read (the controllers' scratch written),
// the contact results written to workspace.contact. One evaluation, no allocation.
#pragma once

#include <Eigen/Core>

#include "allmin/model/data.hpp"
#include "allmin/simulation/environment.hpp"
#include "allmin/simulation/state.hpp"

namespace allmin {

// Whether the controllers' stage runs (skip: u stays the caller's, e.g. for l_CE and dl_CE,
// which do not depend on u).
enum class ControllerStage { run, skip };

// Evaluates ydot = f(t, y). y and ydot have state_layout(model, environment).size entries.
// Leaves every stage's results for state y in `data` (muscle forces, joint-limit forces,
// accelerations, and the stimulation the muscles received in muscle_excitation).
void evaluate_rhs(const Model& model, const Environment& environment, Data& data,
                  Workspace& workspace, double t, const double* y, double* ydot,
                  ControllerStage controllers = ControllerStage::run);

// evaluate_rhs for a y whose q equals that of the last evaluate_rhs on `data` at the same t
// (velocities, muscle and contact states may differ): the position stages (root motion,
// kinematics_position, muscle paths and moment arms, world inertias, the mass-matrix factor)
// are reused, the rest recomputed. Bit for bit what evaluate_rhs gives, at about half the cost
// (the Jacobian's velocity columns).
void evaluate_rhs_same_positions(const Model& model, const Environment& environment, Data& data,
                                 Workspace& workspace, double t, const double* y, double* ydot,
                                 ControllerStage controllers = ControllerStage::run);

// The contact pairs' friction switch margins at (t, y) (ContactData::switch_margin, copied to
// g): the root motion, kinematics and contact stages only, for the integrators' event location
// (about a tenth of a right-hand side). anchor_rates: scratch of environment.contacts.nstate().
void evaluate_friction_switch_margins(const Model& model, const Environment& environment,
                                      Data& data, Workspace& workspace, double t, const double* y,
                                      double* anchor_rates, double* g);

}  // namespace allmin
