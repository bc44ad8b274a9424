// The fixed-size vector and matrix types every layer uses (Eigen), in the bottom layer so that
// math/ needs nothing from model/ and above.
#pragma once

#include <Eigen/Core>

namespace allmin {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace allmin
