// The MJCF export against MuJoCo 2.2 as an independent oracle: MuJoCo loads the exported file
// (without warnings) and its own kinematics, tendon lengths and Jacobians, mass matrix, bias
// forces and RK4 time stepping are compared with allmin's at random states within the ranges.
//
// Tolerances. Poses, tendon lengths and moment arms are closed-form chains of a few
// transforms in both engines: they agree to rounding (~1e-16 per operation), so 1e-12 m for
// poses and 1e-9 for lengths and moment arms leave a wide margin yet catch any mapping error
// (a wrong axis, order or offset is >= 1e-3). M and C are exact O(n) recursions in both, held
// to 1e-9 relative to the largest entry as in the Simbody oracle (simbody_oracle_test.cpp).
// The passive simulation is held to a bound from MuJoCo's own step halving (see there).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "allmin/export/mjcf_export.hpp"
#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/simulation/integrator.hpp"
#include "random_models.hpp"

namespace allmin {
namespace {

std::string g_mujoco_warnings;
void collect_warning(const char* message) {
  g_mujoco_warnings += message;
  g_mujoco_warnings += '\n';
}

// Warnings MuJoCo counted in d (bad accelerations, instabilities, ...).
int warning_count(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// An exported model loaded in MuJoCo, with the map between its coordinates and ours: MuJoCo
// numbers DoFs depth-first through the body tree, ours follow the model file, so every hinge
// is found by its (DoF) name. A free root's qvel is [v in the world; w in the body frame],
// ours [v; w] both in the root frame: qvel = T qd with T = blockdiag(R, I) on that block.
class MujocoModel {
 public:
  MujocoModel(const Model& model, const std::string& stem) : model_(model) {
    const std::string file = test::write_temp(stem + ".xml", to_mjcf(model));
    char error[1000] = "";
    mju_user_warning = collect_warning;
    g_mujoco_warnings.clear();
    m_.reset(mj_loadXML(file.c_str(), nullptr, error, sizeof error));
    load_message_ = error;
    if (!m_) return;
    m_->opt.jacobian = mjJAC_DENSE;  // ten_J as a dense ntendon x nv matrix
    d_.reset(mj_makeData(m_.get()));
    nv_ = m_->nv;
    for (int dof = model.root_nv(); dof < model.nv; ++dof) {
      const int j = mj_name2id(m_.get(), mjOBJ_JOINT, model.dof_names[dof].c_str());
      dof_of_.push_back(j < 0 ? -1 : m_->jnt_dofadr[j]);
      qpos_of_.push_back(j < 0 ? -1 : m_->jnt_qposadr[j]);
    }
    if (model.root_mode == RootMode::free) {
      const int j = mj_name2id(m_.get(), mjOBJ_JOINT, mjcf_free_joint_name(model).c_str());
      free_dof_ = j < 0 ? -1 : m_->jnt_dofadr[j];
      free_qpos_ = j < 0 ? -1 : m_->jnt_qposadr[j];
    }
    for (int b = 0; b < model.nbody(); ++b) {
      body_of_.push_back(mj_name2id(m_.get(), mjOBJ_BODY, model.body_names[b].c_str()));
    }
    for (int i = 0; i < model.nmuscle(); ++i) {
      tendon_of_.push_back(mj_name2id(m_.get(), mjOBJ_TENDON, model.muscle_names[i].c_str()));
    }
  }

  bool loaded() const { return m_ != nullptr; }
  const std::string& load_message() const { return load_message_; }
  mjModel* m() { return m_.get(); }
  mjData* d() { return d_.get(); }
  bool names_resolved() const {
    const auto all = [](const std::vector<int>& ids) {
      return std::all_of(ids.begin(), ids.end(), [](int id) { return id >= 0; });
    };
    return all(dof_of_) && all(qpos_of_) && all(body_of_) && all(tendon_of_) &&
           (model_.root_mode != RootMode::free || free_dof_ >= 0);
  }
  int mujoco_dof(int our_dof) const { return dof_of_[our_dof - model_.root_nv()]; }
  int body(int b) const { return body_of_[b]; }
  int tendon(int i) const { return tendon_of_[i]; }

  // Sets MuJoCo's qpos, qvel from our (q, qd) and runs mj_forward.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const int offset = model_.nq - model_.nv;
    if (model_.root_mode == RootMode::free) {
      for (int i = 0; i < 7; ++i) d_->qpos[free_qpos_ + i] = q[i];
      R_ = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
      const Vec3 v = R_ * qd.head<3>();
      for (int i = 0; i < 3; ++i) {
        d_->qvel[free_dof_ + i] = v[i];
        d_->qvel[free_dof_ + 3 + i] = qd[3 + i];
      }
    }
    for (int dof = model_.root_nv(); dof < model_.nv; ++dof) {
      d_->qpos[qpos_of_[dof - model_.root_nv()]] = q[dof + offset];
      d_->qvel[mujoco_dof(dof)] = qd[dof];
    }
    qd_ = qd;
    mj_forward(m_.get(), d_.get());
  }

  // qvel = T qd (after set_state).
  Eigen::MatrixXd T() const {
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nv_, model_.nv);
    if (model_.root_mode == RootMode::free) {
      T.block<3, 3>(free_dof_, 0) = R_;
      T.block<3, 3>(free_dof_ + 3, 3) = Mat3::Identity();
    }
    for (int dof = model_.root_nv(); dof < model_.nv; ++dof) T(mujoco_dof(dof), dof) = 1;
    return T;
  }

  // M in our coordinates: T^T M_mujoco T.
  Eigen::MatrixXd mass_matrix() const {
    Eigen::MatrixXd M(nv_, nv_);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense(nv_, nv_);
    mj_fullM(m_.get(), dense.data(), d_->qM);
    M = dense;
    return T().transpose() * M * T();
  }
  Eigen::MatrixXd mujoco_mass_matrix() const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense(nv_, nv_);
    mj_fullM(m_.get(), dense.data(), d_->qM);
    return dense;
  }

  // C in our coordinates: T^T (C_mujoco + M_mujoco dT/dt qd), dT/dt qd = [R (w x v); 0].
  Eigen::VectorXd bias_forces() const {
    Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, nv_);
    if (model_.root_mode == RootMode::free) {
      Eigen::VectorXd tdot = Eigen::VectorXd::Zero(nv_);
      tdot.segment<3>(free_dof_) = R_ * qd_.segment<3>(3).cross(qd_.head<3>());
      c += mujoco_mass_matrix() * tdot;
    }
    return T().transpose() * c;
  }

  // dL/dqd of tendon i in our coordinates: ten_J T.
  Eigen::RowVectorXd moment_arms(int i) const {
    const Eigen::Map<const Eigen::RowVectorXd> J(d_->ten_J + tendon_of_[i] * nv_, nv_);
    return J * T();
  }

 private:
  const Model& model_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
  std::string load_message_;
  int nv_ = 0, free_dof_ = -1, free_qpos_ = -1;
  std::vector<int> dof_of_, qpos_of_, body_of_, tendon_of_;
  Mat3 R_ = Mat3::Identity();
  Eigen::VectorXd qd_;
};

double relative_error(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& oracle) {
  return (ours - oracle).cwiseAbs().maxCoeff() / std::max(1.0, oracle.cwiseAbs().maxCoeff());
}

struct Worst {
  double position = 0, orientation = 0, length = 0, moment_arm = 0, M = 0, bias = 0;
};

Worst compare_with_mujoco(const Model& model, const std::string& stem, std::mt19937& rng,
                          int states) {
  MujocoModel mj(model, stem);
  EXPECT_TRUE(mj.loaded()) << mj.load_message();
  if (!mj.loaded()) return {};
  EXPECT_EQ(mj.load_message(), "") << "MuJoCo warned while loading the export";
  EXPECT_TRUE(mj.names_resolved()) << "a body, DoF or tendon name is missing from the export";
  if (!mj.names_resolved()) return {};
  EXPECT_EQ(mj.m()->nv, model.nv);
  EXPECT_EQ(mj.m()->ntendon, model.nmuscle());
  EXPECT_EQ(mj.m()->nu, model.nmuscle());
  Data data(model);
  Worst worst;
  Eigen::VectorXd q, qd;
  for (int s = 0; s < states; ++s) {
    test::random_state(model, rng, q, qd);
    mj.set_state(q, qd);
    kinematics_position(model, data, q);
    muscle_paths(model, data);
    for (int b = 0; b < model.nbody(); ++b) {
      const int id = mj.body(b);
      const Vec3 xpos = Eigen::Map<const Vec3>(mj.d()->xpos + 3 * id);
      const Eigen::Vector4d xquat = Eigen::Map<const Eigen::Vector4d>(mj.d()->xquat + 4 * id);
      const Eigen::Quaterniond ours(data.body_pose[b].R);
      const Eigen::Vector4d wxyz(ours.w(), ours.x(), ours.y(), ours.z());
      worst.position = std::max(worst.position, (xpos - data.body_pose[b].p).cwiseAbs().maxCoeff());
      // q and -q are the same rotation.
      worst.orientation = std::max(
          worst.orientation,
          std::min((xquat - wxyz).cwiseAbs().maxCoeff(), (xquat + wxyz).cwiseAbs().maxCoeff()));
    }
    for (int i = 0; i < model.nmuscle(); ++i) {
      worst.length = std::max(worst.length,
                              std::abs(mj.d()->ten_length[mj.tendon(i)] - data.muscle_length[i]));
      worst.moment_arm =
          std::max(worst.moment_arm,
                   (mj.moment_arms(i) - data.muscle_moment_arm.row(i)).cwiseAbs().maxCoeff());
    }
    worst.M = std::max(worst.M, relative_error(mass_matrix(model, data, q), mj.mass_matrix()));
    worst.bias =
        std::max(worst.bias, relative_error(bias_forces(model, data, q, qd), mj.bias_forces()));
  }
  EXPECT_EQ(g_mujoco_warnings, "") << "MuJoCo warned while computing";
  EXPECT_EQ(warning_count(mj.d()), 0);
  return worst;
}

void expect_agreement(const Worst& worst, const char* what, bool with_muscles = true) {
  EXPECT_LT(worst.position, 1e-12);
  EXPECT_LT(worst.orientation, 1e-12);
  EXPECT_LT(worst.length, 1e-9);
  EXPECT_LT(worst.moment_arm, 1e-9);
  EXPECT_LT(worst.M, 1e-9);
  EXPECT_LT(worst.bias, 1e-9);
  std::printf("%s vs MuJoCo %d, max deviation: xpos %.2e m, xquat %.2e, M %.2e (rel), C %.2e (rel)",
              what, mj_version(), worst.position, worst.orientation, worst.M, worst.bias);
  if (with_muscles) {
    std::printf(", tendon length %.2e m, moment arm %.2e m", worst.length, worst.moment_arm);
  }
  std::printf("\n");
  testing::Test::RecordProperty("max_xpos", std::to_string(worst.position));
  testing::Test::RecordProperty("max_xquat", std::to_string(worst.orientation));
  testing::Test::RecordProperty("max_tendon_length", std::to_string(worst.length));
  testing::Test::RecordProperty("max_moment_arm", std::to_string(worst.moment_arm));
  testing::Test::RecordProperty("max_rel_M", std::to_string(worst.M));
  testing::Test::RecordProperty("max_rel_C", std::to_string(worst.bias));
}

Model free_root_bundled_model() {
  std::string text = test::read_text(bundled_model_path());
  text = test::replace_once(text, "mode: fixed", "mode: free");
  return load_model(test::write_temp("allmin_free.yaml", text));
}

TEST(MujocoOracle, BundledModel) {
  const Model model = load_model(bundled_model_path());
  std::mt19937 rng(11);
  expect_agreement(compare_with_mujoco(model, "allmin", rng, 200), "bundled model");
}

TEST(MujocoOracle, BundledModelKeepsTheDofOrder) {
  // The joints of the bundled model are listed depth-first, so MuJoCo's DoF (and qpos)
  // order is the model file's (docs/interop.md).
  const Model model = load_model(bundled_model_path());
  MujocoModel mj(model, "allmin_order");
  ASSERT_TRUE(mj.loaded()) << mj.load_message();
  ASSERT_EQ(mj.m()->nv, model.nv);
  for (int d = 0; d < model.nv; ++d) EXPECT_EQ(mj.mujoco_dof(d), d) << model.dof_names[d];
}

TEST(MujocoOracle, BundledModelOnAFreeRoot) {
  const Model model = free_root_bundled_model();
  ASSERT_EQ(model.nv, 26);
  std::mt19937 rng(12);
  expect_agreement(compare_with_mujoco(model, "allmin_free", rng, 200), "free-root model");
}

TEST(MujocoOracle, RandomTrees) {
  // Random axes, joint rotations, full inertia tensors and fixed joints; joints listed in an
  // order that is often not depth-first, so the DoF maps are exercised.
  std::mt19937 rng(13);
  Worst worst;
  for (int t = 0; t < 12; ++t) {
    test::RandomTreeOptions options;
    options.bodies = 3 + t;
    options.free_root = t % 2 == 1;
    const Model model =
        load_model(test::write_temp("random_tree.yaml", test::random_tree_yaml(rng, options)));
    const Worst w = compare_with_mujoco(model, "random_tree", rng, 20);
    worst.position = std::max(worst.position, w.position);
    worst.orientation = std::max(worst.orientation, w.orientation);
    worst.M = std::max(worst.M, w.M);
    worst.bias = std::max(worst.bias, w.bias);
  }
  expect_agreement(worst, "random trees (no muscles)", false);
}

}  // namespace
}  // namespace allmin

namespace allmin {
namespace {

// MuJoCo's RK4 from (q0, qd0) over `duration` at step h, without limits, springs, actuation
// or contact; returns [q; qd] (fixed root: the coordinates map one to one).
Eigen::VectorXd simulate_mujoco(MujocoModel& mj, const Model& model, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& qd0, double h, double duration) {
  mjModel* m = mj.m();
  mjData* d = mj.d();
  m->opt.timestep = h;
  m->opt.integrator = mjINT_RK4;
  m->opt.disableflags |= mjDSBL_LIMIT | mjDSBL_PASSIVE | mjDSBL_ACTUATION | mjDSBL_CONTACT;
  mj_resetData(m, d);
  mj.set_state(q0, qd0);
  const long steps = std::lround(duration / h);
  for (long s = 0; s < steps; ++s) mj_step(m, d);
  EXPECT_EQ(warning_count(d), 0);
  Eigen::VectorXd y(2 * model.nv);
  for (int dof = 0; dof < model.nv; ++dof) {
    y[dof] = d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, model.dof_names[dof].c_str())]];
    y[model.nv + dof] = d->qvel[mj.mujoco_dof(dof)];
  }
  return y;
}

TEST(MujocoOracle, PassiveSimulation) {
  // The bundled model falling freely about its joints (gravity only: no muscles, no limits)
  // from random states. Reference: allmin's dynamics integrated by ARKODE's adaptive
  // Dormand-Prince at rtol = atol = 1e-13, whose own error is below 1e-11 here (at 1e-12 the
  // h = 1e-4 comparison below stalled at 1e-10; at 1e-13 it follows RK4's h^4 law).
  //
  // Bound. RK4's global error is e(h) = K h^4 + O(h^5), so MuJoCo at h and at h/2 differ by
  // (1 - 1/16) K h^4, and e(h/2) = |y(h) - y(h/2)| / 15 to leading order (Richardson). The
  // test requires |y_MuJoCo(h/2) - y_allmin| <= 2 |y(h) - y(h/2)| / 15 + 1e-10: any difference
  // in the dynamics themselves that exceeds MuJoCo's discretisation error fails it. It also
  // requires the error to fall at least 10x when h halves (16x for order 4), so the bound is
  // not met merely because the two MuJoCo runs drift apart. At h = 1e-4 the h^4 law predicts
  // e(h/2) / 5^4; allowed: twice that plus 1e-10 for the reference's own error.
  const Model model = load_model(bundled_model_path());
  MujocoModel mj(model, "allmin_sim");
  ASSERT_TRUE(mj.loaded()) << mj.load_message();
  Data data(model);
  IntegratorSettings settings;
  settings.kind = IntegratorKind::arkode_erk;
  settings.rtol = 1e-13;
  settings.atol = 1e-13;
  const int nv = model.nv;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  Integrator ours(
      2 * nv,
      [&](double, const double* y, double* ydot) {
        const Eigen::Map<const Eigen::VectorXd> q(y, nv), qd(y + nv, nv);
        Eigen::Map<Eigen::VectorXd>(ydot, nv) = qd;
        Eigen::Map<Eigen::VectorXd>(ydot + nv, nv) = forward_dynamics(model, data, q, qd, zero);
      },
      settings);
  constexpr double kDuration = 0.25, kStep = 1e-3;
  std::mt19937 rng(14);
  double worst_ratio = 1e300, worst_fine = 0, worst_coarse = 0, worst_fine_1e4 = 0;
  for (int run = 0; run < 5; ++run) {
    Eigen::VectorXd q, qd;
    test::random_state(model, rng, q, qd);
    Eigen::VectorXd y0(2 * nv), y_ours(2 * nv);
    y0 << q, qd;
    ours.reset(0, y0);
    ours.advance_to(kDuration, y_ours);
    const Eigen::VectorXd coarse = simulate_mujoco(mj, model, q, qd, kStep, kDuration);
    const Eigen::VectorXd fine = simulate_mujoco(mj, model, q, qd, kStep / 2, kDuration);
    const Eigen::VectorXd finest = simulate_mujoco(mj, model, q, qd, 1e-4, kDuration);
    const double e_coarse = (coarse - y_ours).cwiseAbs().maxCoeff();
    const double e_fine = (fine - y_ours).cwiseAbs().maxCoeff();
    const double richardson = (coarse - fine).cwiseAbs().maxCoeff() / 15;
    const double e_finest = (finest - y_ours).cwiseAbs().maxCoeff();
    EXPECT_LE(e_fine, 2 * richardson + 1e-10) << "run " << run;
    EXPECT_LE(e_finest, 2 * e_fine / 625 + 1e-10) << "run " << run;
    EXPECT_GE(e_coarse / e_fine, 10.0) << "run " << run << ": RK4 should converge as h^4";
    worst_ratio = std::min(worst_ratio, e_coarse / e_fine);
    worst_coarse = std::max(worst_coarse, e_coarse);
    worst_fine = std::max(worst_fine, e_fine);
    worst_fine_1e4 = std::max(worst_fine_1e4, e_finest);
  }
  EXPECT_EQ(g_mujoco_warnings, "");
  std::printf(
      "passive simulation, %.2f s, max |MuJoCo RK4 - allmin| over q [rad] and qd [rad/s]: "
      "h = %.0e s: %.2e, h = %.0e s: %.2e (smallest error ratio %.1f, 16 for order 4), "
      "h = 1e-4 s: %.2e\n",
      kDuration, kStep, worst_coarse, kStep / 2, worst_fine, worst_ratio, worst_fine_1e4);
  RecordProperty("max_sim_deviation_h_5e-4", std::to_string(worst_fine));
  RecordProperty("max_sim_deviation_h_1e-4", std::to_string(worst_fine_1e4));
}

}  // namespace
}  // namespace allmin

namespace allmin {
namespace {

TEST(MujocoOracle, MuscleMapping) {
  // The points where MuJoCo's rigid-tendon muscle is meant to agree with Haeufle et al.'s MTU
  // under a rigid tendon (l_CE = L_MTU - l_SEE0, docs/interop.md), through MuJoCo's own
  // muscle functions on the compiled model: F_max at the optimal length, half of it where
  // exp(-|x / dW|^nu) = 1/2 on both limbs, no force at the maximum shortening velocity
  // B_rel0 / A_rel0 l_CEopt/s, and our PEE force halfway between 1 and lmax (from the
  // model's MTU constants).
  const Model model = load_model(bundled_model_path());
  MujocoModel mj(model, "allmin_muscles");
  ASSERT_TRUE(mj.loaded()) << mj.load_message();
  const mjModel* m = mj.m();
  double worst = 0;
  for (int i = 0; i < model.nmuscle(); ++i) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, model.muscle_names[i].c_str());
    ASSERT_GE(a, 0) << model.muscle_names[i];
    const MuscleParameters& p = model.muscle_params[i];
    const MtuConstants& c = model.muscle_constants[i];
    const mjtNum* range = m->actuator_lengthrange + 2 * a;
    const mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
    const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
    const double acc0 = m->actuator_acc0[a];
    const auto length = [&](double l_rel) { return p.l_SEE0 + l_rel * p.l_CEopt; };
    const auto check = [&](double mujoco, double expected) {
      worst = std::max(worst, std::abs(mujoco - expected) / p.F_max);
    };
    check(mju_muscleGain(length(1), 0, range, acc0, gain), -p.F_max);
    const double x_asc = p.dW_asc * std::pow(std::log(2.0), 1 / p.nu_asc);
    const double x_des = p.dW_des * std::pow(std::log(2.0), 1 / p.nu_des);
    check(mju_muscleGain(length(1 - x_asc), 0, range, acc0, gain), -0.5 * p.F_max);
    check(mju_muscleGain(length(1 + x_des), 0, range, acc0, gain), -0.5 * p.F_max);
    const double v_max = p.B_rel0 / p.A_rel0 * p.l_CEopt;
    check(mju_muscleGain(length(1), -v_max, range, acc0, gain), 0);
    const double mid = 0.5 * (1 + gain[5]);  // halfway between 1 and lmax
    const double l_CE = mid * p.l_CEopt;
    check(mju_muscleBias(length(mid), range, acc0, bias), -c.K_PEE * c.pow_PEE(l_CE - c.l_PEE0));
  }
  EXPECT_LT(worst, 1e-12);
  std::printf("muscle mapping: max deviation at the matched points %.2e F_max\n", worst);
}

}  // namespace
}  // namespace allmin

namespace allmin {
namespace {

TEST(MujocoOracle, DeflectionEllipsesBecomeTheirCentres) {
  // A deflection ellipse with non-zero half-axes is exported as a site at its centre
  // (docs/interop.md). Bound: our path passes through a point X of the ring's disc, |X - C| <=
  // r = max half-axis (the rim point when it deflects, the crossing of the straight line
  // with the disc when not), so by the triangle inequality the two lengths differ by <= 2 r.
  Worst worst;
  double worst_fraction = 0;  // of the bound 2 r
  for (const char* ellipse :
       {"{center: [0.03, 0, -0.28], half_axes: [0.08, 0.08]}",
        "{center: [0.05, 0.01, -0.26], rpy: [20, -35, 10], half_axes: [0.012, 0.006]}",
        "{center: [0.06, 0, -0.30], rpy: [0, 0, 0], half_axes: [0.01, 0.02]}"}) {
    std::string text = test::read_text(test::data_path("good/two_link_arm.yaml"));
    text = test::replace_once(
        text,
        "        - {body: upper_arm, ellipse: {center: [0.03, 0, -0.28], half_axes: [0, 0]}}\n",
        std::string("        - {body: upper_arm, ellipse: ") + ellipse + "}\n");
    const Model model = load_model(test::write_temp("arm_with_ellipse.yaml", text));
    MujocoModel mj(model, "arm_with_ellipse");
    ASSERT_TRUE(mj.loaded()) << mj.load_message();
    EXPECT_EQ(mj.load_message(), "");
    Data data(model);
    std::mt19937 rng(15);
    Eigen::VectorXd q, qd;
    for (int s = 0; s < 100; ++s) {
      test::random_state(model, rng, q, qd);
      mj.set_state(q, qd);
      kinematics_position(model, data, q);
      muscle_paths(model, data);
      for (int i = 0; i < model.nmuscle(); ++i) {
        double bound = 0;
        for (int k = 0; k < model.muscle_pathnum[i]; ++k) {
          bound += 2 * model.path_points[model.muscle_pathadr[i] + k].half_axes.maxCoeff();
        }
        const double deviation = std::abs(mj.d()->ten_length[mj.tendon(i)] - data.muscle_length[i]);
        EXPECT_LE(deviation, bound + 1e-12) << ellipse;
        worst.length = std::max(worst.length, deviation);
        if (bound > 0) worst_fraction = std::max(worst_fraction, deviation / bound);
      }
    }
  }
  std::printf("deflection ellipses as centre sites: max length deviation %.2e m (%.0f %% of 2 r)\n",
              worst.length, 100 * worst_fraction);
}

}  // namespace
}  // namespace allmin

namespace allmin {
namespace {

TEST(MujocoOracle, LimitLaws) {
  // Seed eq. 2 with zero thresholds is a spring-damper everywhere, exported as joint stiffness
  // and damping: MuJoCo's passive forces equal our limit forces. Laws with thresholds at the
  // range become MuJoCo limits there (inside the range both engines apply nothing).
  const Model model = load_model(bundled_model_path());
  MujocoModel mj(model, "allmin_limits");
  ASSERT_TRUE(mj.loaded()) << mj.load_message();
  std::mt19937 rng(16);
  Eigen::VectorXd q, qd, ours(model.nv);
  double worst = 0;
  int springs = 0;
  for (int s = 0; s < 100; ++s) {
    test::random_state(model, rng, q, qd);
    // The wrists' range is [0, 0], so random_state puts them at exactly 0, where eq. 2 as
    // written (and ours) has no damping either (neither q < q_l nor q > q_u): move them off.
    for (int d = 0; d < model.nv; ++d) {
      if (model.dof_range_lower[d] == model.dof_range_upper[d]) {
        q[d] = std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
      }
    }
    mj.set_state(q, qd);
    joint_limit_forces(model, q, qd, ours);
    for (int d = 0; d < model.nv; ++d) {
      worst = std::max(worst, std::abs(mj.d()->qfrc_passive[mj.mujoco_dof(d)] - ours[d]) /
                                  std::max(1.0, std::abs(ours[d])));
    }
  }
  for (int d = 0; d < model.nv; ++d) {
    const int j = mj_name2id(mj.m(), mjOBJ_JOINT, model.dof_names[d].c_str());
    const bool spring = model.dof_limit_lower[d] == model.dof_limit_upper[d];
    springs += spring;
    EXPECT_EQ(mj.m()->jnt_limited[j], spring ? 0 : 1) << model.dof_names[d];
    if (!spring) {
      EXPECT_EQ(mj.m()->jnt_range[2 * j], model.dof_limit_lower[d]) << model.dof_names[d];
      EXPECT_EQ(mj.m()->jnt_range[2 * j + 1], model.dof_limit_upper[d]) << model.dof_names[d];
    }
  }
  EXPECT_EQ(springs, 6);  // lumbar and cervical (2 + 2), both wrists
  EXPECT_LT(worst, 1e-12);
  std::printf("limit laws: %d springs, max relative deviation of the passive forces %.2e\n",
              springs, worst);
}

}  // namespace
}  // namespace allmin
