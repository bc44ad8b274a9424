#include "allmin/multibody/dynamics.hpp"

#include <cassert>

namespace allmin {
namespace {

// Body inertias in world axes about the world origin (after kinematics_position):
// I_com,world = (R A) diag(d) (R A)^T, shifted by the parallel-axis term.
void world_inertias(const Model& model, Data& data) {
  for (int b = 0; b < model.nbody(); ++b) {
    const Transform& pose = data.body_pose[b];
    const Mat3 axes =
        model.body_principal_identity[b] ? pose.R : Mat3(pose.R * model.body_principal_axes[b]);
    const Vec3& d = model.body_principal_moments[b];
    const double m = model.body_mass[b];
    const Vec3 c = pose.R * model.body_com[b] + pose.p;
    RigidInertia& I = data.body_world_inertia[b];
    I.m = m;
    I.h = m * c;
    // sum_i d_i a_i a_i^T + m (|c|^2 1 - c c^T), the six distinct entries written out: a
    // generic 3x3 product chain costs twice as much here.
    const double mc2 = m * c.squaredNorm();
    for (int r = 0; r < 3; ++r) {
      for (int col = r; col < 3; ++col) {
        double value = d[0] * axes(r, 0) * axes(col, 0) + d[1] * axes(r, 1) * axes(col, 1) +
                       d[2] * axes(r, 2) * axes(col, 2) - m * c[r] * c[col];
        if (r == col) value += mc2;
        I.I(r, col) = I.I(col, r) = value;
      }
    }
  }
}

// Spatial acceleration of the root (world), with gravity as a fictitious upward acceleration
// of the base (RBDA section 5.3), so that no body needs a gravity force.
Vec6 root_acceleration(const Model& model, const Data& data, const ConstVecRef& qdd, bool has_qdd) {
  Vec6 a = Vec6::Zero();
  if (model.root_mode == RootMode::prescribed) a = data.root_acceleration;
  if (model.root_mode == RootMode::free && has_qdd) {
    for (int i = 0; i < 6; ++i) a += data.dof_motion[i] * qdd[i];
  }
  a.tail<3>() -= model.gravity;
  return a;
}

// The recursive Newton-Euler algorithm in world coordinates on the current kinematics and
// world inertias; `has_qdd` false means qdd = 0.
void rnea(const Model& model, Data& data, const ConstVecRef& qdd, bool has_qdd, bool with_applied,
          VecX& tau) {
  const int root = model.root_body;
  const auto body_force = [&](int b) {
    const RigidInertia& I = data.body_world_inertia[b];
    const Vec6& v = data.body_velocity[b];
    Vec6 f = I * data.body_acceleration[b] + cross_force(v, I * v);
    if (with_applied) f -= data.body_applied_wrench[b];
    data.body_force[b] = f;
  };
  data.body_acceleration[root] = root_acceleration(model, data, qdd, has_qdd);
  body_force(root);
  for (const int j : model.joint_order) {
    const int child = model.joint_child[j];
    Vec6 a = data.body_acceleration[model.joint_parent[j]] + data.body_bias_acc[child];
    if (has_qdd) {
      for (int k = model.joint_dofadr[j]; k < model.joint_dofadr[j] + model.joint_dofnum[j]; ++k) {
        a += data.dof_motion[k] * qdd[k];
      }
    }
    data.body_acceleration[child] = a;
    body_force(child);
  }
  // World coordinates: a child's wrench adds to its parent's unchanged.
  for (auto it = model.joint_order.rbegin(); it != model.joint_order.rend(); ++it) {
    const int j = *it;
    const int child = model.joint_child[j];
    for (int k = model.joint_dofadr[j]; k < model.joint_dofadr[j] + model.joint_dofnum[j]; ++k) {
      tau[k] = data.dof_motion[k].dot(data.body_force[child]);
    }
    data.body_force[model.joint_parent[j]] += data.body_force[child];
  }
  for (int k = 0; k < model.root_nv(); ++k) tau[k] = data.dof_motion[k].dot(data.body_force[root]);
}

// CRBA in world coordinates (RBDA section 6.2): the force F = Ic s of a DoF needs no
// transformation on its way up the tree.
void crba(const Model& model, Data& data) {
  MatX& M = data.mass_matrix;
  for (int b = 0; b < model.nbody(); ++b)
    data.body_composite_inertia[b] = data.body_world_inertia[b];
  for (auto it = model.joint_order.rbegin(); it != model.joint_order.rend(); ++it) {
    data.body_composite_inertia[model.joint_parent[*it]] +=
        data.body_composite_inertia[model.joint_child[*it]];
  }
  // Column k: F = Ic s_k once, then M(k, l) = s_l . F for k and every DoF above it (the
  // dof_parent chain: earlier axes of the same joint, then the ancestors' DoFs).
  for (const int k : model.dof_order) {
    const int j = model.dof_joint[k];
    const int body = j >= 0 ? model.joint_child[j] : model.root_body;
    const Vec6 F = data.body_composite_inertia[body] * data.dof_motion[k];
    for (int l = k; l >= 0; l = model.dof_parent[l]) {
      const double value = data.dof_motion[l].dot(F);
      M(k, l) = value;
      M(l, k) = value;
    }
  }
}

}  // namespace

const VecX& inverse_dynamics(const Model& model, Data& data, const ConstVecRef& q,
                             const ConstVecRef& qd, const ConstVecRef& qdd) {
  assert(qdd.size() == model.nv);
  kinematics_position(model, data, q);
  kinematics_velocity(model, data, qd);
  world_inertias(model, data);
  rnea(model, data, qdd, true, true, data.tau);
  return data.tau;
}

const VecX& bias_forces(const Model& model, Data& data, const ConstVecRef& q,
                        const ConstVecRef& qd) {
  kinematics_position(model, data, q);
  kinematics_velocity(model, data, qd);
  world_inertias(model, data);
  rnea(model, data, qd, false, false, data.bias);
  return data.bias;
}

const MatX& mass_matrix(const Model& model, Data& data, const ConstVecRef& q) {
  kinematics_position(model, data, q);
  world_inertias(model, data);
  crba(model, data);
  return data.mass_matrix;
}

void factorize_mass_matrix(const Model& model, Data& data) {
  // In-place M = L^T D L (RBDA Table 6.3); fill-in stays on each DoF's ancestor chain, so
  // the cost is sum(depth^2) rather than nv^3/3. Only the lower triangle is used.
  MatX& H = data.mass_factor;
  H = data.mass_matrix;
  const auto& parent = model.dof_parent;
  for (auto it = model.dof_order.rbegin(); it != model.dof_order.rend(); ++it) {
    const int k = *it;
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const double a = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = parent[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

void solve_mass_matrix(const Model& model, const Data& data, Eigen::Ref<VecX> b) {
  const MatX& H = data.mass_factor;
  const auto& parent = model.dof_parent;
  const auto& order = model.dof_order;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    for (int j = parent[*it]; j >= 0; j = parent[j]) b[j] -= H(*it, j) * b[*it];
  }
  for (const int k : order) b[k] /= H(k, k);
  for (const int k : order) {
    for (int j = parent[k]; j >= 0; j = parent[j]) b[k] -= H(k, j) * b[j];
  }
}

const VecX& forward_dynamics(const Model& model, Data& data, const ConstVecRef& q,
                             const ConstVecRef& qd, const ConstVecRef& tau) {
  assert(tau.size() == model.nv);
  kinematics_position(model, data, q);
  kinematics_velocity(model, data, qd);
  return forward_dynamics_after_kinematics(model, data, tau);
}

const VecX& forward_dynamics_after_kinematics(const Model& model, Data& data,
                                              const ConstVecRef& tau) {
  assert(tau.size() == model.nv);
  world_inertias(model, data);
  // rnea with has_qdd = false ignores its qdd argument (tau only fills the slot).
  rnea(model, data, tau, false, true, data.bias);
  crba(model, data);
  factorize_mass_matrix(model, data);
  data.qdd = tau - data.bias;
  solve_mass_matrix(model, data, data.qdd);
  return data.qdd;
}

const VecX& forward_dynamics_same_positions(const Model& model, Data& data,
                                            const ConstVecRef& tau) {
  assert(tau.size() == model.nv);
  rnea(model, data, tau, false, true, data.bias);
  data.qdd = tau - data.bias;
  solve_mass_matrix(model, data, data.qdd);
  return data.qdd;
}

Energy energy(const Model& model, Data& data, const ConstVecRef& q, const ConstVecRef& qd) {
  kinematics_position(model, data, q);
  kinematics_velocity(model, data, qd);
  world_inertias(model, data);
  Energy e;
  for (int b = 0; b < model.nbody(); ++b) {
    e.kinetic += data.body_world_inertia[b].kinetic_energy(data.body_velocity[b]);
    e.potential -= model.gravity.dot(data.body_world_inertia[b].h);
  }
  return e;
}

}  // namespace allmin
