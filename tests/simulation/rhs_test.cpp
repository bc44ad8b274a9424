// The whole-model right-hand side against its stages called one by one, and the free root's
// position derivatives against the kinematics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/loads/prescribed_loads.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/mtu.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/simulation/rhs.hpp"
#include "random_models.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

VecX random_y(const Model& model, std::mt19937& rng) {
  const StateLayout layout(model);
  VecX y(layout.size), q, qd;
  test::random_state(model, rng, q, qd);
  y.segment(layout.q, model.nq) = q;
  y.segment(layout.qd, model.nv) = qd;
  std::uniform_real_distribution<double> stretch(0.8, 1.2), u01(0, 1);
  for (int m = 0; m < model.nmuscle(); ++m) {
    y[layout.lce + m] = stretch(rng) * model.muscle_params[m].l_CEopt;
    y[layout.gamma + m] = u01(rng);
  }
  return y;
}

TEST(Rhs, EqualsTheStagesCalledOneByOne) {
  const Model model = load_model(bundled_model_path());
  const StateLayout layout(model);
  Data data(model), check(model);
  const Environment environment;
  Workspace workspace(model, environment);
  std::mt19937 rng(31);
  for (int i = 0; i < 20; ++i) {
    const VecX y = random_y(model, rng);
    for (int m = 0; m < model.nmuscle(); ++m) data.muscle_excitation[m] = 0.03 * m;
    VecX ydot(layout.size);
    evaluate_rhs(model, environment, data, workspace, 0, y.data(), ydot.data());

    const VecX q = y.segment(layout.q, model.nq), qd = y.segment(layout.qd, model.nv);
    kinematics_position(model, check, q);
    kinematics_velocity(model, check, qd);
    muscle_paths(model, check);
    muscle_velocities(model, check, qd);
    VecX tau = VecX::Zero(model.nv), limits(model.nv);
    for (int m = 0; m < model.nmuscle(); ++m) {
      const MtuConstants& c = model.muscle_constants[m];
      const double l_CE = y[layout.lce + m], gamma = y[layout.gamma + m];
      const double a = activity(model.activation, gamma, l_CE, c.l_CEopt);
      const MtuForces f =
          evaluate_mtu(c, l_CE, check.muscle_length[m], check.muscle_velocity[m], a);
      EXPECT_NEAR(ydot[layout.lce + m], f.dl_CE, 1e-12 * std::max(1.0, std::fabs(f.dl_CE)));
      // Eq. 3 with u clamped to [0, 1] (u > 1 for the last muscles here).
      EXPECT_NEAR(ydot[layout.gamma + m], model.activation.M_H * (std::min(0.03 * m, 1.0) - gamma),
                  1e-13);
      tau -= check.muscle_moment_arm.row(m).transpose() * f.F_MTU;
    }
    joint_limit_forces(model, q, qd, limits);
    const VecX qdd = forward_dynamics(model, check, q, qd, tau + limits);
    EXPECT_LE((ydot.segment(layout.qd, model.nv) - qdd).norm(), 1e-9 * (1 + qdd.norm()));
    EXPECT_EQ(ydot.segment(layout.q, model.nq), qd);  // fixed root: dq/dt = qd
  }
}

TEST(Rhs, FreeRootPositionDerivativesFollowTheKinematics) {
  std::mt19937 rng(37);
  test::RandomTreeOptions options;
  options.bodies = 6;
  options.free_root = true;
  const Model model =
      load_model(test::write_temp("free_tree.yaml", test::random_tree_yaml(rng, options)));
  ASSERT_EQ(model.root_nv(), 6);
  const StateLayout layout(model);
  Data data(model);
  const Environment environment;
  Workspace workspace(model, environment);
  for (int i = 0; i < 10; ++i) {
    const VecX y = random_y(model, rng);
    VecX ydot(layout.size);
    evaluate_rhs(model, environment, data, workspace, 0, y.data(), ydot.data());
    // Origin of the root body: its world velocity from the kinematics.
    const Vec3 origin = data.body_pose[model.root_body].p;
    const Vec3 v = point_velocity(data, model.root_body, origin);
    EXPECT_LE((ydot.segment<3>(layout.q) - v).norm(), 1e-12 * (1 + v.norm()));
    // The quaternion's rate keeps its norm (q . dq = 0) and turns it at the root's angular
    // velocity: dR/dt = [w]x R with w the world angular velocity.
    const Eigen::Vector4d quat = y.segment<4>(3), rate = ydot.segment<4>(3);
    EXPECT_NEAR(quat.dot(rate), 0.0, 1e-12);
    const double h = 1e-7;
    const Eigen::Vector4d ahead = (quat + h * rate).normalized(),
                          back = (quat - h * rate).normalized();
    const Mat3 dR = (Eigen::Quaterniond(ahead[0], ahead[1], ahead[2], ahead[3]).toRotationMatrix() -
                     Eigen::Quaterniond(back[0], back[1], back[2], back[3]).toRotationMatrix()) /
                    (2 * h);
    const Mat3 R = data.body_pose[model.root_body].R;
    const Vec3 w = data.body_velocity[model.root_body].head<3>();
    EXPECT_LE((dR - skew(w) * R).norm(), 1e-6 * (1 + w.norm()));
  }
}

TEST(StateNames, NameEveryState) {
  const Model model = load_model(bundled_model_path());
  const StateLayout layout(model);
  EXPECT_EQ(state_name(model, 0), "q/" + model.dof_names[0]);
  EXPECT_EQ(state_name(model, layout.qd + 6), "qd/elbow_r_flex_ext");
  EXPECT_EQ(state_name(model, layout.lce), "lce/EF_r");
  EXPECT_EQ(state_name(model, layout.size - 1), "gamma/" + model.muscle_names.back());
}

// A prescribed load (force at a body point, in the body frame, and a torque, both piecewise
// linear in time) changes the accelerations by M^-1 (J_p^T R f + J_w^T R tau), with the point
// and body Jacobians of the kinematics (independent of the load code's spatial algebra).
TEST(Rhs, PrescribedLoadsActThroughTheirJacobians) {
  const Model model = load_model(bundled_model_path());
  const StateLayout layout(model);
  std::mt19937 rng(5);
  const VecX y = random_y(model, rng);
  const int body = model.body_id("forearm_r");
  PrescribedLoad load;
  load.body = body;
  load.point = Vec3(0.01, -0.02, -0.2);
  load.frame = Frame::body;
  load.force = PiecewiseLinear<Vec3>({0.0, 0.1}, {Vec3(0, 0, 0), Vec3(20, -10, 40)});
  load.torque = PiecewiseLinear<Vec3>({0.0, 0.1}, {Vec3(0, 0, 0), Vec3(1, 2, -3)});
  const double t = 0.025;  // a quarter of the way up the ramps
  const Environment none;
  Environment with_loads;
  with_loads.loads = {load};
  Workspace workspace(model, none);
  Data data(model);
  VecX plain(layout.size), loaded(layout.size);
  evaluate_rhs(model, none, data, workspace, t, y.data(), plain.data());
  evaluate_rhs(model, with_loads, data, workspace, t, y.data(), loaded.data());

  Data check(model);
  const VecX q = y.segment(layout.q, model.nq);
  const MatX M = mass_matrix(model, check, q);  // also the kinematics
  MatX Jp(3, model.nv), Jb(6, model.nv);
  point_jacobian(model, check, body, load.point, Jp);
  body_jacobian(model, check, body, Jb);
  const Mat3& R = check.body_pose[body].R;
  const VecX generalized = Jp.transpose() * (R * Vec3(5, -2.5, 10)) +
                           Jb.topRows<3>().transpose() * (R * Vec3(0.25, 0.5, -0.75));
  const VecX expected = M.ldlt().solve(generalized);
  const VecX change = loaded.segment(layout.qd, model.nv) - plain.segment(layout.qd, model.nv);
  // Round-off of two accelerations of magnitude ~1e3 rad/s^2 (random states) and of M^-1.
  EXPECT_LT((change - expected).norm(), 1e-8 * (1 + expected.norm()));
  EXPECT_GT(expected.norm(), 1.0);  // the load is felt
}

}  // namespace
}  // namespace allmin
