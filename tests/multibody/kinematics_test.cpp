// Kinematics: joint rotations, body poses of the test arm worked out by hand, Jacobians and
// twists against finite differences of positions and orientations.
#include <gtest/gtest.h>

#include <numbers>

#include "allmin/multibody/kinematics.hpp"
#include "random_models.hpp"

namespace allmin {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Kinematics, AxisRotationIsRodrigues) {
  EXPECT_TRUE(axis_rotation(Vec3::UnitZ(), kPi / 2)
                  .isApprox((Mat3() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished(), 1e-15));
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  const Mat3 R = axis_rotation(axis, 0.7);
  EXPECT_TRUE(R.isApprox(Eigen::AngleAxisd(0.7, axis).toRotationMatrix(), 1e-15));
  EXPECT_TRUE((R * R.transpose()).isApprox(Mat3::Identity(), 1e-15));
}

TEST(Kinematics, TwoLinkArmPosesByHand) {
  const Model model = load_model(test::data_path("good/two_link_arm.yaml"));
  Data data(model);
  // Shoulder flexion -90 deg about +y lifts the arm forward; elbow flexion -90 deg points the
  // forearm up.
  Eigen::VectorXd q(3);
  q << 0, -kPi / 2, -kPi / 2;
  kinematics_position(model, data, q);
  const Vec3 shoulder(0, -0.2, 1.2 + 0.45);
  EXPECT_TRUE(data.body_pose[1].p.isApprox(shoulder, 1e-15));
  // Elbow 0.3 m in front of the shoulder.
  EXPECT_LT((data.body_pose[2].p - (shoulder + Vec3(0.3, 0, 0))).norm(), 1e-15);
  // The forearm's long axis (-z in its frame) now points up.
  EXPECT_LT((data.body_pose[2].R * Vec3(0, 0, -1) - Vec3(0, 0, 1)).norm(), 1e-15);
  // Abduction 30 deg (axis -x) swings the hanging right arm outwards (-y).
  q << kPi / 6, 0, 0;
  kinematics_position(model, data, q);
  const Vec3 elbow = data.body_pose[2].p;
  EXPECT_LT((elbow - (shoulder + 0.3 * Vec3(0, -std::sin(kPi / 6), -std::cos(kPi / 6)))).norm(),
            1e-15);
}

// Position of the point after moving the state along velocity qd for time h (exact for joint
// DoFs; a free root moves by the exponential of its body twist).
Eigen::VectorXd advance(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        double h) {
  Eigen::VectorXd out = q;
  const int offset = model.nq - model.nv;
  for (int d = model.root_nv(); d < model.nv; ++d) out[d + offset] += h * qd[d];
  if (model.root_mode == RootMode::free) {
    // Body twist (v, w) held constant: exact screw motion, R(h) = R exp(h w), p(h) = p + R G(h) v.
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    const Vec3 v = qd.head<3>(), w = qd.segment<3>(3);
    const double angle = w.norm() * h;
    const Mat3 W = skew(w);
    Mat3 G = Mat3::Identity() * h;  // integral of exp(s W) ds from 0 to h
    const double n = w.norm();
    if (n > 0) {
      G += (1 - std::cos(angle)) / (n * n) * W + (angle - std::sin(angle)) / (n * n * n) * W * W;
    }
    out.head<3>() = q.head<3>() + quat.toRotationMatrix() * G * v;
    const Eigen::Quaterniond turned =
        quat * Eigen::Quaterniond(Eigen::AngleAxisd(angle, n > 0 ? Vec3(w / n) : Vec3::UnitX()));
    out.segment<4>(3) << turned.w(), turned.x(), turned.y(), turned.z();
  }
  return out;
}

TEST(Kinematics, JacobiansAndTwistsMatchFiniteDifferences) {
  // Central differences with h = 1e-6: truncation ~h^2 |x'''| < 1e-11 and rounding ~1e-16/h,
  // so 1e-8 m/s (of velocities ~1 m/s) bounds both.
  std::mt19937 rng(21);
  std::vector<Model> models{load_model(bundled_model_path())};
  for (int t = 0; t < 4; ++t) {
    test::RandomTreeOptions options;
    options.bodies = 6;
    options.free_root = t % 2 == 0;
    models.push_back(load_model(test::write_temp("kin" + std::to_string(t) + ".yaml",
                                                 test::random_tree_yaml(rng, options))));
  }
  const double h = 1e-6;
  for (const Model& model : models) {
    Data data(model), plus(model), minus(model);
    Eigen::MatrixXd Jp(3, model.nv), Jb(6, model.nv);
    Eigen::VectorXd q, qd;
    for (int s = 0; s < 10; ++s) {
      test::random_state(model, rng, q, qd);
      kinematics_position(model, data, q);
      kinematics_velocity(model, data, qd);
      kinematics_position(model, plus, advance(model, q, qd, h));
      kinematics_position(model, minus, advance(model, q, qd, -h));
      for (int b = 0; b < model.nbody(); ++b) {
        const Vec3 point = Vec3::Random() * 0.3;
        point_jacobian(model, data, b, point, Jp);
        const Vec3 fd =
            (plus.body_pose[b].apply(point) - minus.body_pose[b].apply(point)) / (2 * h);
        EXPECT_LT((Jp * qd - fd).norm(), 1e-8) << model.name << " body " << b;
        // Angular velocity from dR/dt = [w]x R (world frame).
        const Mat3 dR = (plus.body_pose[b].R - minus.body_pose[b].R) / (2 * h);
        const Mat3 W = dR * data.body_pose[b].R.transpose();
        const Vec3 w_fd(W(2, 1), W(0, 2), W(1, 0));
        body_jacobian(model, data, b, Jb);
        EXPECT_LT((Jb.topRows<3>() * qd - w_fd).norm(), 1e-8);
        // The spatial velocity of kinematics_velocity agrees with the Jacobian.
        EXPECT_LT((data.body_velocity[b].head<3>() - w_fd).norm(), 1e-8);
        EXPECT_LT((point_velocity(data, b, data.body_pose[b].p) - Jb.bottomRows<3>() * qd).norm(),
                  1e-12);
      }
    }
  }
}

TEST(Kinematics, UnnormalisedQuaternionIsNormalised) {
  std::mt19937 rng(22);
  test::RandomTreeOptions options;
  options.free_root = true;
  const Model model =
      load_model(test::write_temp("quat.yaml", test::random_tree_yaml(rng, options)));
  Data a(model), b(model);
  Eigen::VectorXd q, qd;
  test::random_state(model, rng, q, qd);
  kinematics_position(model, a, q);
  q.segment<4>(3) *= 1.7;
  kinematics_position(model, b, q);
  EXPECT_TRUE(a.body_pose.back().R.isApprox(b.body_pose.back().R, 1e-15));
}

}  // namespace
}  // namespace allmin
