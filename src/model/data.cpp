#include "allmin/model/data.hpp"

namespace allmin {

Data::Data(const Model& model)
    : body_applied_wrench(model.nbody(), Vec6::Zero()),
      body_external_wrench(model.nbody(), Vec6::Zero()),
      muscle_lce(VecX::Zero(model.nmuscle())),
      muscle_gamma(VecX::Zero(model.nmuscle())),
      muscle_excitation(VecX::Zero(model.nmuscle())),
      body_pose(model.nbody()),
      joint_sin(model.njoint_coordinates()),
      joint_cos(model.njoint_coordinates()),
      dof_motion(model.nv, Vec6::Zero()),
      body_velocity(model.nbody(), Vec6::Zero()),
      body_bias_acc(model.nbody(), Vec6::Zero()),
      body_world_inertia(model.nbody()),
      body_composite_inertia(model.nbody()),
      body_acceleration(model.nbody(), Vec6::Zero()),
      body_force(model.nbody(), Vec6::Zero()),
      mass_matrix(MatX::Zero(model.nv, model.nv)),
      mass_factor(MatX::Zero(model.nv, model.nv)),
      bias(VecX::Zero(model.nv)),
      tau(VecX::Zero(model.nv)),
      joint_limit_force(VecX::Zero(model.nv)),
      generalized_force(VecX::Zero(model.nv)),
      qdd(VecX::Zero(model.nv)),
      path_point_world(model.path_points.size(), Vec3::Zero()),
      path_point_active(model.path_points.size(), 1),
      muscle_length(VecX::Zero(model.nmuscle())),
      muscle_moment_arm(MatXRowMajor::Zero(model.nmuscle(), model.nv)),
      muscle_velocity(VecX::Zero(model.nmuscle())),
      muscle_isometric(VecX::Zero(model.nmuscle())),
      muscle_activity(VecX::Zero(model.nmuscle())),
      muscle_mtu(model.nmuscle()),
      muscle_force(VecX::Zero(model.nmuscle())),
      muscle_dlce(VecX::Zero(model.nmuscle())),
      muscle_dgamma(VecX::Zero(model.nmuscle())),
      muscle_generalized_force(VecX::Zero(model.nv)) {
  root_pose = {model.root_rotation, model.root_position};
  for (int m = 0; m < model.nmuscle(); ++m) muscle_lce[m] = model.muscle_params[m].l_CEopt;
}

}  // namespace allmin
