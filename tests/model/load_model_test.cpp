// Loading a valid model: what the compiled Model holds, checked against values worked out by
// hand from tests/data/good/two_link_arm.yaml.
#include <gtest/gtest.h>

#include <numbers>

#include "allmin/model_file/load_model.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

class TwoLinkArm : public testing::Test {
 protected:
  static std::string base() { return test::read_text(test::data_path("good/two_link_arm.yaml")); }
  Model model = load_model(test::data_path("good/two_link_arm.yaml"));
};

TEST_F(TwoLinkArm, CountsAndNamesInFileOrder) {
  EXPECT_EQ(model.name, "two_link_arm");
  EXPECT_EQ(model.body_names, (std::vector<std::string>{"torso", "upper_arm", "forearm"}));
  EXPECT_EQ(model.joint_names, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_EQ(model.dof_names,
            (std::vector<std::string>{"shoulder_abd_add", "shoulder_flex_ext", "elbow_flex_ext"}));
  EXPECT_EQ(model.muscle_names, (std::vector<std::string>{"flexor", "extensor"}));
  EXPECT_DOUBLE_EQ(model.total_mass(), 33.5);
  EXPECT_EQ(model.root_body, 0);
  EXPECT_EQ(model.root_mode, RootMode::fixed);
  EXPECT_EQ(model.root_position, Vec3(0, 0, 1.2));
  EXPECT_EQ(model.gravity, Vec3(0, 0, -9.81));
}

TEST_F(TwoLinkArm, TreeAndDofAddresses) {
  EXPECT_EQ(model.body_parent, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(model.body_joint, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(model.joint_dofadr, (std::vector<int>{0, 2}));
  EXPECT_EQ(model.joint_dofnum, (std::vector<int>{2, 1}));
  EXPECT_EQ(model.dof_joint, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(model.joint_order, (std::vector<int>{0, 1}));
  EXPECT_EQ(model.joint_type[0], JointType::universal);
  EXPECT_EQ(model.dof_axis[0], Vec3(-1, 0, 0));
}

TEST_F(TwoLinkArm, CentreOfMassAndDistalPointFromD1D2) {
  EXPECT_EQ(model.body_com[1], Vec3(0, 0, -0.15));
  ASSERT_TRUE(model.body_distal[1].has_value());
  EXPECT_EQ(*model.body_distal[1], Vec3(0, 0, -0.3));
  EXPECT_EQ(model.body_com[0], Vec3(0, 0, 0.25));
  EXPECT_FALSE(model.body_distal[0].has_value());
  // The elbow has no `location`: it sits at the upper arm's distal point.
  EXPECT_EQ(model.joint_location[1], Vec3(0, 0, -0.3));
  EXPECT_EQ(model.joint_location[0], Vec3(0, -0.2, 0.45));
}

TEST_F(TwoLinkArm, CylinderInertiaAndExplicitInertia) {
  // Upper arm: m = 2 kg, r = 0.04 m, h = 0.3 m: Ixx = Iyy = m(3r^2 + h^2)/12, Izz = m r^2/2.
  const Mat3& I = model.body_inertia[1];
  EXPECT_NEAR(I(0, 0), 2 * (3 * 0.0016 + 0.09) / 12, 1e-15);
  EXPECT_NEAR(I(1, 1), 2 * (3 * 0.0016 + 0.09) / 12, 1e-15);
  EXPECT_NEAR(I(2, 2), 2 * 0.0016 / 2, 1e-15);
  EXPECT_EQ(I(0, 1), 0);
  const Mat3& F = model.body_inertia[2];
  EXPECT_EQ(F(0, 0), 0.01);
  EXPECT_EQ(F(2, 2), 0.001);
}

TEST_F(TwoLinkArm, RangesInRadiansAndLimitLaws) {
  EXPECT_NEAR(model.dof_range_lower[2], -120 * kDeg, 1e-15);
  EXPECT_NEAR(model.dof_range_upper[2], 10 * kDeg, 1e-15);
  // The elbow uses the passive-spring law: thresholds at zero whatever the range.
  EXPECT_EQ(model.dof_limit_law[2], "soft");
  EXPECT_EQ(model.dof_limit_k[2], 15);
  EXPECT_EQ(model.dof_limit_d[2], 1);
  EXPECT_EQ(model.dof_limit_lower[2], 0);
  EXPECT_EQ(model.dof_limit_upper[2], 0);
  // The shoulder uses the default law with the range as thresholds.
  EXPECT_EQ(model.dof_limit_law[1], "range_of_motion");
  EXPECT_EQ(model.dof_limit_k[1], 100);
  EXPECT_EQ(model.dof_limit_d[1], 0.001);
  EXPECT_NEAR(model.dof_limit_lower[1], -100 * kDeg, 1e-15);
  EXPECT_NEAR(model.dof_limit_upper[1], 10 * kDeg, 1e-15);
}

TEST_F(TwoLinkArm, MuscleParametersWithOverrides) {
  const MuscleParameters& flexor = model.muscle_params[0];
  EXPECT_EQ(flexor.F_max, 1420);
  EXPECT_EQ(flexor.l_CEopt, 0.1885);
  EXPECT_EQ(flexor.dW_asc, 1.0);
  EXPECT_EQ(flexor.l_SEE0, 0.1845);
  EXPECT_EQ(flexor.dW_des, 0.45);
  EXPECT_EQ(flexor.R_SE, 0.01);
  EXPECT_EQ(flexor.dF_SEE0, 0.4);
  const MuscleParameters& extensor = model.muscle_params[1];
  EXPECT_EQ(extensor.dW_des, 0.35);  // overridden
  EXPECT_EQ(extensor.nu_des, 1.5);   // not overridden
  EXPECT_EQ(model.muscle_type[0], "EF");
  EXPECT_EQ(model.muscle_type[1], "");
  EXPECT_EQ(model.activation.M_H, 11.3);
  EXPECT_EQ(model.activation.rho_model, RhoModel::rockenfeller_guenther_2018);
}

TEST_F(TwoLinkArm, MusclePaths) {
  ASSERT_EQ(model.muscle_pathnum, (std::vector<int>{4, 2}));
  EXPECT_EQ(model.muscle_pathadr, (std::vector<int>{0, 4}));
  EXPECT_EQ(model.path_points[0].body, 1);
  EXPECT_EQ(model.path_points[0].center, Vec3(0.02, 0, -0.05));
  EXPECT_EQ(model.path_points[1].center, Vec3(0.03, 0, -0.28));
  EXPECT_TRUE(model.path_points[1].is_fixed());
  EXPECT_EQ(model.path_points[2].body, 2);
  EXPECT_EQ(model.path_points[3].body, 2);
  EXPECT_EQ(model.span_dof, (std::vector<int>{2, 2}));
}

TEST_F(TwoLinkArm, JointsListedChildFirstAreTraversedParentFirst) {
  // Move the elbow before the shoulder in the file: DoF order follows the file, traversal does not.
  std::string text = base();
  const size_t shoulder = text.find("  - name: shoulder\n");
  const size_t elbow = text.find("  - name: elbow\n");
  const size_t muscles = text.find("muscles:");
  const std::string shoulder_block = text.substr(shoulder, elbow - shoulder);
  const std::string elbow_block = text.substr(elbow, muscles - elbow);
  text.replace(shoulder, muscles - shoulder, elbow_block + shoulder_block);
  const Model m = load_model(test::write_temp("reordered.yaml", text));
  EXPECT_EQ(m.joint_names, (std::vector<std::string>{"elbow", "shoulder"}));
  EXPECT_EQ(m.dof_names[0], "elbow_flex_ext");
  EXPECT_EQ(m.joint_order, (std::vector<int>{1, 0}));
}

TEST_F(TwoLinkArm, AnglesInRadians) {
  std::string text = test::replace_once(base(), "angle: deg}", "angle: rad}");
  text = test::replace_once(text, "range: [-120, 10]", "range: [-2, 0.5]");
  const Model m = load_model(test::write_temp("radians.yaml", text));
  EXPECT_EQ(m.dof_range_lower[2], -2);
  EXPECT_EQ(m.dof_range_upper[2], 0.5);
}

TEST_F(TwoLinkArm, AxesWrittenWithFewDigitsAreNormalised) {
  const std::string text = test::replace_once(base(), "axis: [0, 1, 0], range: [-120",
                                              "axis: [0.7071, 0.7071, 0], range: [-120");
  const Model m = load_model(test::write_temp("axis.yaml", text));
  EXPECT_NEAR(m.dof_axis[2].norm(), 1.0, 1e-15);
  EXPECT_NEAR(m.dof_axis[2].x(), std::sqrt(0.5), 1e-15);
}

TEST_F(TwoLinkArm, RotatedCylinderInertia) {
  // A cylinder turned by pitch 90 deg lies along body x: the long-axis moment moves to Ixx.
  const std::string text = test::replace_once(base(), "r_x: 0.04, r_y: 0.04, h_z: 0.3}",
                                              "r_x: 0.04, r_y: 0.04, h_z: 0.3, rpy: [0, 90, 0]}");
  const Model m = load_model(test::write_temp("rotated.yaml", text));
  const Mat3& I = m.body_inertia[1];
  EXPECT_NEAR(I(0, 0), 2 * 0.0016 / 2, 1e-15);
  EXPECT_NEAR(I(2, 2), 2 * (3 * 0.0016 + 0.09) / 12, 1e-15);
  EXPECT_NEAR(I(0, 2), 0, 1e-15);
}

TEST_F(TwoLinkArm, FreeRootHasSixDefaultDofNames) {
  const std::string text = test::replace_once(base(), "mode: fixed", "mode: free");
  const Model m = load_model(test::write_temp("free.yaml", text));
  EXPECT_EQ(m.root_mode, RootMode::free);
  EXPECT_EQ(m.root_dof_names, (std::vector<std::string>{"torso_tx", "torso_ty", "torso_tz",
                                                        "torso_rx", "torso_ry", "torso_rz"}));
}

TEST(LoadModel, MissingFileIsAClearError) {
  try {
    load_model("/nonexistent/model.yaml");
    FAIL() << "no error";
  } catch (const MissingFileError& e) {  // a ModelError, raised as FileNotFoundError in Python
    EXPECT_STREQ(e.what(), "/nonexistent/model.yaml: error: cannot open file (no such file)");
    EXPECT_EQ(e.path(), "/nonexistent/model.yaml");
  }
}

}  // namespace
}  // namespace allmin
