#include "allmin/multibody/kinematics.hpp"

#include "math/vector_math.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

namespace allmin {

namespace {

// Rodrigues' formula from the sine and cosine of the angle.
Mat3 axis_rotation_sc(const Vec3& axis, double s, double c) {
  const double t = 1 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3 R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

}  // namespace

Mat3 axis_rotation(const Vec3& axis, double angle) {
  return axis_rotation_sc(axis, std::sin(angle), std::cos(angle));
}

namespace {

// R <- R * Rot(axis, angle), given sin and cos of the angle. For a coordinate axis only two columns
// change (12 flops instead of a matrix product).
void rotate_in_place(Mat3& R, const Vec3& axis, int axis_code, double s, double c) {
  if (axis_code == 0) {
    R = R * axis_rotation_sc(axis, s, c);
    return;
  }
  if (axis_code < 0) s = -s;
  // Columns (i, j) rotate in their plane: R Rot_k = [.., c r_i + s r_j, .., -s r_i + c r_j, ..]
  // with (i, j) = (1, 2) for x, (2, 0) for y, (0, 1) for z.
  static constexpr int kFirst[3] = {1, 2, 0}, kSecond[3] = {2, 0, 1};
  const int k = (axis_code > 0 ? axis_code : -axis_code) - 1;
  double* ri = R.col(kFirst[k]).data();
  double* rj = R.col(kSecond[k]).data();
  for (int e = 0; e < 3; ++e) {
    const double a = ri[e], b = rj[e];
    ri[e] = c * a + s * b;
    rj[e] = c * b - s * a;
  }
}

// World motion subspace of a rotation about the world-frame unit axis `w` through `point`.
inline Vec6 rotation_motion(const Vec3& w, const Vec3& point) {
  Vec6 s;
  s << w, point.cross(w);
  return s;
}

}  // namespace

void kinematics_position(const Model& model, Data& data, const ConstVecRef& q) {
  assert(q.size() == model.nq);
  const int root = model.root_body;
  Transform& root_pose = data.body_pose[root];
  switch (model.root_mode) {
    case RootMode::fixed:
      root_pose = {model.root_rotation, model.root_position};
      break;
    case RootMode::prescribed:
      root_pose = data.root_pose;
      break;
    case RootMode::free: {
      // Normalised here so that integration drift of the quaternion never skews the pose.
      root_pose.R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
      root_pose.p = q.head<3>();
      // Velocity [v; w] in the root frame: linear columns move the body, angular columns
      // rotate it about its origin.
      for (int i = 0; i < 3; ++i) {
        data.dof_motion[i] << Vec3::Zero(), root_pose.R.col(i);
        data.dof_motion[3 + i] = rotation_motion(root_pose.R.col(i), root_pose.p);
      }
      break;
    }
  }

  // sin and cos of every joint angle in one batched call (q's joint part follows the root's).
  const int joint_q = model.nq - model.njoint_coordinates();
  sin_cos(q.data() + joint_q, model.njoint_coordinates(), data.joint_sin.data(),
          data.joint_cos.data());

  for (const int j : model.joint_order) {
    const Transform& parent = data.body_pose[model.joint_parent[j]];
    const int dof = model.joint_dofadr[j];
    const int qi = model.joint_qposadr[j];
    Transform& pose = data.body_pose[model.joint_child[j]];
    pose.p = parent.R * model.joint_location[j] + parent.p;
    pose.R = model.joint_rotation_identity[j] ? parent.R : Mat3(parent.R * model.joint_rotation[j]);
    // Each DoF rotates about its axis fixed in the frame turned by the DoFs before it
    // (a universal joint's R = R(a1, q1) R(a2, q2)).
    for (int k = 0; k < model.joint_dofnum[j]; ++k) {
      const Vec3& axis = model.dof_axis[dof + k];
      const int code = model.dof_axis_code[dof + k];
      const Vec3 axis_world = code == 0  ? Vec3(pose.R * axis)
                              : code > 0 ? Vec3(pose.R.col(code - 1))
                                         : Vec3(-pose.R.col(-code - 1));
      data.dof_motion[dof + k] = rotation_motion(axis_world, pose.p);
      rotate_in_place(pose.R, axis, code, data.joint_sin[qi + k - joint_q],
                      data.joint_cos[qi + k - joint_q]);
    }
  }
}

void kinematics_velocity(const Model& model, Data& data, const ConstVecRef& qd) {
  assert(qd.size() == model.nv);
  const int root = model.root_body;
  Vec6& root_velocity = data.body_velocity[root];
  data.body_bias_acc[root].setZero();
  switch (model.root_mode) {
    case RootMode::fixed:
      root_velocity.setZero();
      break;
    case RootMode::prescribed:
      root_velocity = data.root_velocity;
      break;
    case RootMode::free:
      // The root's motion columns move with it: their rate is v x (S qd) = v x v = 0.
      root_velocity.setZero();
      for (int i = 0; i < 6; ++i) root_velocity += data.dof_motion[i] * qd[i];
      break;
  }
  for (const int j : model.joint_order) {
    const int child = model.joint_child[j];
    Vec6 v = data.body_velocity[model.joint_parent[j]];
    Vec6 c = Vec6::Zero();
    // A DoF's axis is fixed in the frame that moves with the velocity before it (equally,
    // after it), so its column changes at the rate v x s.
    for (int k = model.joint_dofadr[j]; k < model.joint_dofadr[j] + model.joint_dofnum[j]; ++k) {
      const Vec6 joint_velocity = data.dof_motion[k] * qd[k];
      v += joint_velocity;
      c += cross_motion(v, joint_velocity);
    }
    data.body_velocity[child] = v;
    data.body_bias_acc[child] = c;
  }
}

Vec3 center_of_mass(const Model& model, const Data& data) {
  Vec3 sum = Vec3::Zero();
  for (int b = 0; b < model.nbody(); ++b) {
    sum += model.body_mass[b] * data.body_pose[b].apply(model.body_com[b]);
  }
  return sum / model.total_mass();
}

namespace {

// World-frame Jacobian columns [angular; linear velocity of `point`] of every DoF between
// `body` and the world; `sink(dof, angular, linear)` receives them.
template <class Sink>
void jacobian_columns(const Model& model, const Data& data, int body, const Vec3& point,
                      Sink&& sink) {
  for (int b = body; b >= 0; b = model.body_parent[b]) {
    const int j = model.body_joint[b];
    const int first = j >= 0 ? model.joint_dofadr[j] : 0;
    const int count = j >= 0 ? model.joint_dofnum[j] : model.root_nv();
    for (int dof = first; dof < first + count; ++dof) {
      const Vec6& s = data.dof_motion[dof];
      sink(dof, s.head<3>(), Vec3(s.tail<3>() + s.head<3>().cross(point)));
    }
  }
}

}  // namespace

void point_jacobian(const Model& model, const Data& data, int body, const Vec3& point,
                    Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 3 && J.cols() == model.nv);
  J.setZero();
  jacobian_columns(model, data, body, data.body_pose[body].apply(point),
                   [&](int dof, const Vec3&, const Vec3& linear) { J.col(dof) = linear; });
}

void body_jacobian(const Model& model, const Data& data, int body, Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 6 && J.cols() == model.nv);
  J.setZero();
  jacobian_columns(
      model, data, body, data.body_pose[body].p,
      [&](int dof, const Vec3& angular, const Vec3& linear) { J.col(dof) << angular, linear; });
}

Vec3 point_velocity(const Data& data, int body, const Vec3& point_world) {
  const Vec6& v = data.body_velocity[body];
  return v.tail<3>() + v.head<3>().cross(point_world);
}

}  // namespace allmin
