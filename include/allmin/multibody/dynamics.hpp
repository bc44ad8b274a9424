// Seed section 1, eq. 1: M(q) qdd + C(q, qd) = F for the tree of rigid bodies, by
// Featherstone's O(n) recursive algorithms (RBDA 2008): the recursive Newton-Euler algorithm
// (inverse dynamics, bias forces), the composite-rigid-body algorithm (mass matrix) and a
// factorization of M that exploits the tree's sparsity (LTDL, RBDA section 6.5).
//
// Every function runs the kinematics stages it needs and writes into `data`; none allocates.
// Gravity and, for RootMode::prescribed, the root's motion (data.root_*) act on every call;
// data.body_applied_wrench acts in inverse_dynamics and forward_dynamics.
#pragma once

#include "allmin/multibody/kinematics.hpp"

namespace allmin {

// tau = M(q) qdd + C(q, qd) - (generalized applied loads). Returns data.tau.
const VecX& inverse_dynamics(const Model& model, Data& data, const ConstVecRef& q,
                             const ConstVecRef& qd, const ConstVecRef& qdd);

// C(q, qd): gravity, Coriolis and centrifugal terms (and the inertial effect of a prescribed
// root motion), without applied loads. Returns data.bias.
const VecX& bias_forces(const Model& model, Data& data, const ConstVecRef& q,
                        const ConstVecRef& qd);

// M(q), symmetric positive definite, nv x nv. Returns data.mass_matrix.
const MatX& mass_matrix(const Model& model, Data& data, const ConstVecRef& q);

// qdd = M^-1 (tau + applied - C). Returns data.qdd.
const VecX& forward_dynamics(const Model& model, Data& data, const ConstVecRef& q,
                             const ConstVecRef& qd, const ConstVecRef& tau);

// The same on kinematics already computed for (q, qd) by kinematics_position and
// kinematics_velocity (a right-hand side that also needs them for the muscle paths).
const VecX& forward_dynamics_after_kinematics(const Model& model, Data& data,
                                              const ConstVecRef& tau);

// The same when only velocities and forces changed since the last forward_dynamics* call on
// `data` (same q, new kinematics_velocity): reuses its world inertias and mass-matrix factor,
// which depend on q alone, and gives the same bits as forward_dynamics_after_kinematics.
const VecX& forward_dynamics_same_positions(const Model& model, Data& data, const ConstVecRef& tau);

// Factorizes data.mass_matrix into data.mass_factor (after mass_matrix), then solves
// M x = b in place using it.
void factorize_mass_matrix(const Model& model, Data& data);
void solve_mass_matrix(const Model& model, const Data& data, Eigen::Ref<VecX> b);

struct Energy {
  double kinetic = 0;    // J, in the world frame (includes a prescribed root's motion)
  double potential = 0;  // J, gravity, zero at the world origin
};
Energy energy(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& qd);

}  // namespace allmin
