// Prescribed root motion: exact integrals of piecewise-linear profiles and the vehicle
// frame's twist and acceleration against finite differences of its pose.
#include <gtest/gtest.h>

#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/root_motion.hpp"

namespace allmin {
namespace {

TEST(PiecewiseLinear, IntegralsMatchQuadrature) {
  const PiecewiseLinear<double> f({0.1, 0.4, 1.0}, {2.0, -1.0, 3.0});
  EXPECT_EQ(f.value(0.0), 2.0);
  EXPECT_EQ(f.value(2.0), 3.0);
  EXPECT_DOUBLE_EQ(f.value(0.25), 0.5);
  // Trapezoidal quadrature on a fine grid (exact for the piecewise-linear f up to rounding,
  // and O(dt^2) for its integral).
  const double dt = 1e-5;
  double integral = 0, double_integral = 0;
  for (double t = 0; t < 1.5 - dt / 2; t += dt) {
    const double i_next = integral + 0.5 * (f.value(t) + f.value(t + dt)) * dt;
    double_integral += 0.5 * (integral + i_next) * dt;
    integral = i_next;
  }
  EXPECT_NEAR(f.integral(1.5), integral, 1e-9);
  EXPECT_NEAR(f.double_integral(1.5), double_integral, 1e-8);
  EXPECT_NEAR(f.integral(-0.5), -1.0, 1e-15);  // constant 2 before the first knot
}

TEST(VehicleMotion, TwistAndAccelerationAreDerivativesOfThePose) {
  VehicleMotion::Profile profile;
  profile.times = {0.0, 0.1, 0.6};
  profile.linear_acceleration = {Vec3::Zero(), Vec3(-9.81, 1.0, 0), Vec3(-9.81, 0, 0)};
  profile.angular_acceleration = {0.0, 2.0, -1.0};
  profile.axis = Vec3(0, 0.2, 1).normalized();
  profile.initial_velocity = Vec3(13.9, 0, 0);
  profile.initial_angular_velocity = 0.3;
  const VehicleMotion motion(profile, Mat3::Identity(), Vec3(0, 0, 0.6));
  Data a(load_model(bundled_model_path())), b = a, c = a;
  const double h = 1e-5;
  for (double t : {0.05, 0.3, 0.9}) {
    motion.apply(t - h, a);
    motion.apply(t, b);
    motion.apply(t + h, c);
    const Mat3& R = b.root_pose.R;
    // Linear velocity of the origin, world frame.
    const Vec3 v_fd = (c.root_pose.p - a.root_pose.p) / (2 * h);
    const Mat3 W = (c.root_pose.R - a.root_pose.R) / (2 * h) * R.transpose();
    const Vec3 w_fd(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((b.root_velocity.head<3>() - w_fd).norm(), 1e-7);
    // The spatial velocity's linear part is that of the body-fixed point at the world origin.
    EXPECT_LT((b.root_velocity.tail<3>() + w_fd.cross(b.root_pose.p) - v_fd).norm(), 1e-7);
    // World-frame spatial acceleration = d/dt of the spatial velocity.
    const Vec6 dv = (c.root_velocity - a.root_velocity) / (2 * h);
    EXPECT_LT((b.root_acceleration - dv).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace allmin
