// Muscle paths: analytic moment arms against finite differences of L(q), generalized forces
// against virtual work, deflection ellipses against a brute-force minimisation, and the bundled
// model's paths against the requirements of the muscles issue (signs, published magnitudes,
// neutral lengths, no moment arm about joints a muscle does not cross).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

VecX lengths_at(const Model& model, Data& data, const VecX& q) {
  kinematics_position(model, data, q);
  muscle_paths(model, data);
  return data.muscle_length;
}

VecX random_posture(const Model& model, std::mt19937& rng) {
  VecX q = VecX::Zero(model.nq);
  for (int d = 0; d < model.ndof(); ++d) {
    std::uniform_real_distribution<double> u(model.dof_range_lower[d], model.dof_range_upper[d]);
    q[d] = u(rng);
  }
  return q;
}

// Central differences of L(q) with h = 1e-5 rad: truncation h^2/6 L''' with |L'''| < ~0.1 m
// for these paths (lengths ~0.1-0.5 m, lever arms < 0.1 m) gives < 2e-12 m, rounding
// eps L / h ~ 1e-11 m; the 1e-7 bound of the issue has ample margin.
void expect_moment_arms_match_differences(const Model& model, const VecX& q, double tolerance) {
  Data data(model);
  kinematics_position(model, data, q);
  muscle_paths(model, data);
  const MatXRowMajor analytic = data.muscle_moment_arm;
  const double h = 1e-5;
  for (int d = 0; d < model.ndof(); ++d) {
    VecX qp = q, qm = q;
    qp[d] += h;
    qm[d] -= h;
    const VecX numeric = (lengths_at(model, data, qp) - lengths_at(model, data, qm)) / (2 * h);
    for (int m = 0; m < model.nmuscle(); ++m) {
      EXPECT_NEAR(analytic(m, d), numeric[m], tolerance)
          << model.muscle_names[m] << " / " << model.dof_names[d];
    }
  }
}

TEST(MusclePath, MomentArmsAreTheDerivativeOfLength) {
  const Model model = load_model(bundled_model_path());
  std::mt19937 rng(3);
  expect_moment_arms_match_differences(model, VecX::Zero(model.nq), 1e-7);
  for (int i = 0; i < 20; ++i)
    expect_moment_arms_match_differences(model, random_posture(model, rng), 1e-7);
}

TEST(MusclePath, VelocityAndGeneralizedForcesAreConsistentWithWork) {
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), force(0, 2000);
  for (int i = 0; i < 20; ++i) {
    const VecX q = random_posture(model, rng);
    VecX qd(model.nv), dq(model.nv);
    for (int d = 0; d < model.nv; ++d) qd[d] = u(rng), dq[d] = u(rng);
    kinematics_position(model, data, q);
    muscle_paths(model, data);
    muscle_velocities(model, data, qd);
    for (int m = 0; m < model.nmuscle(); ++m) data.muscle_force[m] = force(rng);
    muscle_generalized_forces(model, data);
    const VecX F = data.muscle_force, tau = data.muscle_generalized_force, v = data.muscle_velocity;
    // dL/dt by differences along qd; virtual work tau . dq = -sum F dL along dq.
    const double h = 1e-6;
    Data other(model);
    const VecX dL_dt =
        (lengths_at(model, other, q + h * qd) - lengths_at(model, other, q - h * qd)) / (2 * h);
    const VecX dL =
        (lengths_at(model, other, q + h * dq) - lengths_at(model, other, q - h * dq)) / (2 * h);
    for (int m = 0; m < model.nmuscle(); ++m) EXPECT_NEAR(v[m], dL_dt[m], 1e-7);
    const double work = tau.dot(dq), expected = -F.dot(dL);
    EXPECT_NEAR(work, expected, 1e-7 * F.sum());
  }
}

// The agonist's direction of each seed Table 4 muscle type (docs/model.md sign conventions):
// -1 if it drives its DoF towards negative q, then dL/dq > 0; +1 the opposite.
const std::map<std::string, int>& drive_direction() {
  static const std::map<std::string, int> table = {
      {"EF", -1},  {"EE", +1},  {"FF", +1},    {"FE", -1},   {"HAbd", +1},  {"HAdd", -1},
      {"HF", -1},  {"HE", +1},  {"KF", +1},    {"KE", -1},   {"SAbd", +1},  {"SAdd", -1},
      {"SF", -1},  {"SE", +1},  {"CSF", +1},   {"CSE", -1},  {"CSSBL", +1}, {"CSSBR", -1},
      {"LSF", +1}, {"LSE", -1}, {"LSSBL", +1}, {"LSSBR", -1}};
  return table;
}

TEST(BundledPaths, SignsOverTheWholeRangeAtNeutralAndRandomPostures) {
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(11);
  std::vector<VecX> bases = {VecX::Zero(model.nq)};
  for (int i = 0; i < 5; ++i) bases.push_back(random_posture(model, rng));
  int checked = 0;
  for (int m = 0; m < model.nmuscle(); ++m) {
    ASSERT_EQ(model.muscle_spannum[m], 1) << model.muscle_names[m];
    const int dof = model.span_dof[model.muscle_spanadr[m]];
    const int direction = drive_direction().at(model.muscle_type[m]);
    for (const VecX& base : bases) {
      for (int k = 0; k <= 60; ++k) {
        VecX q = base;
        q[dof] = model.dof_range_lower[dof] +
                 (model.dof_range_upper[dof] - model.dof_range_lower[dof]) * k / 60.0;
        kinematics_position(model, data, q);
        muscle_paths(model, data);
        // Sign-corrected moment arm: > 0 when the muscle drives its DoF its named way. A
        // margin of 1 mm: the calibrated lumped paths keep >= 2.4 mm (allmin validate's sign
        // checks; the neck's levers are 5-10 mm).
        EXPECT_GT(-direction * data.muscle_moment_arm(m, dof), 0.001)
            << model.muscle_names[m] << " at " << model.dof_names[dof] << " = " << q[dof] / kDeg;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 36 * 6 * 61);
}

// The calibrated paths (tools/calibrate_paths.py) bound every moment arm by 10 cm and keep each
// MTU longer than its tendon's rest length in the neutral posture (so that it can pull there);
// the other axis of a crossed universal joint gets no moment arm in the neutral posture.
TEST(BundledPaths, NeutralMagnitudesLengthsAndUnspannedDofs) {
  const Model model = load_model(bundled_model_path());
  Data data(model);
  kinematics_position(model, data, VecX::Zero(model.nq));
  muscle_paths(model, data);
  for (int m = 0; m < model.nmuscle(); ++m) {
    const std::string& name = model.muscle_names[m];
    const int dof = model.span_dof[model.muscle_spanadr[m]];
    const double r = std::fabs(data.muscle_moment_arm(m, dof));
    EXPECT_GE(r, 0.002) << name;
    EXPECT_LE(r, 0.10) << name;
    EXPECT_GT(data.muscle_length[m], model.muscle_params[m].l_SEE0) << name;
    for (int k = model.muscle_dofadr[m]; k < model.muscle_dofadr[m] + model.muscle_dofnum[m]; ++k) {
      const int other = model.muscle_dof[k];
      if (other != dof) {
        EXPECT_LT(std::fabs(data.muscle_moment_arm(m, other)), 1e-6) << name;
      }
    }
  }
}

TEST(BundledPaths, NoMomentArmAboutJointsNotCrossed) {
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(13);
  for (int i = 0; i < 20; ++i) {
    kinematics_position(model, data, random_posture(model, rng));
    muscle_paths(model, data);
    for (int m = 0; m < model.nmuscle(); ++m) {
      const auto first = model.muscle_dof.begin() + model.muscle_dofadr[m];
      const auto last = first + model.muscle_dofnum[m];
      for (int d = 0; d < model.nv; ++d) {
        if (std::find(first, last, d) == last) {
          EXPECT_EQ(data.muscle_moment_arm(m, d), 0.0);
        }
      }
    }
  }
}

// ---- Deflection ellipses (Hammer et al. 2019) on a two-body test model --------------------

// Two-link arm whose flexor runs over one deflection ellipse on the upper arm, centred 3 cm in
// front of the elbow, in the upper arm's x-y plane rotated by `rpy`, with the given half-axes.
Model arm_with_ellipse(const std::string& ellipse) {
  std::string text = test::read_text(test::data_path("good/two_link_arm.yaml"));
  text = test::replace_once(
      text, "        - {body: upper_arm, ellipse: {center: [0.03, 0, -0.28], half_axes: [0, 0]}}\n",
      "        - {body: upper_arm, ellipse: " + ellipse + "}\n");
  return load_model(test::write_temp("arm_with_ellipse.yaml", text));
}

// Brute force: the summed length through the rim, minimised over 2e5 rim angles and refined
// by golden-section search; the test's own, independent of the library's search.
double brute_force_rim_length(const Vec3& P, const Vec3& N, const Transform& frame, double a,
                              double b) {
  const auto f = [&](double th) {
    const Vec3 r = frame.apply(Vec3(a * std::cos(th), b * std::sin(th), 0));
    return (r - P).norm() + (N - r).norm();
  };
  const int n = 200000;
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (f(2 * std::numbers::pi * i / n) < f(2 * std::numbers::pi * best / n)) best = i;
  double lo = 2 * std::numbers::pi * (best - 1) / n, hi = 2 * std::numbers::pi * (best + 1) / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 200; ++k) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    (f(x1) < f(x2) ? hi : lo) = f(x1) < f(x2) ? x2 : x1;
  }
  return f(0.5 * (lo + hi));
}

TEST(DeflectionEllipse, ZeroHalfAxesAreAFixedViaPoint) {
  const Model via = arm_with_ellipse("{center: [0.03, 0, -0.28], half_axes: [0, 0]}");
  Data data(via);
  VecX q = VecX::Zero(via.nq);
  q[2] = -60 * kDeg;
  kinematics_position(via, data, q);
  muscle_paths(via, data);
  const auto world = [&](int body, const Vec3& p) { return data.body_pose[body].apply(p); };
  const int ua = via.body_id("upper_arm"), fa = via.body_id("forearm");
  const double expected = (world(ua, {0.03, 0, -0.28}) - world(ua, {0.02, 0, -0.05})).norm() +
                          (world(fa, {0.03, 0, -0.03}) - world(ua, {0.03, 0, -0.28})).norm() +
                          (world(fa, {0.02, 0, -0.1}) - world(fa, {0.03, 0, -0.03})).norm();
  EXPECT_NEAR(data.muscle_length[0], expected, 1e-15);
}

TEST(DeflectionEllipse, InactiveWhenTheStraightPathPassesThroughTheRing) {
  // A wide ring in the upper arm's horizontal plane around the straight path: no deflection.
  const Model model = arm_with_ellipse("{center: [0.03, 0, -0.28], half_axes: [0.08, 0.08]}");
  Data data(model);
  VecX q = VecX::Zero(model.nq);
  q[2] = -30 * kDeg;
  kinematics_position(model, data, q);
  muscle_paths(model, data);
  const int first = model.muscle_pathadr[0];
  EXPECT_FALSE(data.path_point_active[first + 1]);
  const Vec3 o = data.path_point_world[first], n = data.path_point_world[first + 2];
  const Vec3 ins = data.path_point_world[first + 3];
  EXPECT_NEAR(data.muscle_length[0], (n - o).norm() + (ins - n).norm(), 1e-15);
}

TEST(DeflectionEllipse, DeflectsThroughTheShortestRimPoint) {
  // A small ring tilted out of the horizontal, away from the straight path: it deflects.
  for (const char* ellipse :
       {"{center: [0.05, 0.01, -0.26], rpy: [20, -35, 10], half_axes: [0.012, 0.006]}",
        "{center: [0.06, 0, -0.30], rpy: [0, 0, 0], half_axes: [0.01, 0.02]}"}) {
    const Model model = arm_with_ellipse(ellipse);
    Data data(model);
    std::mt19937 rng(17);
    for (int i = 0; i < 10; ++i) {
      const VecX q = random_posture(model, rng);
      kinematics_position(model, data, q);
      muscle_paths(model, data);
      const int first = model.muscle_pathadr[0];
      ASSERT_TRUE(data.path_point_active[first + 1]) << ellipse;
      const PathPoint& e = model.path_points[first + 1];
      const Transform& pose = data.body_pose[e.body];
      const Transform frame{pose.R * e.rotation, pose.apply(e.center)};
      const Vec3 o = data.path_point_world[first], n = data.path_point_world[first + 2];
      const Vec3 ins = data.path_point_world[first + 3];
      const double through_rim =
          brute_force_rim_length(o, n, frame, e.half_axes.x(), e.half_axes.y());
      // Golden section to 200 steps: the minimum's length is exact to rounding (~1e-16 m).
      EXPECT_NEAR(data.muscle_length[0], through_rim + (ins - n).norm(), 1e-12) << ellipse;
      expect_moment_arms_match_differences(model, q, 1e-7);
    }
  }
}

}  // namespace
}  // namespace allmin

namespace allmin {
namespace {

// muscle_paths places only the points it needs for fixed paths; muscle_path_points completes
// them: the segments through all points then add up to L.
TEST(MusclePath, PathPointsReproduceTheLength) {
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(23);
  for (int i = 0; i < 5; ++i) {
    kinematics_position(model, data, random_posture(model, rng));
    muscle_paths(model, data);
    muscle_path_points(model, data);
    for (int m = 0; m < model.nmuscle(); ++m) {
      double length = 0;
      const int first = model.muscle_pathadr[m];
      for (int k = first + 1; k < first + model.muscle_pathnum[m]; ++k)
        length += (data.path_point_world[k] - data.path_point_world[k - 1]).norm();
      EXPECT_NEAR(length, data.muscle_length[m], 1e-14) << model.muscle_names[m];
      const PathPoint& origin = model.path_points[first];
      EXPECT_EQ(data.path_point_world[first], data.body_pose[origin.body].apply(origin.center));
    }
  }
}

}  // namespace
}  // namespace allmin
