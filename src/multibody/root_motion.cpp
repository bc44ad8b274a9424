#include "allmin/multibody/root_motion.hpp"

#include "allmin/multibody/kinematics.hpp"

namespace allmin {

void set_root_motion(Data& data, const Mat3& R, const Vec3& p, const Vec3& w, const Vec3& v,
                     const Vec3& dw, const Vec3& a) {
  data.root_pose = {R, p};
  // Spatial velocity about the world origin: the body-fixed point there moves at v - w x p.
  data.root_velocity << w, v - w.cross(p);
  // Its time derivative (the world frame does not move): a - dw x p - w x v.
  data.root_acceleration << dw, a - dw.cross(p) - w.cross(v);
}

Transform vehicle_pose(const Model& model, const Data& data) {
  const Mat3 R = data.root_pose.R * model.root_rotation.transpose();
  return {R, data.root_pose.p - R * model.root_position};
}

VehicleMotion::VehicleMotion(const Profile& profile, const Mat3& initial_rotation,
                             const Vec3& initial_position)
    : a_(profile.times, profile.linear_acceleration),
      alpha_(profile.times, profile.angular_acceleration),
      axis_(profile.axis.normalized()),
      v0_(profile.initial_velocity),
      p0_(initial_position),
      w0_(profile.initial_angular_velocity),
      R0_(initial_rotation) {}

void VehicleMotion::apply(double t, Data& data) const {
  const Vec3 a = a_.value(t);
  const Vec3 v = v0_ + a_.integral(t);
  const Vec3 p = p0_ + v0_ * t + a_.double_integral(t);
  const double alpha = alpha_.value(t);
  const double w = w0_ + alpha_.integral(t);
  const double angle = w0_ * t + alpha_.double_integral(t);
  set_root_motion(data, axis_rotation(axis_, angle) * R0_, p, axis_ * w, v, axis_ * alpha, a);
}

}  // namespace allmin
