#include "allmin/multibody/applied_loads.hpp"

#include <cassert>

namespace allmin {

void clear_applied_loads(Data& data) {
  for (Vec6& w : data.body_applied_wrench) w.setZero();
}

void apply_force([[maybe_unused]] const Model& model, Data& data, int body, const Vec3& point,
                 const Vec3& force, Frame force_frame) {
  assert(body >= 0 && body < model.nbody());
  const Transform& pose = data.body_pose[body];
  const Vec3 f = force_frame == Frame::world ? force : Vec3(pose.R * force);
  Vec6& w = data.body_applied_wrench[body];
  w.head<3>() += pose.apply(point).cross(f);
  w.tail<3>() += f;
}

void apply_torque([[maybe_unused]] const Model& model, Data& data, int body, const Vec3& torque,
                  Frame torque_frame) {
  assert(body >= 0 && body < model.nbody());
  data.body_applied_wrench[body].head<3>() +=
      torque_frame == Frame::world ? torque : Vec3(data.body_pose[body].R * torque);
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
    data.body_force[model.joint_parent[*it]] += data.body_force[child];
  }
  for (int k = 0; k < model.root_nv(); ++k) {
    out[k] = data.dof_motion[k].dot(data.body_force[model.root_body]);
  }
}

}  // namespace allmin
