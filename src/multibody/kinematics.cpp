#include "multibody/kinematics.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

namespace allmin {

Mat3 axis_rotation(const Vec3& axis, double angle) {
  const double s = std::sin(angle), c = std::cos(angle), t = 1 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3 R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

void kinematics_position(const Model& model, Data& data, const ConstVecRef& q) {
  assert(q.size() == model.nq);
  const int root = model.root_body;
  Transform& root_x = data.body_in_parent[root];
  switch (model.root_mode) {
    case RootMode::fixed:
      root_x = {model.root_rotation, model.root_position};
      break;
    case RootMode::prescribed:
      root_x = data.root_pose;
      break;
    case RootMode::free:
      // Normalised here so that integration drift of the quaternion never skews the pose.
      root_x.R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
      root_x.p = q.head<3>();
      break;
  }
  data.body_pose[root] = root_x;

  for (const int j : model.joint_order) {
    const int child = model.joint_child[j];
    const int dof = model.joint_dofadr[j];
    const int qi = model.joint_qposadr[j];
    Mat3 R = model.joint_rotation[j];
    switch (model.joint_type[j]) {
      case JointType::revolute:
        R = R * axis_rotation(model.dof_axis[dof], q[qi]);
        data.dof_motion[dof] << model.dof_axis[dof], Vec3::Zero();
        break;
      case JointType::universal: {
        // R = R(a1, q1) R(a2, q2): the first axis, seen from the child, turns with q2.
        const Mat3 R2 = axis_rotation(model.dof_axis[dof + 1], q[qi + 1]);
        R = R * axis_rotation(model.dof_axis[dof], q[qi]) * R2;
        data.dof_motion[dof] << R2.transpose() * model.dof_axis[dof], Vec3::Zero();
        data.dof_motion[dof + 1] << model.dof_axis[dof + 1], Vec3::Zero();
        break;
      }
      case JointType::fixed:
        break;
    }
    data.body_in_parent[child] = {R, model.joint_location[j]};
    data.body_pose[child] = data.body_pose[model.joint_parent[j]] * data.body_in_parent[child];
  }
}

void kinematics_velocity(const Model& model, Data& data, const ConstVecRef& qd) {
  assert(qd.size() == model.nv);
  const int root = model.root_body;
  data.body_bias_acc[root].setZero();
  switch (model.root_mode) {
    case RootMode::fixed:
      data.body_velocity[root].setZero();
      break;
    case RootMode::prescribed:
      data.body_velocity[root] = data.root_twist;
      break;
    case RootMode::free:
      data.body_velocity[root] << qd.segment<3>(3), qd.head<3>();
      break;
  }
  for (const int j : model.joint_order) {
    const int child = model.joint_child[j];
    const int dof = model.joint_dofadr[j];
    Vec6 joint_velocity = Vec6::Zero();
    for (int k = 0; k < model.joint_dofnum[j]; ++k) {
      joint_velocity += data.dof_motion[dof + k] * qd[dof + k];
    }
    Vec6& v = data.body_velocity[child];
    v = motion_to_child(data.body_in_parent[child], data.body_velocity[model.joint_parent[j]]) +
        joint_velocity;
    Vec6& c = data.body_bias_acc[child];
    c = cross_motion(v, joint_velocity);
    if (model.joint_type[j] == JointType::universal) {
      // d/dt of the first motion column: (S1 x a2) qd1 qd2.
      c.head<3>() +=
          data.dof_motion[dof].head<3>().cross(model.dof_axis[dof + 1]) * qd[dof] * qd[dof + 1];
    }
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

// Columns of the world-frame Jacobian [angular; linear at `point`] of every DoF between
// `body` and the world; `sink(dof, angular, linear)` receives them.
template <class Sink>
void jacobian_columns(const Model& model, const Data& data, int body, const Vec3& point,
                      Sink&& sink) {
  for (int b = body; b >= 0; b = model.body_parent[b]) {
    const Transform& pose = data.body_pose[b];
    const int j = model.body_joint[b];
    const int first = j >= 0 ? model.joint_dofadr[j] : 0;
    const int count = j >= 0 ? model.joint_dofnum[j] : model.root_nv();
    for (int dof = first; dof < first + count; ++dof) {
      const Vec6& s = data.dof_motion[dof];
      const Vec3 w = pose.R * s.head<3>();
      sink(dof, w, Vec3(pose.R * s.tail<3>() + w.cross(point - pose.p)));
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

}  // namespace allmin
