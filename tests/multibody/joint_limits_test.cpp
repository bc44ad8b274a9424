// Seed eq. 2 and its sign in the equation of motion.
#include <gtest/gtest.h>

#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/model_file/load_model.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

TEST(JointLimits, Equation2Branches) {
  // Range [-1, 2], k = 100, d = 0.001.
  EXPECT_EQ(limit_element_force(0.5, 3.0, -1, 2, 100, 0.001),
            0.0);  // inside: nothing, not even damping
  EXPECT_EQ(limit_element_force(-1.0, 3.0, -1, 2, 100, 0.001), 0.0);  // on the threshold
  EXPECT_DOUBLE_EQ(limit_element_force(-1.5, 3.0, -1, 2, 100, 0.001), 100 * -0.5 + 0.001 * 3.0);
  EXPECT_DOUBLE_EQ(limit_element_force(2.5, -3.0, -1, 2, 100, 0.001), 100 * 0.5 + 0.001 * -3.0);
  // Zero thresholds: a linear spring-damper on both sides.
  EXPECT_DOUBLE_EQ(limit_element_force(0.2, 1.0, 0, 0, 20, 0.2), 20 * 0.2 + 0.2);
  EXPECT_DOUBLE_EQ(limit_element_force(-0.2, 1.0, 0, 0, 20, 0.2), -20 * 0.2 + 0.2);
}

TEST(JointLimits, GeneralizedForcePushesBackIntoTheRange) {
  const Model model = load_model(test::data_path("good/two_link_arm.yaml"));
  // shoulder_flex_ext range [-100, 10] deg; elbow uses the zero-threshold `soft` law (k 15, d 1).
  Eigen::VectorXd q(3), qd(3), out(3);
  q << 0, 0.5, 0.3;  // shoulder 0.5 rad > 10 deg: beyond the upper limit
  qd << 0, 0, 0;
  joint_limit_forces(model, q, qd, out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_NEAR(out[1], -100 * (0.5 - 10 * std::numbers::pi / 180), 1e-12);
  EXPECT_LT(out[1], 0);  // pushes back down
  EXPECT_NEAR(out[2], -15 * 0.3, 1e-12);
  // Moving further out is resisted by the damper as well.
  qd << 0, 2.0, 0;
  joint_limit_forces(model, q, qd, out);
  EXPECT_NEAR(out[1], -100 * (0.5 - 10 * std::numbers::pi / 180) - 0.001 * 2.0, 1e-12);
}

TEST(JointLimits, FreeRootDofsHaveNoLimitAndJointDofsUseTheirCoordinate) {
  std::string text = test::read_text(test::data_path("good/two_link_arm.yaml"));
  text.replace(text.find("mode: fixed"), 11, "mode: free");
  const Model model = load_model(test::write_temp("free_arm.yaml", text));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq), qd = Eigen::VectorXd::Zero(model.nv);
  q[3] = 1;               // identity quaternion
  q[model.nq - 1] = 0.3;  // the elbow
  Eigen::VectorXd out(model.nv);
  joint_limit_forces(model, q, qd, out);
  EXPECT_EQ(out.head<6>().norm(), 0.0);
  EXPECT_NEAR(out[model.nv - 1], -15 * 0.3, 1e-12);
}

}  // namespace
}  // namespace allmin
