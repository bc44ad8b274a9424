// Seed section 1: kinematics of the tree of rigid bodies. Stages, each needing the previous:
// kinematics_position (body poses, joint motion subspaces) -> kinematics_velocity (twists).
// q has model.nq entries, qd model.nv (see Model for the free root's layout).
#pragma once

#include <Eigen/Core>

#include "allmin/model/data.hpp"

namespace allmin {

using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;

void kinematics_position(const Model& model, Data& data, const ConstVecRef& q);
void kinematics_velocity(const Model& model, Data& data, const ConstVecRef& qd);

// World position of the whole-body centre of mass (after kinematics_position).
Vec3 center_of_mass(const Model& model, const Data& data);

// Jacobian of the world-frame velocity of a point fixed on `body` (given in the body frame),
// 3 x nv (after kinematics_position). J must be sized 3 x nv; it is overwritten.
void point_jacobian(const Model& model, const Data& data, int body, const Vec3& point,
                    Eigen::Ref<Eigen::MatrixXd> J);

// Jacobian of the body's [angular velocity; velocity of its origin], world frame, 6 x nv.
void body_jacobian(const Model& model, const Data& data, int body, Eigen::Ref<Eigen::MatrixXd> J);

// World velocity of the body-fixed point at `point_world` (after kinematics_velocity).
Vec3 point_velocity(const Data& data, int body, const Vec3& point_world);

// Rotation by `angle` about the unit vector `axis` (Rodrigues).
Mat3 axis_rotation(const Vec3& axis, double angle);

}  // namespace allmin
