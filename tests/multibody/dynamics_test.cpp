// Identities of the dynamics that need no oracle: inverse of forward, symmetry and positive
// definiteness of M, the sparse factorization against a dense one, dM/dt against the Coriolis
// terms, energy conservation of a passive simulation, applied loads as J^T f, and prescribed
// root motion against a free root driven the same way.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "allmin/multibody/applied_loads.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/multibody/root_motion.hpp"
#include "random_models.hpp"

namespace allmin {
namespace {

double max_abs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

std::vector<Model> test_models() {
  std::vector<Model> models;
  models.push_back(load_model(bundled_model_path()));
  std::mt19937 rng(11);
  for (int t = 0; t < 6; ++t) {
    test::RandomTreeOptions options;
    options.bodies = 3 + 2 * t;
    options.free_root = t % 2 == 0;
    models.push_back(load_model(test::write_temp("tree" + std::to_string(t) + ".yaml",
                                                 test::random_tree_yaml(rng, options))));
  }
  return models;
}

TEST(Dynamics, InverseOfForwardReturnsTheTorques) {
  std::mt19937 rng(5);
  for (const Model& model : test_models()) {
    Data data(model);
    Eigen::VectorXd q, qd;
    for (int s = 0; s < 100; ++s) {
      test::random_state(model, rng, q, qd);
      const Eigen::VectorXd tau = Eigen::VectorXd::Random(model.nv) * 100;
      const Eigen::VectorXd qdd = forward_dynamics(model, data, q, qd, tau);
      const Eigen::VectorXd back = inverse_dynamics(model, data, q, qd, qdd);
      ASSERT_LT(max_abs(back - tau) / max_abs(tau), 1e-10) << model.name;
    }
  }
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndItsFactorSolves) {
  std::mt19937 rng(6);
  for (const Model& model : test_models()) {
    Data data(model);
    Eigen::VectorXd q, qd;
    for (int s = 0; s < 20; ++s) {
      test::random_state(model, rng, q, qd);
      const Eigen::MatrixXd M = mass_matrix(model, data, q);
      EXPECT_EQ(max_abs(M - M.transpose()), 0.0);
      const Eigen::LLT<Eigen::MatrixXd> llt(M);
      ASSERT_EQ(llt.info(), Eigen::Success);
      factorize_mass_matrix(model, data);
      const Eigen::VectorXd b = Eigen::VectorXd::Random(model.nv);
      Eigen::VectorXd x = b;
      solve_mass_matrix(model, data, x);
      EXPECT_LT(max_abs(x - llt.solve(b)) / max_abs(llt.solve(b)), 1e-12);
      EXPECT_LT(max_abs(M * x - b), 1e-12 * max_abs(M) * max_abs(x));
    }
  }
}

TEST(Dynamics, CoriolisTermsMatchTheDerivativeOfTheMassMatrix) {
  // Lagrange: C(q, qd) - C(q, 0) = dM/dt qd - 1/2 d(qd^T M qd)/dq. Central differences with
  // step h have truncation error ~h^2 |M'''| and rounding ~1e-16 |M| / h: h = 1e-5 keeps both
  // near 1e-10 of |M| qd^2, so 1e-7 relative is a safe bound. Fixed root only (q = angles).
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(7);
  Eigen::VectorXd q, qd;
  const double h = 1e-5;
  for (int s = 0; s < 20; ++s) {
    test::random_state(model, rng, q, qd);
    const Eigen::VectorXd velocity_terms =
        bias_forces(model, data, q, qd) - Eigen::VectorXd(bias_forces(model, data, q, 0 * qd));
    const Eigen::MatrixXd Mdot = (Eigen::MatrixXd(mass_matrix(model, data, q + h * qd)) -
                                  Eigen::MatrixXd(mass_matrix(model, data, q - h * qd))) /
                                 (2 * h);
    Eigen::VectorXd gradient(model.nv);
    for (int i = 0; i < model.nv; ++i) {
      Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.nq);
      dq[i] = h;
      const double plus = qd.dot(mass_matrix(model, data, q + dq) * qd);
      const double minus = qd.dot(mass_matrix(model, data, q - dq) * qd);
      gradient[i] = (plus - minus) / (2 * h);
    }
    const Eigen::VectorXd expected = Mdot * qd - 0.5 * gradient;
    EXPECT_LT(max_abs(velocity_terms - expected) / max_abs(expected), 1e-7);
  }
}

// One classical RK4 step of the passive system (no limits, no damping, no muscles).
void rk4_step(const Model& model, Data& data, Eigen::VectorXd& q, Eigen::VectorXd& qd, double dt) {
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
  const Eigen::VectorXd k1v = forward_dynamics(model, data, q, qd, tau), k1q = qd;
  const Eigen::VectorXd k2v =
      forward_dynamics(model, data, q + 0.5 * dt * k1q, qd + 0.5 * dt * k1v, tau);
  const Eigen::VectorXd k2q = qd + 0.5 * dt * k1v;
  const Eigen::VectorXd k3v =
      forward_dynamics(model, data, q + 0.5 * dt * k2q, qd + 0.5 * dt * k2v, tau);
  const Eigen::VectorXd k3q = qd + 0.5 * dt * k2v;
  const Eigen::VectorXd k4v = forward_dynamics(model, data, q + dt * k3q, qd + dt * k3v, tau);
  const Eigen::VectorXd k4q = qd + dt * k3v;
  q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
  qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
}

TEST(Dynamics, PassiveMotionConservesEnergy) {
  // The bundled model, pelvis fixed, falling from a random posture under gravity for 10 s.
  // Drift is measured against the largest kinetic energy reached (the energy that moves; the
  // potential's zero is arbitrary). RK4 at dt = 1e-4 s has a local error ~(w dt)^5, w the
  // fastest segment rate (< 50 rad/s here): < 1e-9 over 1e5 steps, so 1e-6 has margin.
  const Model model = load_model(bundled_model_path());
  Data data(model);
  std::mt19937 rng(8);
  Eigen::VectorXd q, qd;
  test::random_state(model, rng, q, qd, 0.0);
  const Energy e0 = energy(model, data, q, qd);
  double max_drift = 0, max_kinetic = 0;
  for (int step = 0; step < 100000; ++step) {
    rk4_step(model, data, q, qd, 1e-4);
    if (step % 100 == 0) {
      const Energy e = energy(model, data, q, qd);
      max_kinetic = std::max(max_kinetic, e.kinetic);
      max_drift =
          std::max(max_drift, std::abs(e.kinetic + e.potential - e0.kinetic - e0.potential));
    }
  }
  ASSERT_GT(max_kinetic, 1.0);  // it really moved
  EXPECT_LT(max_drift / max_kinetic, 1e-6);
  std::printf("energy drift over 10 s: %.2e of the peak kinetic energy %.1f J\n",
              max_drift / max_kinetic, max_kinetic);
}

TEST(Dynamics, AppliedLoadsAreJacobianTransposeForces) {
  std::mt19937 rng(9);
  for (const Model& model : test_models()) {
    Data data(model);
    Eigen::VectorXd q, qd;
    test::random_state(model, rng, q, qd);
    kinematics_position(model, data, q);
    clear_applied_loads(data);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(model.nv);
    Eigen::MatrixXd Jp(3, model.nv), Jb(6, model.nv);
    for (int b = 0; b < model.nbody(); ++b) {
      const Vec3 point = Vec3::Random() * 0.2, force = Vec3::Random() * 30, torque = Vec3::Random();
      apply_force(model, data, b, point, force, b % 2 ? Frame::world : Frame::body);
      apply_torque(model, data, b, torque, Frame::world);
      point_jacobian(model, data, b, point, Jp);
      body_jacobian(model, data, b, Jb);
      const Vec3 force_world = b % 2 ? force : Vec3(data.body_pose[b].R * force);
      expected += Jp.transpose() * force_world + Jb.topRows<3>().transpose() * torque;
    }
    Eigen::VectorXd generalized(model.nv);
    generalized_applied_forces(model, data, generalized);
    EXPECT_LT(max_abs(generalized - expected) / max_abs(expected), 1e-12) << model.name;
    // Forward dynamics with the loads equals forward dynamics with their generalized forces.
    const Eigen::VectorXd tau = Eigen::VectorXd::Random(model.nv);
    const Eigen::VectorXd with_loads = forward_dynamics(model, data, q, qd, tau);
    clear_applied_loads(data);
    const Eigen::VectorXd with_tau = forward_dynamics(model, data, q, qd, tau + expected);
    EXPECT_LT(max_abs(with_loads - with_tau) / max_abs(with_tau), 1e-10) << model.name;
  }
}

TEST(Dynamics, UniformlyAcceleratedRootEqualsChangedGravity) {
  // Equivalence principle: a root accelerating at a (no rotation) in gravity g moves the
  // joints as a fixed root does in gravity g - a.
  std::string text = test::read_text(bundled_model_path());
  const Model fixed = load_model(bundled_model_path());
  const size_t at = text.find("mode: fixed");
  text.replace(at, 11, "mode: prescribed");
  const Model prescribed = load_model(test::write_temp("prescribed.yaml", text));
  Model shifted = fixed;
  const Vec3 a(-9.81, 2.0, 1.0);  // 1 g braking, a little lateral and vertical
  shifted.gravity = fixed.gravity - a;
  Data dp(prescribed), ds(shifted);
  set_root_motion(dp, fixed.root_rotation, fixed.root_position, Vec3::Zero(), Vec3(13.9, 0, 0),
                  Vec3::Zero(), a);
  std::mt19937 rng(10);
  Eigen::VectorXd q, qd;
  for (int s = 0; s < 20; ++s) {
    test::random_state(fixed, rng, q, qd);
    const Eigen::VectorXd tau = Eigen::VectorXd::Random(fixed.nv) * 10;
    const Eigen::VectorXd expected = forward_dynamics(shifted, ds, q, qd, tau);
    EXPECT_LT(max_abs(forward_dynamics(prescribed, dp, q, qd, tau) - expected) / max_abs(expected),
              1e-12);
  }
}

TEST(Dynamics, PrescribedRootEqualsAFreeRootMovedTheSameWay) {
  // A rotating, accelerating root: the joint torques of inverse dynamics on the prescribed
  // root equal those of the free-root model whose root has the same pose, twist and
  // acceleration.
  std::string text = test::read_text(bundled_model_path());
  const size_t at = text.find("mode: fixed");
  std::string free_text = text, prescribed_text = text;
  free_text.replace(at, 11, "mode: free");
  prescribed_text.replace(at, 11, "mode: prescribed");
  const Model free_model = load_model(test::write_temp("free.yaml", free_text));
  const Model prescribed = load_model(test::write_temp("prescribed.yaml", prescribed_text));
  Data df(free_model), dp(prescribed);
  std::mt19937 rng(12);
  Eigen::VectorXd qf, qdf;
  for (int s = 0; s < 20; ++s) {
    test::random_state(free_model, rng, qf, qdf);
    const Eigen::VectorXd qddf = Eigen::VectorXd::Random(free_model.nv) * 5;
    const Eigen::Quaterniond quat(qf[3], qf[4], qf[5], qf[6]);
    const Mat3 R = quat.toRotationMatrix();
    const Vec3 v_body = qdf.head<3>(), w_body = qdf.segment<3>(3);
    const Vec3 dv_body = qddf.head<3>(), dw_body = qddf.segment<3>(3);
    // Classical world-frame motion of the root origin from the body-frame quantities.
    set_root_motion(dp, R, qf.head<3>(), R * w_body, R * v_body, R * dw_body,
                    R * (dv_body + w_body.cross(v_body)));
    const Eigen::VectorXd tau_free = inverse_dynamics(free_model, df, qf, qdf, qddf);
    const Eigen::VectorXd tau_prescribed = inverse_dynamics(
        prescribed, dp, qf.tail(prescribed.nq), qdf.tail(prescribed.nv), qddf.tail(prescribed.nv));
    EXPECT_LT(max_abs(tau_prescribed - tau_free.tail(prescribed.nv)) / max_abs(tau_free), 1e-12);
  }
}

TEST(Dynamics, EnergyOfARestingBodyIsItsPotential) {
  const Model model = load_model(test::data_path("good/two_link_arm.yaml"));
  Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq), qd = Eigen::VectorXd::Zero(model.nv);
  const Energy e = energy(model, data, q, qd);
  EXPECT_EQ(e.kinetic, 0.0);
  // torso COM at 1.2 + 0.25; upper arm at 1.2 + 0.45 - 0.15; forearm at 1.2 + 0.45 - 0.3 - 0.12.
  const double expected = 9.81 * (30 * 1.45 + 2 * 1.5 + 1.5 * 1.23);
  EXPECT_NEAR(e.potential, expected, 1e-10);
  const Vec3 com = center_of_mass(model, data);
  EXPECT_NEAR(com.z(), (30 * 1.45 + 2 * 1.5 + 1.5 * 1.23) / 33.5, 1e-12);
}

}  // namespace
}  // namespace allmin
