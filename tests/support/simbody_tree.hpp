// The same kinematic tree built in Simbody (the engine under OpenSim), as an independent
// oracle for mass matrix, bias forces and forward dynamics. Only the model's raw description
// (masses, inertias, joint placements, axes, root) is used, never allmin's algorithms.
//
// Coordinates: Simbody's Pin rotates about its frames' z axis and its Universal about x then
// the new y, so each mobilizer's frames are turned to put allmin's axes there. A free root's
// Simbody velocities are u = [w; v] in the ground frame; allmin's are [v; w] in the root
// frame, so u = T v with T = [[0, R], [R, 0]] on that block.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <vector>

#include "allmin/model/model.hpp"

namespace allmin::test {

class SimbodyTree {
 public:
  explicit SimbodyTree(const Model& model)
      : model_(model),
        matter_(system_),
        forces_(system_),
        gravity_(forces_, matter_, to_simtk(model.gravity)) {
    mobods_.resize(model.nbody());
    const int root = model.root_body;
    SimTK::Body::Rigid root_body(mass_properties(root));
    if (model.root_mode == RootMode::free) {
      mobods_[root] = SimTK::MobilizedBody::Free(matter_.Ground(), SimTK::Transform(), root_body,
                                                 SimTK::Transform());
    } else {
      mobods_[root] = SimTK::MobilizedBody::Weld(
          matter_.Ground(), transform(model.root_rotation, model.root_position), root_body,
          SimTK::Transform());
    }
    for (const int j : model.joint_order) {
      const int child = model.joint_child[j];
      SimTK::MobilizedBody& parent = mobods_[model.joint_parent[j]];
      SimTK::Body::Rigid body(mass_properties(child));
      const int dof = model.joint_dofadr[j];
      const Mat3& RJ = model.joint_rotation[j];
      const Vec3& location = model.joint_location[j];
      switch (model.joint_type[j]) {
        case JointType::revolute: {
          const Mat3 B = basis_with_z(model.dof_axis[dof]);
          mobods_[child] = SimTK::MobilizedBody::Pin(parent, transform(RJ * B, location), body,
                                                     transform(B, Vec3::Zero()));
          break;
        }
        case JointType::universal: {
          Mat3 B;
          B << model.dof_axis[dof], model.dof_axis[dof + 1],
              model.dof_axis[dof].cross(model.dof_axis[dof + 1]);
          mobods_[child] = SimTK::MobilizedBody::Universal(parent, transform(RJ * B, location),
                                                           body, transform(B, Vec3::Zero()));
          break;
        }
        case JointType::fixed:
          mobods_[child] =
              SimTK::MobilizedBody::Weld(parent, transform(RJ, location), body, SimTK::Transform());
          break;
      }
    }
    system_.realizeTopology();
    state_ = system_.getDefaultState();
  }

  // Sets Simbody's state from allmin's (q, qd), converting a free root's coordinates.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const int offset = model_.nq - model_.nv;
    if (model_.root_mode == RootMode::free) {
      const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
      R_root_ = quat.normalized().toRotationMatrix();
      const auto& free = SimTK::MobilizedBody::Free::downcast(mobods_[model_.root_body]);
      free.setQToFitTransform(state_, transform(R_root_, q.head<3>()));
      free.setUToFitVelocity(state_, SimTK::SpatialVec(to_simtk(R_root_ * qd.segment<3>(3)),
                                                       to_simtk(R_root_ * qd.head<3>())));
    }
    for (int j = 0; j < model_.njoint(); ++j) {
      const SimTK::MobilizedBody& mobod = mobods_[model_.joint_child[j]];
      for (int k = 0; k < model_.joint_dofnum[j]; ++k) {
        const int dof = model_.joint_dofadr[j] + k;
        mobod.setOneQ(state_, SimTK::MobilizerQIndex(k), q[dof + offset]);
        mobod.setOneU(state_, SimTK::MobilizerUIndex(k), qd[dof]);
      }
    }
    qd_ = qd;
    system_.realize(state_, SimTK::Stage::Dynamics);
  }

  Eigen::MatrixXd mass_matrix() const {
    SimTK::Matrix M;
    matter_.calcM(state_, M);
    const Eigen::MatrixXd P = permutation_T();
    return P.transpose() * to_eigen(M) * P;
  }

  // C(q, qd) in allmin's coordinates: Simbody's residual with zero accelerations less gravity.
  Eigen::VectorXd bias_forces() const {
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(
        state_, SimTK::Vector(matter_.getNumMobilities(), 0.0),
        system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics),
        SimTK::Vector(matter_.getNumMobilities(), 0.0), residual);
    SimTK::Matrix M;
    matter_.calcM(state_, M);
    // c_allmin = T^T (c_simbody + M dT/dt v).
    return permutation_T().transpose() * (to_eigen(residual) + to_eigen(M) * Tdot_v());
  }

  // qdd in allmin's coordinates for generalized forces tau (allmin's coordinates).
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& tau) const {
    const Eigen::MatrixXd T = permutation_T();
    // tau_allmin = T^T tau_simbody and T is orthogonal.
    const Eigen::VectorXd tau_sb = T * tau;
    SimTK::Vector mobility_forces(matter_.getNumMobilities());
    for (int i = 0; i < tau_sb.size(); ++i) mobility_forces[i] = tau_sb[i];
    SimTK::Vector udot;
    SimTK::Vector_<SimTK::SpatialVec> A_GB;
    matter_.calcAccelerationIgnoringConstraints(
        state_, mobility_forces, system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics), udot,
        A_GB);
    // udot = T vdot + dT/dt v.
    return T.transpose() * (to_eigen(udot) - Tdot_v());
  }

  // For timing Simbody's own work (fixed roots only, where each DoF is one q and one u):
  // set q, u and the mobility forces, realize through Dynamics, solve for udot.
  double forward_dynamics_raw(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& tau) {
    set_raw(q, &qd);
    for (int d = 0; d < model_.nv; ++d) mobility_forces_[u_of_dof_[d]] = tau[d];
    system_.realize(state_, SimTK::Stage::Dynamics);
    matter_.calcAccelerationIgnoringConstraints(
        state_, mobility_forces_, system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics), udot_,
        A_GB_);
    return udot_[0];
  }

  // For time stepping (fixed roots): the system, and the default state (time 0) set to
  // allmin's (q, qd); integrators copy it.
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::State& state_at(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    set_raw(q, &qd);
    state_.setTime(0);
    return state_;
  }
  // q of state `s` in allmin's DoF order (fixed roots).
  void get_q(const SimTK::State& s, Eigen::VectorXd& q) const {
    q.resize(model_.nv);
    for (int d = 0; d < model_.nv; ++d) {
      const int j = model_.dof_joint[d];
      q[d] = mobods_[model_.joint_child[j]].getOneQ(
          s, SimTK::MobilizerQIndex(d - model_.joint_dofadr[j]));
    }
  }

  double mass_matrix_raw(const Eigen::VectorXd& q) {
    set_raw(q, nullptr);
    system_.realize(state_, SimTK::Stage::Position);
    matter_.calcM(state_, M_);
    return M_(0, 0);
  }

 private:
  void set_raw(const Eigen::VectorXd& q, const Eigen::VectorXd* qd) {
    if (u_of_dof_.empty()) {
      for (int d = 0; d < model_.nv; ++d) {
        const int j = model_.dof_joint[d];
        u_of_dof_.push_back(mobods_[model_.joint_child[j]].getFirstUIndex(state_) +
                            (d - model_.joint_dofadr[j]));
      }
      mobility_forces_.resize(matter_.getNumMobilities());
      mobility_forces_ = 0;
    }
    // Through MobilizedBody's (library) setters: code that inlines State's invalidation into
    // this translation unit (State::updQ) crashes with Debian's Simbody 3.7 build.
    for (int d = 0; d < model_.nv; ++d) {
      const int j = model_.dof_joint[d];
      const SimTK::MobilizedBody& mobod = mobods_[model_.joint_child[j]];
      const int k = d - model_.joint_dofadr[j];
      mobod.setOneQ(state_, SimTK::MobilizerQIndex(k), q[d]);
      if (qd != nullptr) mobod.setOneU(state_, SimTK::MobilizerUIndex(k), (*qd)[d]);
    }
  }

  static SimTK::Vec3 to_simtk(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
  static SimTK::Transform transform(const Mat3& R, const Vec3& p) {
    SimTK::Mat33 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
    return SimTK::Transform(SimTK::Rotation(m, true), to_simtk(p));
  }
  static Eigen::MatrixXd to_eigen(const SimTK::Matrix& M) {
    Eigen::MatrixXd out(M.nrow(), M.ncol());
    for (int r = 0; r < M.nrow(); ++r)
      for (int c = 0; c < M.ncol(); ++c) out(r, c) = M(r, c);
    return out;
  }
  static Eigen::VectorXd to_eigen(const SimTK::Vector& v) {
    Eigen::VectorXd out(v.size());
    for (int i = 0; i < v.size(); ++i) out[i] = v[i];
    return out;
  }
  // A rotation whose z column is `axis` (for Pin joints).
  static Mat3 basis_with_z(const Vec3& axis) {
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 x = helper.cross(axis).normalized();
    Mat3 B;
    B << x, axis.cross(x), axis;
    return B;
  }
  SimTK::MassProperties mass_properties(int b) const {
    const Mat3& Ic = model_.body_inertia[b];
    const SimTK::Inertia I_com(SimTK::Vec3(Ic(0, 0), Ic(1, 1), Ic(2, 2)),
                               SimTK::Vec3(Ic(0, 1), Ic(0, 2), Ic(1, 2)));
    const SimTK::Vec3 com = to_simtk(model_.body_com[b]);
    return SimTK::MassProperties(model_.body_mass[b], com,
                                 I_com.shiftFromMassCenter(com, model_.body_mass[b]));
  }

  // Maps allmin velocities to Simbody's u (u = T v): per joint the DoFs sit at the mobilizer's
  // first u index; a free root's block is [[0, R], [R, 0]].
  Eigen::MatrixXd permutation_T() const {
    const int n = model_.nv;
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, n);
    if (model_.root_mode == RootMode::free) {
      const int u0 = mobods_[model_.root_body].getFirstUIndex(state_);
      T.block<3, 3>(u0, 3) = R_root_;
      T.block<3, 3>(u0 + 3, 0) = R_root_;
    }
    for (int j = 0; j < model_.njoint(); ++j) {
      const int u0 = mobods_[model_.joint_child[j]].getFirstUIndex(state_);
      for (int k = 0; k < model_.joint_dofnum[j]; ++k) T(u0 + k, model_.joint_dofadr[j] + k) = 1;
    }
    return T;
  }
  // dT/dt v: nonzero only for a free root, [R (w x w); R (w x v)] = [0; R (w x v)].
  Eigen::VectorXd Tdot_v() const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(model_.nv);
    if (model_.root_mode == RootMode::free) {
      const int u0 = mobods_[model_.root_body].getFirstUIndex(state_);
      const Vec3 v = qd_.head<3>(), w = qd_.segment<3>(3);
      out.segment<3>(u0 + 3) = R_root_ * w.cross(v);
    }
    return out;
  }

  const Model& model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::UniformGravity gravity_;
  std::vector<SimTK::MobilizedBody> mobods_;
  SimTK::State state_;
  Mat3 R_root_ = Mat3::Identity();
  Eigen::VectorXd qd_;
  std::vector<int> u_of_dof_;
  SimTK::Vector mobility_forces_, udot_;
  SimTK::Vector_<SimTK::SpatialVec> A_GB_;
  SimTK::Matrix M_;
};

}  // namespace allmin::test
