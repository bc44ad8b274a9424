// The bundled models/allmin.yaml against the seed document: structure (seed Table 2 and text),
// joint-limit parameters (seed section 2), muscle-specific parameters (seed Table 4) and the
// non-specific set of the reference sheet. Expected values are typed in from those documents.
#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "allmin/model_file/load_model.hpp"

namespace allmin {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Loaded per test (a few milliseconds) so that a broken or missing file fails every test
// instead of being reported as skipped.
class Bundled : public testing::Test {
 protected:
  void SetUp() override { model_ = load_model(bundled_model_path()); }
  const Model& model() const { return model_; }
  Model model_;
};

TEST_F(Bundled, CountsAsInTheSeed) {
  EXPECT_EQ(model().nbody(), 15);
  EXPECT_EQ(model().njoint(), 14);
  EXPECT_EQ(model().ndof(), 20);
  EXPECT_EQ(model().nmuscle(), 36);
  EXPECT_EQ(model().body_names[model().root_body], "pelvis");
  EXPECT_EQ(model().root_mode, RootMode::fixed);
}

TEST_F(Bundled, TotalMassOfA50thPercentileMale) {
  EXPECT_GE(model().total_mass(), 75.0);
  EXPECT_LE(model().total_mass(), 80.0);
}

TEST_F(Bundled, JointsAndDofsOfSeedTable2) {
  struct Row {
    const char* dof;
    const char* joint;
    JointType type;
    double lower, upper;  // deg
  };
  // Seed Table 2, in its order. The right hip's flexion range is garbled in the seed
  // ([-120 ... -10]); the model takes [-120, 10] like the left hip (docs/model.md).
  const Row rows[] = {
      {"lumbar_bend", "lumbar_spine", JointType::universal, -30, 30},
      {"lumbar_flex_ext", "lumbar_spine", JointType::universal, 0, 30},
      {"cervical_bend", "cervical_spine", JointType::universal, -30, 30},
      {"cervical_flex_ext", "cervical_spine", JointType::universal, -30, 30},
      {"shoulder_r_abd_add", "shoulder_r", JointType::universal, -10, 60},
      {"shoulder_r_flex_ext", "shoulder_r", JointType::universal, -100, 10},
      {"elbow_r_flex_ext", "elbow_r", JointType::revolute, -120, 10},
      {"wrist_r_flex_ext", "wrist_r", JointType::revolute, 0, 0},
      {"shoulder_l_abd_add", "shoulder_l", JointType::universal, -10, 60},
      {"shoulder_l_flex_ext", "shoulder_l", JointType::universal, -100, 10},
      {"elbow_l_flex_ext", "elbow_l", JointType::revolute, -120, 10},
      {"wrist_l_flex_ext", "wrist_l", JointType::revolute, 0, 0},
      {"hip_r_flex_ext", "hip_r", JointType::universal, -120, 10},
      {"hip_r_abd_add", "hip_r", JointType::universal, -10, 70},
      {"knee_r_flex_ext", "knee_r", JointType::revolute, -1, 120},
      {"ankle_r_flex_ext", "ankle_r", JointType::revolute, -20, 40},
      {"hip_l_flex_ext", "hip_l", JointType::universal, -120, 10},
      {"hip_l_abd_add", "hip_l", JointType::universal, -10, 70},
      {"knee_l_flex_ext", "knee_l", JointType::revolute, -1, 120},
      {"ankle_l_flex_ext", "ankle_l", JointType::revolute, -20, 40},
  };
  ASSERT_EQ(model().ndof(), 20);
  for (int d = 0; d < 20; ++d) {
    SCOPED_TRACE(rows[d].dof);
    EXPECT_EQ(model().dof_names[d], rows[d].dof);
    const int j = model().dof_joint[d];
    EXPECT_EQ(model().joint_names[j], rows[d].joint);
    EXPECT_EQ(model().joint_type[j], rows[d].type);
    EXPECT_NEAR(model().dof_range_lower[d], rows[d].lower * kDeg, 1e-12);
    EXPECT_NEAR(model().dof_range_upper[d], rows[d].upper * kDeg, 1e-12);
  }
}

TEST_F(Bundled, JointLimitParametersOfSeedSection2) {
  for (int d = 0; d < model().ndof(); ++d) {
    const std::string& name = model().dof_names[d];
    SCOPED_TRACE(name);
    double k = 100, damping = 0.001;  // range-of-motion limits
    bool zero_thresholds = true;
    if (name.rfind("lumbar", 0) == 0) {
      k = 20, damping = 0.2;
    } else if (name.rfind("cervical", 0) == 0) {
      k = 10, damping = 0.2;
    } else if (name.rfind("wrist", 0) == 0) {
      k = 15, damping = 1;
    } else {
      zero_thresholds = false;
    }
    EXPECT_EQ(model().dof_limit_k[d], k);
    EXPECT_EQ(model().dof_limit_d[d], damping);
    if (zero_thresholds) {
      EXPECT_EQ(model().dof_limit_lower[d], 0);
      EXPECT_EQ(model().dof_limit_upper[d], 0);
    } else {
      EXPECT_EQ(model().dof_limit_lower[d], model().dof_range_lower[d]);
      EXPECT_EQ(model().dof_limit_upper[d], model().dof_range_upper[d]);
    }
  }
}

TEST_F(Bundled, MuscleSpecificParametersOfSeedTable4) {
  struct Row {
    double F_max, l_CEopt, dW_asc, l_SEE0;
    const char* dof;  // spanned DoF, without side
  };
  const std::map<std::string, Row> table4 = {
      {"EF", {1420.0, 0.1885, 1.0, 0.1845, "elbow_?_flex_ext"}},
      {"EE", {1550.0, 0.171, 0.525, 0.18, "elbow_?_flex_ext"}},
      {"FF", {3000.0, 0.15, 1.0, 0.133, "ankle_?_flex_ext"}},
      {"FE", {3000.0, 0.13, 1.0, 0.115, "ankle_?_flex_ext"}},
      {"HAbd", {2000.0, 0.18, 1.0, 0.121, "hip_?_abd_add"}},
      {"HAdd", {2000.0, 0.204, 0.75, 0.136, "hip_?_abd_add"}},
      {"HF", {5000.0, 0.195, 1.0, 0.135, "hip_?_flex_ext"}},
      {"HE", {5000.0, 0.192, 1.0, 0.191, "hip_?_flex_ext"}},
      {"CSF", {5000.0, 0.07, 1.5, 0.01, "cervical_flex_ext"}},
      {"CSSBL", {5000.0, 0.05, 1.5, 0.01, "cervical_bend"}},
      {"CSSBR", {5000.0, 0.046, 1.5, 0.01, "cervical_bend"}},
      {"CSE", {5000.0, 0.062, 1.5, 0.01, "cervical_flex_ext"}},
      {"KF", {6000.0, 0.258, 0.525, 0.112, "knee_?_flex_ext"}},
      {"KE", {6000.0, 0.264, 1.0, 0.28, "knee_?_flex_ext"}},
      {"LSF", {15000.0, 0.2, 1.5, 0.11, "lumbar_flex_ext"}},
      {"LSSBL", {15000.0, 0.09, 1.5, 0.02, "lumbar_bend"}},
      {"LSSBR", {15000.0, 0.09, 1.5, 0.02, "lumbar_bend"}},
      {"LSE", {15000.0, 0.075, 1.5, 0.04, "lumbar_flex_ext"}},
      {"SAbd", {6000.0, 0.12, 1.0, 0.08, "shoulder_?_abd_add"}},
      {"SAdd", {6000.0, 0.225, 1.0, 0.12, "shoulder_?_abd_add"}},
      {"SF", {10000.0, 0.1, 1.0, 0.073, "shoulder_?_flex_ext"}},
      {"SE", {6000.0, 0.165, 1.0, 0.105, "shoulder_?_flex_ext"}},
  };
  std::map<std::string, int> count;
  for (int i = 0; i < model().nmuscle(); ++i) {
    const std::string& name = model().muscle_names[i];
    SCOPED_TRACE(name);
    const std::string& type = model().muscle_type[i];
    ASSERT_TRUE(table4.count(type)) << "unknown type " << type;
    ++count[type];
    const Row& row = table4.at(type);
    const MuscleParameters& p = model().muscle_params[i];
    EXPECT_EQ(p.F_max, row.F_max);
    EXPECT_EQ(p.l_CEopt, row.l_CEopt);
    EXPECT_EQ(p.dW_asc, row.dW_asc);
    EXPECT_EQ(p.l_SEE0, row.l_SEE0);
    // Bilateral types are named TYPE_r / TYPE_l and span their side's DoF.
    std::string dof = row.dof;
    if (const size_t q = dof.find('?'); q != std::string::npos) {
      ASSERT_TRUE(name == type + "_r" || name == type + "_l");
      dof[q] = name.back();
    } else {
      EXPECT_EQ(name, type);
    }
    ASSERT_EQ(model().muscle_spannum[i], 1);
    EXPECT_EQ(model().dof_names[model().span_dof[model().muscle_spanadr[i]]], dof);
  }
  EXPECT_EQ(count.size(), 22u);  // every Table 4 type is present
}

TEST_F(Bundled, EveryDofButTheWristsHasAnAgonistAntagonistPair) {
  std::vector<int> muscles_per_dof(model().ndof(), 0);
  for (int dof : model().span_dof) ++muscles_per_dof[dof];
  for (int d = 0; d < model().ndof(); ++d) {
    const bool wrist = model().dof_names[d].rfind("wrist", 0) == 0;
    EXPECT_EQ(muscles_per_dof[d], wrist ? 0 : 2) << model().dof_names[d];
  }
}

TEST_F(Bundled, NonSpecificParametersOfTheStandardSet) {
  // Reference sheet, muscle-model.md section 1, "standard set (2017)" column.
  for (int m = 0; m < model().nmuscle(); ++m) {
    const MuscleParameters p = model().muscle_params[m];
    EXPECT_EQ(p.dW_des, 0.45);
    EXPECT_EQ(p.nu_des, 1.5);
    EXPECT_EQ(p.nu_asc, 3.0);
    EXPECT_EQ(p.A_rel0, 0.2);
    EXPECT_EQ(p.B_rel0, 2.0);
    EXPECT_EQ(p.S_e, 2.0);
    EXPECT_EQ(p.F_e, 1.5);
    EXPECT_EQ(p.L_PEE0, 0.95);
    EXPECT_EQ(p.nu_PEE, 2.5);
    EXPECT_EQ(p.F_PEE, 2.0);
    EXPECT_EQ(p.dU_SEEnll, 0.0425);
    EXPECT_EQ(p.dU_SEEl, 0.017);
    EXPECT_EQ(p.dF_SEE0, 0.4);
    EXPECT_EQ(p.D_SE, 0.3);
    EXPECT_EQ(p.R_SE, 0.01);
  }
  // Activation, section 2.
  const ActivationParameters& a = model().activation;
  EXPECT_EQ(a.rho_model, RhoModel::rockenfeller_guenther_2018);
  EXPECT_EQ(a.M_H, 11.3);
  EXPECT_EQ(a.a0, 0.005);
  EXPECT_EQ(a.nu, 3);
  EXPECT_EQ(a.gamma_c, 1.37e-4);
  EXPECT_EQ(a.rho0, 5.27e4);
  EXPECT_EQ(a.k, 2.9);
}

TEST_F(Bundled, LeftAndRightAreMirrorImages) {
  for (int b = 0; b < model().nbody(); ++b) {
    const std::string& name = model().body_names[b];
    if (name.size() < 2 || name.substr(name.size() - 2) != "_r") continue;
    const int mirror = model().body_id(name.substr(0, name.size() - 2) + "_l");
    ASSERT_GE(mirror, 0) << name;
    EXPECT_EQ(model().body_mass[b], model().body_mass[mirror]) << name;
    const Vec3 flip(1, -1, 1);
    EXPECT_LT((model().body_com[b] - model().body_com[mirror].cwiseProduct(flip)).norm(), 1e-12)
        << name;
  }
  for (int i = 0; i < model().nmuscle(); ++i) {
    const std::string& name = model().muscle_names[i];
    if (name.substr(name.size() - 2) != "_r") continue;
    const int mirror = model().muscle_id(name.substr(0, name.size() - 2) + "_l");
    ASSERT_GE(mirror, 0) << name;
    ASSERT_EQ(model().muscle_pathnum[i], model().muscle_pathnum[mirror]);
    for (int k = 0; k < model().muscle_pathnum[i]; ++k) {
      const PathPoint& r = model().path_points[model().muscle_pathadr[i] + k];
      const PathPoint& l = model().path_points[model().muscle_pathadr[mirror] + k];
      EXPECT_LT((r.center - l.center.cwiseProduct(Vec3(1, -1, 1))).norm(), 1e-12)
          << name << " " << k;
    }
  }
}

TEST_F(Bundled, AllDeflectionsAreFixedViaPoints) {
  // Seed section 3: "we set the length of both half-axes of all ellipses to zero".
  for (const PathPoint& p : model().path_points) EXPECT_TRUE(p.is_fixed());
  for (int i = 0; i < model().nmuscle(); ++i) EXPECT_EQ(model().muscle_pathnum[i], 4);
}

}  // namespace
}  // namespace allmin
