// A root whose motion is prescribed (RootMode::prescribed): the root body rides on a moving
// frame, e.g. a vehicle seat that brakes or swerves. Its pose, spatial velocity and
// acceleration enter kinematics and dynamics through data.root_*.
#pragma once

#include "allmin/math/piecewise_linear.hpp"
#include "allmin/model/data.hpp"

namespace allmin {

// Sets data.root_* from the classical motion of the root frame in the world: orientation R,
// origin p, angular velocity w and acceleration dw, origin velocity v and acceleration a (all
// world frame).
void set_root_motion(Data& data, const Mat3& R, const Vec3& p, const Vec3& w, const Vec3& v,
                     const Vec3& dw, const Vec3& a);

// The vehicle frame of a prescribed root: the root frame without the root's placement in the
// model (model.root_rotation, root_position), R_v = R R0^T, o_v = p - R_v p0. It moves
// rigidly with the root and coincides with the world wherever the root is at its model
// placement (at t = 0 for VehicleMotion), so vehicle planes and points are written in world
// coordinates of that instant.
Transform vehicle_pose(const Model& model, const Data& data);

// Vehicle motion: the root origin's linear acceleration a(t) (world frame) and an angular
// acceleration alpha(t) about a fixed world axis through the root origin, both
// piecewise-linear in time and integrated exactly from the initial pose and velocities.
class VehicleMotion {
 public:
  struct Profile {
    std::vector<double> times{0.0};
    std::vector<Vec3> linear_acceleration{Vec3::Zero()};  // m/s^2, world
    std::vector<double> angular_acceleration{0.0};        // rad/s^2 about `axis`
    Vec3 axis = Vec3::UnitZ();
    Vec3 initial_velocity = Vec3::Zero();  // m/s, world
    double initial_angular_velocity = 0;   // rad/s about `axis`
  };

  VehicleMotion(const Profile& profile, const Mat3& initial_rotation, const Vec3& initial_position);

  // data.root_* at time t.
  void apply(double t, Data& data) const;

 private:
  PiecewiseLinear<Vec3> a_;
  PiecewiseLinear<double> alpha_;
  Vec3 axis_, v0_, p0_;
  double w0_;
  Mat3 R0_;
};

}  // namespace allmin
