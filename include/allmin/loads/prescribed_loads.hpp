// Prescribed external forces on bodies over time (simulation issue, part 3): a force at a
// body-fixed point and a torque, each a piecewise-linear function of time, given in the world
// or in the body's frame. Applied in the right-hand side after the kinematics, since the
// point's world position and a body-frame load's direction depend on the current pose.
#pragma once

#include <string>
#include <vector>

#include "allmin/math/piecewise_linear.hpp"
#include "allmin/model/data.hpp"
#include "allmin/multibody/applied_loads.hpp"

namespace allmin {

struct PrescribedLoad {
  std::string name;
  int body = -1;
  Vec3 point = Vec3::Zero();                            // body frame, where the force acts
  Frame frame = Frame::world;                           // of force and torque
  PiecewiseLinear<Vec3> force{{0.0}, {Vec3::Zero()}};   // N
  PiecewiseLinear<Vec3> torque{{0.0}, {Vec3::Zero()}};  // N m
};

// Adds every load at time t to data.body_applied_wrench (needs kinematics_position).
void apply_prescribed_loads(const Model& model, Data& data,
                            const std::vector<PrescribedLoad>& loads, double t);

}  // namespace allmin
