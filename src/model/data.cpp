#include "model/data.hpp"

#include <Eigen/Eigenvalues>

namespace allmin {

Data::Data(const Model& model)
    : body_applied_wrench(model.nbody(), Vec6::Zero()),
      body_pose(model.nbody()),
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
      qdd(VecX::Zero(model.nv)) {
  root_pose = {model.root_rotation, model.root_position};
  for (int b = 0; b < model.nbody(); ++b) {
    const Mat3& I = model.body_inertia[b];
    const bool diagonal = I(0, 1) == 0 && I(0, 2) == 0 && I(1, 2) == 0;
    if (diagonal) {
      body_principal_axes.push_back(Mat3::Identity());
      body_principal_moments.push_back(I.diagonal());
    } else {
      const Eigen::SelfAdjointEigenSolver<Mat3> solver(I);
      body_principal_axes.push_back(solver.eigenvectors());
      body_principal_moments.push_back(solver.eigenvalues());
    }
    body_principal_identity.push_back(diagonal);
  }
}

}  // namespace allmin
