// Spatial (6D) algebra after Featherstone, "Rigid Body Dynamics Algorithms" (2008), in the
// structured forms that avoid 6x6 matrix products: a transform is a rotation and a
// translation, a rigid-body inertia is (m, h = m c, I about the frame origin).
//
// Motion vectors are [angular; linear] = [w; v], force vectors [moment; force] = [n; f], both
// expressed in some frame and referred to its origin.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "allmin/math/types.hpp"

namespace allmin {

using Vec6 = Eigen::Matrix<double, 6, 1>;

inline Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Pose of a child frame in a parent frame: x_parent = R x_child + p.
// R = Rz(yaw) Ry(pitch) Rx(roll) from rpy = [roll, pitch, yaw] in rad: the convention of every
// `rpy` in model and scenario files.
inline Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

struct Transform {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  // The composition: pose of frame c in frame a, given this = pose of b in a and bc = c in b.
  Transform operator*(const Transform& bc) const { return {R * bc.R, R * bc.p + p}; }
  Vec3 apply(const Vec3& x) const { return R * x + p; }
};

// Motion vector given in the parent frame -> the same motion in the child frame.
inline Vec6 motion_to_child(const Transform& X, const Vec6& m) {
  Vec6 out;
  const Vec3 w = m.head<3>();
  out.head<3>() = X.R.transpose() * w;
  out.tail<3>() = X.R.transpose() * (m.tail<3>() - X.p.cross(w));
  return out;
}

// Motion vector given in the child frame -> the parent frame.
inline Vec6 motion_to_parent(const Transform& X, const Vec6& m) {
  Vec6 out;
  const Vec3 w = X.R * m.head<3>();
  out.head<3>() = w;
  out.tail<3>() = X.R * m.tail<3>() + X.p.cross(w);
  return out;
}

// Force vector given in the child frame -> the parent frame (X^T in Featherstone's notation).
inline Vec6 force_to_parent(const Transform& X, const Vec6& f) {
  Vec6 out;
  const Vec3 force = X.R * f.tail<3>();
  out.head<3>() = X.R * f.head<3>() + X.p.cross(force);
  out.tail<3>() = force;
  return out;
}

// Spatial cross products: v x m (motion) and v x* f (force).
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  const Vec3 w = v.head<3>();
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
  Vec6 out;
  const Vec3 w = v.head<3>();
  out.head<3>() = w.cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

// Rigid-body spatial inertia about the origin of the frame it is expressed in. Sums of rigid
// bodies (composite inertias) are again of this form.
struct RigidInertia {
  double m = 0;
  Vec3 h = Vec3::Zero();  // m * centre of mass
  Mat3 I = Mat3::Zero();  // rotational inertia about the frame origin

  static RigidInertia from_com(double mass, const Vec3& com, const Mat3& inertia_about_com) {
    const Mat3 c = skew(com);
    return {mass, mass * com, inertia_about_com - mass * c * c};
  }

  Vec6 operator*(const Vec6& v) const {
    Vec6 f;
    const Vec3 w = v.head<3>(), lin = v.tail<3>();
    f.head<3>() = I * w + h.cross(lin);
    f.tail<3>() = m * lin - h.cross(w);
    return f;
  }

  RigidInertia& operator+=(const RigidInertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }

  // This inertia, expressed in the child frame of X, re-expressed in the parent frame.
  RigidInertia to_parent(const Transform& X) const {
    // Shift to the centre of mass, rotate, shift back to the parent origin.
    const Vec3 c_child = m > 0 ? Vec3(h / m) : Vec3::Zero();
    const Mat3 cc = skew(c_child);
    const Mat3 I_com = I + m * cc * cc;
    const Vec3 c_parent = X.R * c_child + X.p;
    const Mat3 cp = skew(c_parent);
    return {m, m * c_parent, X.R * I_com * X.R.transpose() - m * cp * cp};
  }

  double kinetic_energy(const Vec6& v) const { return 0.5 * v.dot((*this) * v); }
};

}  // namespace allmin
