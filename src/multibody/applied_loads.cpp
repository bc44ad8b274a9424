#include "multibody/applied_loads.hpp"

#include <cassert>

namespace allmin {

void clear_applied_loads(Data& data) {
  for (Vec6& w : data.body_applied_wrench) w.setZero();
}

void apply_force([[maybe_unused]] const Model& model, Data& data, int body, const Vec3& point,
                 const Vec3& force, Frame force_frame) {
  assert(body >= 0 && body < model.nbody());
  const Vec3 f =
      force_frame == Frame::world ? Vec3(data.body_pose[body].R.transpose() * force) : force;
  Vec6& w = data.body_applied_wrench[body];
  w.head<3>() += point.cross(f);
  w.tail<3>() += f;
}

void apply_torque([[maybe_unused]] const Model& model, Data& data, int body, const Vec3& torque,
                  Frame torque_frame) {
  assert(body >= 0 && body < model.nbody());
  data.body_applied_wrench[body].head<3>() +=
      torque_frame == Frame::world ? Vec3(data.body_pose[body].R.transpose() * torque) : torque;
}

void generalized_applied_forces(const Model& model, Data& data, Eigen::Ref<Eigen::VectorXd> out) {
  assert(out.size() == model.nv);
  for (int b = 0; b < model.nbody(); ++b) data.body_force[b] = data.body_applied_wrench[b];
  for (auto it = model.joint_order.rbegin(); it != model.joint_order.rend(); ++it) {
    const int child = model.joint_child[*it];
    const int first = model.joint_dofadr[*it];
    for (int k = first; k < first + model.joint_dofnum[*it]; ++k) {
      out[k] = data.dof_motion[k].dot(data.body_force[child]);
    }
    data.body_force[model.joint_parent[*it]] +=
        force_to_parent(data.body_in_parent[child], data.body_force[child]);
  }
  if (model.root_mode == RootMode::free) {
    const Vec6& f = data.body_force[model.root_body];
    out.head<3>() = f.tail<3>();
    out.segment<3>(3) = f.head<3>();
  }
}

}  // namespace allmin
