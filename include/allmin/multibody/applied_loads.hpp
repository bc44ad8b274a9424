// Applied loads (seed eq. 1's external forces F_ext): forces and torques on bodies, given in
// the world or the body frame, accumulated in data.body_applied_wrench as a world-frame
// wrench about the world origin. Applying needs kinematics_position (the body's pose). Inverse and
// forward dynamics include them; generalized_forces() gives their J^T f. Contact (simulation issue)
// and prescribed loads use these entry points.
#pragma once

#include "allmin/multibody/kinematics.hpp"

namespace allmin {

enum class Frame { world, body };

void clear_applied_loads(Data& data);

// Force `force` acting at `point` (body frame) of `body`; `force_frame` says how `force` is
// expressed.
void apply_force(const Model& model, Data& data, int body, const Vec3& point, const Vec3& force,
                 Frame force_frame);

// Pure torque (couple) on `body`.
void apply_torque(const Model& model, Data& data, int body, const Vec3& torque, Frame torque_frame);

// Generalized forces of the applied loads, sum J^T f over bodies, nv entries (after
// kinematics_position). O(n): one backward pass.
void generalized_applied_forces(const Model& model, Data& data, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace allmin
