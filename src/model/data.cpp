#include "model/data.hpp"

namespace allmin {

Data::Data(const Model& model)
    : body_applied_wrench(model.nbody(), Vec6::Zero()),
      body_in_parent(model.nbody()),
      body_pose(model.nbody()),
      dof_motion(model.nv, Vec6::Zero()),
      body_velocity(model.nbody(), Vec6::Zero()),
      body_bias_acc(model.nbody(), Vec6::Zero()),
      body_acceleration(model.nbody(), Vec6::Zero()),
      body_force(model.nbody(), Vec6::Zero()),
      body_composite_inertia(model.nbody()),
      mass_matrix(MatX::Zero(model.nv, model.nv)),
      mass_factor(MatX::Zero(model.nv, model.nv)),
      bias(VecX::Zero(model.nv)),
      tau(VecX::Zero(model.nv)),
      qdd(VecX::Zero(model.nv)) {
  root_pose = {model.root_rotation, model.root_position};
  for (int b = 0; b < model.nbody(); ++b) {
    body_spatial_inertia.push_back(
        RigidInertia::from_com(model.body_mass[b], model.body_com[b], model.body_inertia[b]));
  }
  // A free root's velocity is [v; w] in its own frame; spatial motion vectors are [w; v].
  for (int i = 0; i < model.root_nv(); ++i) {
    dof_motion[i] = Vec6::Zero();
    dof_motion[i][i < 3 ? 3 + i : i - 3] = 1;
  }
}

}  // namespace allmin
