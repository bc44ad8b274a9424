// The mutable workspace of a Model (MuJoCo's mjData, Pinocchio's Data): inputs that vary
// over a simulation and everything the computation stages derive from them. Sized once by
// the constructor; no stage allocates. Each field names the stage that fills it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "math/spatial.hpp"
#include "model/model.hpp"

namespace allmin {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

struct Data {
  explicit Data(const Model& model);

  // ---- Inputs ----------------------------------------------------------------------------
  // Root motion for RootMode::prescribed (set_root_motion, multibody/root_motion.hpp): the
  // root frame's pose in the world, its twist and spatial acceleration in its own frame.
  Transform root_pose;
  Vec6 root_twist = Vec6::Zero();
  Vec6 root_acceleration = Vec6::Zero();
  // Applied wrenches [moment; force] on each body, in the body frame about its origin
  // (multibody/applied_loads.hpp); used by inverse and forward dynamics.
  std::vector<Vec6> body_applied_wrench;

  // ---- Constants derived from the model once (constructor) --------------------------------
  std::vector<RigidInertia> body_spatial_inertia;  // about the body origin, body axes

  // ---- Position stage: kinematics_position() ---------------------------------------------
  std::vector<Transform> body_in_parent;  // body frame in its parent's frame (root: world)
  std::vector<Transform> body_pose;       // body frame in the world
  std::vector<Vec6> dof_motion;           // motion subspace column of each DoF, child frame

  // ---- Velocity stage: kinematics_velocity() ---------------------------------------------
  std::vector<Vec6> body_velocity;  // twist, body frame
  std::vector<Vec6> body_bias_acc;  // velocity-product acceleration c_J + v x (S qd), body frame

  // ---- Dynamics: rnea(), mass_matrix(), forward_dynamics() --------------------------------
  // Spatial acceleration, body frame (rnea), with gravity as an upward acceleration of the
  // base (RBDA 5.3): the true acceleration is this minus [0; -R^T g], R the body's rotation.
  std::vector<Vec6> body_acceleration;
  std::vector<Vec6> body_force;  // net joint wrench transmitted to each body (rnea)
  std::vector<RigidInertia> body_composite_inertia;  // subtree inertia (mass_matrix)
  MatX mass_matrix;                                  // M(q), nv x nv
  MatX mass_factor;  // M = L^T D L in place (Featherstone's LTDL), forward_dynamics
  VecX bias;         // C(q, qd): gravity, Coriolis, centrifugal, minus applied loads
  VecX tau;          // generalized forces (rnea output)
  VecX qdd;          // accelerations (forward_dynamics output)
};

}  // namespace allmin
