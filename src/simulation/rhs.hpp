// The right-hand side dy/dt = f(t, y) of the whole model (seed eqs. 1-9), through the named
// stages: kinematics -> muscle paths & moment arms -> muscles & activation -> joint limits ->
// dynamics. Inputs besides y: the stimulation u in data.muscle_excitation, applied loads in
// data.body_applied_wrench (contact, external forces; set by the caller before each call),
// and for a prescribed root its motion in data.root_*. One evaluation, no allocation.
#pragma once

#include <Eigen/Core>

#include "model/data.hpp"
#include "simulation/state.hpp"

namespace allmin {

struct RhsOptions {
  bool muscles = true;       // muscle forces act (their states evolve either way)
  bool joint_limits = true;  // seed eq. 2
};

// Evaluates ydot = f(t, y). y and ydot have StateLayout(model).size entries. Leaves every
// stage's results for state y in `data` (muscle forces, joint-limit forces, accelerations).
void evaluate_rhs(const Model& model, Data& data, const RhsOptions& options, const double* y,
                  double* ydot);

// A free root's quaternion is normalised inside the kinematics; integrators may renormalise
// y's quaternion between steps with this (no-op for other roots).
void normalize_root_quaternion(const Model& model, double* y);

}  // namespace allmin
