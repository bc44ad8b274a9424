// The mutable workspace of a Model (MuJoCo's mjData, Pinocchio's Data): inputs that vary
// over a simulation and everything the computation stages derive from them. Sized once by
// the constructor; no stage allocates. Each field names the stage that fills it.
//
// Spatial quantities are in world coordinates about the world origin (as MuJoCo does): a
// body's velocity [w; v_O] has v_O the velocity of the body-fixed point at the world origin.
// Then joint motion subspaces, inertias and forces of all bodies share one frame, and the
// recursions need no frame changes between parent and child.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "allmin/math/spatial.hpp"
#include "allmin/model/model.hpp"
#include "allmin/model/mtu_forces.hpp"

namespace allmin {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using MatXRowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Data {
  explicit Data(const Model& model);

  // ---- Inputs ----------------------------------------------------------------------------
  // Root motion for RootMode::prescribed (set_root_motion, multibody/root_motion.hpp): the
  // root frame's pose, its spatial velocity and acceleration (world, about the world origin).
  Transform root_pose;
  Vec6 root_velocity = Vec6::Zero();
  Vec6 root_acceleration = Vec6::Zero();
  // Applied wrenches [moment about the world origin; force] on each body, world frame
  // (multibody/applied_loads.hpp); used by inverse and forward dynamics.
  std::vector<Vec6> body_applied_wrench;
  // External loads for the simulation's right-hand side (simulation/rhs.hpp), which starts
  // body_applied_wrench from them and adds contact forces; same convention.
  std::vector<Vec6> body_external_wrench;

  // Muscle state and stimulation (seed eqs. 3-9): CE length l_CE [m], calcium level gamma and
  // neural stimulation u of each MTU (nmuscle each).
  VecX muscle_lce, muscle_gamma, muscle_excitation;

  // ---- Position stage: kinematics_position() ---------------------------------------------
  std::vector<Transform> body_pose;          // body frame in the world
  std::vector<double> joint_sin, joint_cos;  // of every joint coordinate (q's joint part)
  std::vector<Vec6> dof_motion;              // motion subspace column of each DoF (world)

  // ---- Velocity stage: kinematics_velocity() ---------------------------------------------
  std::vector<Vec6> body_velocity;  // spatial velocity (world)
  std::vector<Vec6> body_bias_acc;  // acceleration from joint velocities alone, sum (v x s qd)

  // ---- Dynamics: rnea(), mass_matrix(), forward_dynamics() --------------------------------
  std::vector<RigidInertia> body_world_inertia;      // about the world origin (world_inertias)
  std::vector<RigidInertia> body_composite_inertia;  // subtree inertia (mass_matrix)
  // Spatial acceleration (world), with gravity as an upward acceleration of the base (RBDA
  // 5.3): the true acceleration is this minus [0; -g].
  std::vector<Vec6> body_acceleration;
  std::vector<Vec6> body_force;  // net wrench transmitted to each body's subtree (rnea)
  MatX mass_matrix;              // M(q), nv x nv
  MatX mass_factor;              // M = L^T D L in place (Featherstone's LTDL), forward_dynamics
  VecX bias;                     // C(q, qd): gravity, Coriolis, centrifugal (minus applied loads
                                 // in forward_dynamics)
  VecX tau;                      // generalized forces (inverse_dynamics output)
  VecX joint_limit_force;        // -f_lmt of seed eq. 2 (evaluate_rhs)
  VecX generalized_force;        // muscles + joint limits, the F of eq. 1 (evaluate_rhs)
  VecX qdd;                      // accelerations (forward_dynamics output)

  // ---- Muscle paths: muscle_paths(), muscle_velocities() (muscles/muscle_path.hpp) --------
  // every path point (an active ellipse: its rim point); complete after muscle_path_points()
  std::vector<Vec3> path_point_world;
  std::vector<char> path_point_active;  // on the path (fixed points always, ellipses if they
                                        // deflect it)
  VecX muscle_length;                   // L_MTU [m]
  MatXRowMajor muscle_moment_arm;       // dL/dq [m/rad], nmuscle x nv; 0 off Model::muscle_dof
  VecX muscle_velocity;                 // dL/dt [m/s]

  // ---- Muscles: muscle_forces(), activation_rates() (muscles/muscle_forces.hpp) -----------
  VecX muscle_isometric;              // F_isom (scratch of muscle_forces: exponent, then exp)
  VecX muscle_activity;               // a (eq. 4)
  std::vector<MtuForces> muscle_mtu;  // every element force, the branch taken
  VecX muscle_force;                  // F_MTU [N]
  VecX muscle_dlce;                   // dl_CE/dt [m/s]
  VecX muscle_dgamma;                 // d gamma/dt [1/s]
  VecX muscle_generalized_force;      // -(dL/dq)^T F_MTU, nv (muscle_generalized_forces)
};

}  // namespace allmin
