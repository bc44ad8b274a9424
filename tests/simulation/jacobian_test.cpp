// The structured Jacobian and the block Schur solver: the Jacobian against central difference
// quotients of the whole right-hand side, the block structure the solver relies on, the solver
// against a dense LU, and whole runs against a reference at a very tight tolerance.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "allmin/controllers/controller.hpp"
#include "allmin/controllers/lambda_controller.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/root_motion.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/simulation/block_schur_solver.hpp"
#include "allmin/simulation/jacobian.hpp"
#include "allmin/simulation/simulation.hpp"
#include "simulation_cases.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

// A matrix with the solver's structure (entries between different blocks zero) equals the
// dense LU's solution to rounding: relative residual and deviation of order eps cond(A).
TEST(BlockSchurSolver, MatchesDenseLu) {
  // Blocks of sizes 1 to 4: every closed-form inverse and the LU beyond.
  const int n = 14;
  const std::vector<std::vector<int>> blocks = {{3, 9}, {4, 5, 11}, {7}, {10, 8, 12, 13}};
  std::vector<int> group(n, -1);
  for (size_t b = 0; b < blocks.size(); ++b) {
    for (int i : blocks[b]) group[i] = static_cast<int>(b);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::MatrixXd A(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const bool decoupled = group[r] >= 0 && group[c] >= 0 && group[r] != group[c];
      A(r, c) = decoupled ? 0.0 : uniform(rng);
    }
    A(r, r) += 4;  // well conditioned, like I - gamma J at small gamma
  }
  const Eigen::VectorXd b =
      Eigen::VectorXd::NullaryExpr(n, [&](Eigen::Index) { return uniform(rng); });
  BlockSchurSolver solver(n, blocks);
  EXPECT_EQ(solver.core_size(), 4);
  ASSERT_TRUE(solver.factorize(A.data()));
  Eigen::VectorXd x = b;
  solver.solve(x.data());
  const Eigen::VectorXd expected = A.partialPivLu().solve(b);
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff() * 100);
  EXPECT_LT((A * x - b).cwiseAbs().maxCoeff(), 1e-13);
  // A singular block is reported, not divided by.
  Eigen::MatrixXd singular = A;
  singular.row(7).setZero();
  EXPECT_FALSE(solver.factorize(singular.data()));
  EXPECT_THROW(BlockSchurSolver(4, {{0, 1}, {1, 2}}), std::invalid_argument);
}

// The solver's answer against FullPivLU's. Both are backward stable here (LU with partial
// pivoting, O(1) growth on these diagonally dominant or near-identity matrices, and well
// conditioned blocks), so the relative residual ||A x - b|| / (||A|| ||x||) (infinity norms) is
// a small multiple of n eps: 1e3 eps holds for n <= 150 with room. The forward error is then
// at most cond(A) times the sum of the two backward errors: 2e3 eps cond(A).
void expect_solves_like_dense_lu(BlockSchurSolver& solver, const Eigen::MatrixXd& A,
                                 const Eigen::VectorXd& b, const std::string& what) {
  const double eps = std::numeric_limits<double>::epsilon();
  Eigen::VectorXd x = b;
  solver.solve(x.data());
  const double norm_A = A.cwiseAbs().rowwise().sum().maxCoeff();
  const double residual =
      (A * x - b).lpNorm<Eigen::Infinity>() / (norm_A * x.lpNorm<Eigen::Infinity>());
  EXPECT_LE(residual, 1e3 * eps) << what;
  const Eigen::VectorXd reference = A.fullPivLu().solve(b);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd sigma = svd.singularValues();
  const double condition = sigma[0] / sigma[sigma.size() - 1];
  const double error =
      (x - reference).lpNorm<Eigen::Infinity>() / reference.lpNorm<Eigen::Infinity>();
  EXPECT_LE(error, 2e3 * eps * condition) << what << " (cond " << condition << ")";
  std::printf("%s: residual %.2g eps, error %.2g eps, cond %.3g\n", what.c_str(), residual / eps,
              error / eps, condition);
}

// A Newton-like matrix with kinematic rows: in a canonical order, rows 0-5 are e_p - g_k e_v
// with v = 6-11 (g_3 = 0: still exact), 12 is a further core state (like a root coordinate), 13-24
// form blocks of sizes 1 to 4; everything else is random with +4 on the diagonal, entries
// between different blocks zero. `permutation` renumbers the states (a non-contiguous core and
// scattered kinematic rows).
struct KinematicCase {
  Eigen::MatrixXd A;
  std::vector<std::vector<int>> blocks;
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> state;  // canonical index -> state index
};

KinematicCase kinematic_case(bool permuted, unsigned seed) {
  const int n = 25;
  const std::vector<std::vector<int>> blocks = {
      {13, 14}, {15, 16, 17}, {18}, {19, 20, 21, 22}, {23, 24}};
  std::vector<int> group(n, -1);
  for (size_t b = 0; b < blocks.size(); ++b) {
    for (int i : blocks[b]) group[i] = static_cast<int>(b);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::MatrixXd canonical(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const bool decoupled = group[r] >= 0 && group[c] >= 0 && group[r] != group[c];
      canonical(r, c) = decoupled ? 0.0 : uniform(rng);
    }
    canonical(r, r) += 4;
  }
  for (int k = 0; k < 6; ++k) {
    canonical.row(k).setZero();
    canonical(k, k) = 1;
    canonical(k, 6 + k) = k == 3 ? 0.0 : -(0.3 + 0.1 * k);
  }
  KinematicCase c;
  c.state.resize(n);
  for (int i = 0; i < n; ++i) c.state[i] = i;
  if (permuted) std::shuffle(c.state.begin(), c.state.end(), rng);
  c.A.resize(n, n);
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) c.A(c.state[r], c.state[col]) = canonical(r, col);
  }
  for (const auto& block : blocks) {
    c.blocks.emplace_back();
    for (int i : block) c.blocks.back().push_back(c.state[i]);
  }
  for (int k = 0; k < 6; ++k) c.pairs.emplace_back(c.state[k], c.state[6 + k]);
  return c;
}

// With exact kinematic rows the reduced core (7 of 13 states) solves like a dense LU.
TEST(BlockSchurSolver, KinematicRowsMatchDenseLu) {
  for (const bool permuted : {false, true}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const KinematicCase c = kinematic_case(permuted, seed);
      const int n = static_cast<int>(c.A.rows());
      BlockSchurSolver solver(n, c.blocks, c.pairs);
      EXPECT_EQ(solver.core_size(), 13);
      ASSERT_TRUE(solver.factorize(c.A.data()));
      EXPECT_TRUE(solver.reduced());
      std::mt19937 rng(seed + 10);
      std::uniform_real_distribution<double> uniform(-1, 1);
      const Eigen::VectorXd b =
          Eigen::VectorXd::NullaryExpr(n, [&](Eigen::Index) { return uniform(rng); });
      std::ostringstream what;
      what << (permuted ? "permuted" : "canonical") << " seed " << seed;
      expect_solves_like_dense_lu(solver, c.A, b, what.str());
      // A second solve with the same factorization (nothing left over from the first).
      expect_solves_like_dense_lu(solver, c.A, 2 * b.reverse(), what.str() + ", second rhs");
    }
  }
}

// A declared kinematic row that is not exactly e_p - g e_v falls back to the whole core: each
// of these perturbations would give a wrong answer if the reduction ignored it (the last two
// by far less, but they must not be taken as exact either).
TEST(BlockSchurSolver, InexactKinematicRowFallsBack) {
  for (const bool permuted : {false, true}) {
    const KinematicCase c = kinematic_case(permuted, 5);
    const int n = static_cast<int>(c.A.rows());
    const auto at = [&](int canonical_row, int canonical_column) {
      return std::pair<int, int>(c.state[canonical_row], c.state[canonical_column]);
    };
    const std::vector<std::pair<std::string, std::pair<int, int>>> changes = {
        {"core column", at(2, 12)},   {"another velocity", at(4, 9)},
        {"block column", at(1, 16)},  {"velocity of a zero pair", at(3, 10)},
        {"diagonal", at(0, 0)},       {"tiny entry", at(5, 13)},
        {"denormal entry", at(5, 24)}};
    for (const auto& [what, entry] : changes) {
      Eigen::MatrixXd A = c.A;
      double& a = A(entry.first, entry.second);
      if (what == "diagonal") {
        a = 1 + std::numeric_limits<double>::epsilon();
      } else if (what == "tiny entry") {
        a = 1e-300;
      } else if (what == "denormal entry") {
        a = std::numeric_limits<double>::denorm_min();
      } else {
        a = 0.25;
      }
      BlockSchurSolver solver(n, c.blocks, c.pairs);
      ASSERT_TRUE(solver.factorize(A.data())) << what;
      EXPECT_FALSE(solver.reduced()) << what;
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2);
      expect_solves_like_dense_lu(solver, A, b,
                                  std::string(permuted ? "permuted, " : "canonical, ") + what);
    }
    // A row's g is read from A: another value in the v column is still kinematic.
    {
      Eigen::MatrixXd A = c.A;
      A(c.state[3], c.state[9]) = 0.25;
      A(c.state[4], c.state[10]) = -1e-300;
      BlockSchurSolver solver(n, c.blocks, c.pairs);
      ASSERT_TRUE(solver.factorize(A.data()));
      EXPECT_TRUE(solver.reduced());
      expect_solves_like_dense_lu(solver, A, Eigen::VectorXd::LinSpaced(n, 2, -1), "other g");
    }
    // And back: the next exact matrix is reduced again.
    BlockSchurSolver solver(n, c.blocks, c.pairs);
    Eigen::MatrixXd A = c.A;
    A(c.state[2], c.state[12]) = 0.25;
    ASSERT_TRUE(solver.factorize(A.data()));
    EXPECT_FALSE(solver.reduced());
    ASSERT_TRUE(solver.factorize(c.A.data()));
    EXPECT_TRUE(solver.reduced());
    expect_solves_like_dense_lu(solver, c.A, Eigen::VectorXd::Ones(n), "reduced again");
  }
}

// Singular or non-finite blocks and cores are reported (factorize false), reduced or not.
TEST(BlockSchurSolver, SingularOrNonFiniteIsReported) {
  for (const bool permuted : {false, true}) {
    const KinematicCase c = kinematic_case(permuted, 6);
    const int n = static_cast<int>(c.A.rows());
    const auto s = [&](int canonical) { return c.state[canonical]; };
    BlockSchurSolver solver(n, c.blocks, c.pairs);
    ASSERT_TRUE(solver.factorize(c.A.data()));
    // The 2 x 2 block {13, 14} and the 3 x 3 block {15, 16, 17} singular, with small integers
    // (exact products: the closed forms' determinant is exactly zero, FMA or not).
    Eigen::MatrixXd A = c.A;
    A(s(13), s(13)) = 1, A(s(13), s(14)) = 2, A(s(14), s(13)) = 2, A(s(14), s(14)) = 4;
    EXPECT_FALSE(solver.factorize(A.data()));
    A = c.A;
    const double rows3[3][3] = {{1, 2, 3}, {2, 4, 6}, {1, 1, 1}};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A(s(15 + i), s(15 + j)) = rows3[i][j];
    }
    EXPECT_FALSE(solver.factorize(A.data()));
    // The 4 x 4 block singular (through the FullPivLU).
    A = c.A;
    for (int j : {19, 20, 21, 22}) A(s(22), s(j)) = A(s(19), s(j)) + A(s(20), s(j));
    EXPECT_FALSE(solver.factorize(A.data()));
    // A core row of zeros: the reduced core W is singular ...
    A = c.A;
    A.row(s(12)).setZero();
    EXPECT_FALSE(solver.factorize(A.data()));
    EXPECT_TRUE(solver.reduced());
    // ... and with a kinematic row inexact, the whole core S.
    A(s(1), s(12)) = 0.5;
    EXPECT_FALSE(solver.factorize(A.data()));
    EXPECT_FALSE(solver.reduced());
    // Non-finite entries: in a core column, a block, a kinematic row (then the fallback LU).
    for (const auto& [r, col] :
         std::vector<std::pair<int, int>>{{12, 7}, {16, 15}, {18, 4}, {2, 8}, {0, 0}, {8, 16}}) {
      for (const double bad :
           {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        A = c.A;
        A(s(r), s(col)) = bad;
        EXPECT_FALSE(solver.factorize(A.data())) << r << ", " << col << ": " << bad;
      }
    }
    ASSERT_TRUE(solver.factorize(c.A.data()));
  }
  EXPECT_THROW(BlockSchurSolver(4, {{0, 1}}, {{2, 2}}), std::invalid_argument);
  EXPECT_THROW(BlockSchurSolver(4, {{0, 1}}, {{2, 1}}), std::invalid_argument);
  EXPECT_THROW(BlockSchurSolver(5, {{0}}, {{1, 2}, {2, 3}}), std::invalid_argument);
  EXPECT_THROW(BlockSchurSolver(5, {{0}}, {{1, 2}, {1, 3}}), std::invalid_argument);
  EXPECT_THROW(BlockSchurSolver(5, {{0}}, {{1, 3}, {2, 3}}), std::invalid_argument);
}

struct JacobianCase {
  Model model;
  ContactModel contacts;
  VecX y;
  std::shared_ptr<VehicleMotion> vehicle;  // a prescribed root's motion, or none
  double t = 0;
};

// The case's contacts and vehicle motion (the contacts as given: not compiled).
Environment case_environment(const JacobianCase& c) {
  Environment e;
  e.contacts = c.contacts;
  if (c.vehicle) e.root_motion = *c.vehicle;
  return e;
}

// A state away from equilibrium: random velocities, stretched CE lengths, varied calcium and,
// with contacts, the body pressed 4 mm into its seat and the anchors displaced.
VecX perturbed_state(Simulation& sim, VecX y, std::mt19937& rng) {
  const StateLayout& layout = sim.layout();
  const Model& model = sim.model();
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int i = 0; i < model.nv; ++i) y[layout.qd + i] = 0.5 * uniform(rng);
  for (int m = 0; m < model.nmuscle(); ++m) {
    y[layout.lce + m] *= 1 + 0.01 * uniform(rng);
    y[layout.gamma + m] = 0.3 + 0.25 * uniform(rng);
  }
  if (layout.size > layout.contact) {
    y[2] -= 0.004;
    for (int i = layout.contact; i < layout.size; ++i) y[i] += 0.002 * uniform(rng);
  }
  return y;
}

std::vector<JacobianCase> jacobian_cases() {
  std::vector<JacobianCase> cases;
  {
    JacobianCase c{load_model(bundled_model_path()), {}, {}, {}, 0};
    Simulation sim(c.model);
    std::mt19937 rng(1);
    c.y = perturbed_state(sim, sim.rest_state(VecX::Zero(c.model.nq), 0.2), rng);
    cases.push_back(std::move(c));
  }
  {
    JacobianCase c{test::seated_occupant_model(), {}, {}, {}, 0};
    const VecX q = test::seated_posture(c.model);
    c.contacts = test::seated_contacts(c.model, q);
    Simulation sim(c.model, test::environment({}, c.contacts));
    std::mt19937 rng(2);
    c.y = perturbed_state(sim, sim.rest_state(q, 0.2), rng);
    cases.push_back(std::move(c));
  }
  {
    // Passive braking at 0.3 s (decelerating): prescribed root, planes in the vehicle frame,
    // ellipsoids; its initial state presses the spheres into their planes.
    LoadedScenario loaded =
        load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/braking-passive.yaml");
    JacobianCase c{loaded.model, loaded.scenario.contacts, {}, {}, 0.3};
    c.vehicle = std::make_shared<VehicleMotion>(loaded.scenario.vehicle_motion,
                                                c.model.root_rotation, c.model.root_position);
    Simulation sim(c.model, test::environment({}, c.contacts));
    std::mt19937 rng(3);
    VecX y = sim.rest_state(loaded.scenario.initial_q, 0.2);
    for (int i = sim.layout().contact; i < sim.layout().size; ++i) {
      y[i] += 0.002 * std::uniform_real_distribution<double>(-1, 1)(rng);  // stretch the springs
    }
    c.y = y;
    cases.push_back(std::move(c));
  }
  return cases;
}

// Per column j, the structured Jacobian against central differences of the whole right-hand
// side (step eps^(1/3) |y_j|, error O(eps^(2/3)) ~ 1e-11 relative). The structured columns are
// forward differences or chain rules on forward differences with the same step h_j, so their
// error is that of a forward difference quotient of the whole right-hand side at h_j, which we
// measure per column as |J_forward - J_central|. That measure is itself noisy: a forward
// quotient's rounding error is ~eps |f| / (h |J|) relative, and where a muscle force of ~1e3 N
// changes by ~20 N per unit gamma (or an acceleration of ~800 rad/s^2 by ~9) that is ~1e-6 and
// partly cancels by chance. So the deviation may exceed 4 x the measure by 1e-5 of the column
// (Newton needs far less: its matrix is reused across steps). The q and qd columns are such
// forward quotients; the test is about the muscle and anchor columns.
// Entries that couple two local blocks are exactly zero in the central differences (the states
// do not enter each other's rows at all), which is what the Schur solver assumes.
TEST(StructuredJacobian, MatchesDifferenceQuotients) {
  for (JacobianCase& c : jacobian_cases()) {
    SCOPED_TRACE(c.contacts.pairs.empty() ? "arm model"
                 : c.vehicle              ? "braking"
                                          : "seated occupant");
    const Environment environment = case_environment(c);
    Workspace workspace(c.model, environment);
    ContactData& contact_data = workspace.contact;
    // Every pair sticking, then every pair sliding (the friction modes are the caller's).
    for (const int sliding : {0, 1}) {
      if (sliding && c.contacts.pairs.empty()) continue;
      SCOPED_TRACE(sliding ? "sliding" : "sticking");
      std::fill(contact_data.sliding.begin(), contact_data.sliding.end(),
                static_cast<char>(sliding));
      const StateLayout layout = state_layout(c.model, environment);
      const int n = layout.size;
      Data data(c.model);
      data.muscle_excitation.setConstant(0.4);
      const RhsFunction rhs = [&](double t, const double* y, double* ydot) {
        evaluate_rhs(c.model, environment, data, workspace, t, y, ydot);
      };
      StructuredJacobian structured(c.model, environment, workspace);
      Eigen::MatrixXd J(n, n);
      EXPECT_EQ(structured.evaluate(data, rhs, {}, c.t, c.y.data(), J.data()),
                1 + c.model.nq + c.model.nv);
      if (!c.contacts.pairs.empty()) {
        // The case must exercise contact forces.
        evaluate_rhs(c.model, environment, data, workspace, c.t, c.y.data(), VecX(n).data());
        int touching = 0;
        for (double f : contact_data.normal_force) touching += f > 0;
        EXPECT_GE(touching, 4);
      }
      VecX f0(n), fp(n), fm(n), y = c.y;
      rhs(c.t, y.data(), f0.data());
      std::vector<int> group(n, -1);
      const auto blocks = structured.local_blocks();
      for (size_t b = 0; b < blocks.size(); ++b) {
        for (int i : blocks[b]) group[i] = static_cast<int>(b);
      }
      double worst_ratio = 0;
      for (int j = 0; j < n; ++j) {
        const double scale = std::max(std::abs(c.y[j]), 1e-2);
        const double hc = std::cbrt(std::numeric_limits<double>::epsilon()) * scale;
        const double hf = structured.difference_step(j, c.y[j]);
        y[j] = c.y[j] + hc;
        rhs(c.t, y.data(), fp.data());
        y[j] = c.y[j] - hc;
        rhs(c.t, y.data(), fm.data());
        const VecX central = (fp - fm) / (2 * hc);
        y[j] = c.y[j] + hf;
        rhs(c.t, y.data(), fp.data());
        y[j] = c.y[j];
        const VecX forward = (fp - f0) / hf;
        const double column = central.cwiseAbs().maxCoeff();
        const double forward_error = (forward - central).cwiseAbs().maxCoeff();
        const double deviation = (J.col(j) - central).cwiseAbs().maxCoeff();
        const double bound = 4 * forward_error + 1e-5 * column + 1e-12;
        Eigen::Index row = 0;
        (J.col(j) - central).cwiseAbs().maxCoeff(&row);
        EXPECT_LE(deviation, bound)
            << "column " << state_name(c.model, j) << ", row "
            << state_name(c.model, static_cast<int>(row)) << " (structured " << J(row, j)
            << ", forward " << forward[row] << ", central " << central[row] << "), |J| " << column;
        worst_ratio = std::max(worst_ratio, deviation / bound);
        for (int i = 0; i < n; ++i) {
          if (group[i] >= 0 && group[j] >= 0 && group[i] != group[j]) {
            ASSERT_EQ(central[i], 0.0) << state_name(c.model, i) << " / " << state_name(c.model, j);
          }
        }
      }
      std::printf("worst deviation / bound: %.3g\n", worst_ratio);
    }
  }
}

// The velocity columns through evaluate_rhs_same_positions must give the same bits as through
// the whole right-hand side (it skips only stages that depend on q alone), for the arm model,
// the seated occupant, passive braking (prescribed root), standing (free root, ground contact)
// and with lambda controllers; and so must the right-hand side itself after a change of every
// non-position state.
TEST(StructuredJacobian, SamePositionColumnsAreBitIdentical) {
  std::vector<JacobianCase> cases = jacobian_cases();
  {
    // standing.yaml holds its pelvis; this case frees it (a free root on the ground).
    std::string text = test::read_text(std::string(ALLMIN_SCENARIO_DIR) + "/standing.yaml");
    text = test::replace_once(text, "root: {mode: fixed}", "root: {mode: free}");
    LoadedScenario loaded = load_scenario(test::write_temp("standing_free.yaml", text));
    ASSERT_EQ(loaded.model.root_mode, RootMode::free);
    JacobianCase c{loaded.model, loaded.scenario.contacts, {}, {}, 0.1};
    Simulation sim(c.model, test::environment({}, c.contacts));
    std::mt19937 rng(5);
    c.y = perturbed_state(sim, sim.rest_state(loaded.scenario.initial_q, 0.2), rng);
    cases.push_back(std::move(c));
  }
  for (const bool with_controllers : {false, true}) {
    for (JacobianCase& c : cases) {
      SCOPED_TRACE(testing::Message() << "case with " << c.contacts.pairs.size() << " pairs, "
                                      << (with_controllers ? "controllers" : "no controllers"));
      const Environment environment = case_environment(c);
      Workspace workspace(c.model, environment);
      ControllerSet& controllers = workspace.controllers;
      if (with_controllers) {
        const std::vector<int> muscles = {0, c.model.nmuscle() - 1};
        std::vector<LambdaParameters> gains(2);
        for (size_t i = 0; i < 2; ++i) gains[i].lambda = 0.97 * c.y[c.model.nq + c.model.nv + i];
        controllers.add(c.model, std::make_shared<LambdaController>(muscles, gains, 0.0, true));
      }
      const int n = state_layout(c.model, environment).size;
      ASSERT_EQ(n, c.y.size());
      Data data(c.model);
      const auto open_loop = [](double, Eigen::VectorXd& u) { u.setConstant(0.4); };
      const RhsFunction rhs = [&](double t, const double* y, double* ydot) {
        open_loop(t, data.muscle_excitation);
        evaluate_rhs(c.model, environment, data, workspace, t, y, ydot);
      };
      const RhsFunction same_positions = [&](double t, const double* y, double* ydot) {
        open_loop(t, data.muscle_excitation);
        evaluate_rhs_same_positions(c.model, environment, data, workspace, t, y, ydot);
      };
      if (with_controllers) {
        rhs(c.t, c.y.data(), VecX(n).data());
        controllers.start(c.model, c.t, data);
      }
      StructuredJacobian structured(c.model, environment, workspace);
      Eigen::MatrixXd whole(n, n), reused(n, n);
      const int calls = structured.evaluate(data, rhs, open_loop, c.t, c.y.data(), whole.data());
      EXPECT_EQ(
          structured.evaluate(data, rhs, open_loop, c.t, c.y.data(), reused.data(), same_positions),
          calls);
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          ASSERT_EQ(reused(i, j), whole(i, j))
              << state_name(c.model, i) << " / " << state_name(c.model, j);
        }
      }
      // The right-hand side alone: every non-position state changed, then both variants.
      VecX y = c.y, base(n), expected(n), actual(n);
      for (int i = c.model.nq; i < n; ++i) y[i] += 1e-3 * (1 + std::abs(y[i]));
      rhs(c.t, c.y.data(), base.data());  // the position stages at c.y's q
      same_positions(c.t, y.data(), actual.data());
      rhs(c.t, y.data(), expected.data());
      for (int i = 0; i < n; ++i) ASSERT_EQ(actual[i], expected[i]) << state_name(c.model, i);
      EXPECT_GT((actual - base).segment(c.model.nq, c.model.nv).cwiseAbs().minCoeff(), 0)
          << "every acceleration must change with the velocities";
    }
  }
}

// The Newton matrices I - g J of the three Jacobian cases (fixed pelvis; a free root, whose
// quaternion rows are not kinematic; braking with a prescribed root and ten contacts) at a
// typical BDF step and a long one: the q rows of the structured Jacobian are exact, so the
// reduction applies, and the solve matches a dense LU (bound of expect_solves_like_dense_lu).
// CVODE's difference quotients are not exact there: the fallback's answer matches too.
TEST(BlockSchurSolver, NewtonMatricesMatchDenseLu) {
  for (const JacobianCase& c : jacobian_cases()) {
    const Environment environment = case_environment(c);
    Workspace workspace(c.model, environment);
    const int n = state_layout(c.model, environment).size;
    Data data(c.model);
    data.muscle_excitation.setConstant(0.4);
    const RhsFunction rhs = [&](double t, const double* y, double* ydot) {
      evaluate_rhs(c.model, environment, data, workspace, t, y, ydot);
    };
    StructuredJacobian structured(c.model, environment, workspace);
    const auto pairs = structured.kinematic_pairs();
    EXPECT_EQ(static_cast<int>(pairs.size()), c.model.njoint_coordinates());
    Eigen::MatrixXd J(n, n);
    structured.evaluate(data, rhs, {}, c.t, c.y.data(), J.data());
    for (const auto& [p, v] : pairs) {
      ASSERT_EQ(J(p, v), 1.0) << state_name(c.model, p);
      ASSERT_EQ(J.row(p).cwiseAbs().sum(), 1.0) << state_name(c.model, p);
    }
    BlockSchurSolver solver(n, structured.local_blocks(), pairs);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> uniform(-1, 1);
    const Eigen::VectorXd b =
        Eigen::VectorXd::NullaryExpr(n, [&](Eigen::Index) { return uniform(rng); });
    for (const double g : {1e-3, 2e-2}) {
      const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - g * J;
      ASSERT_TRUE(solver.factorize(A.data()));
      EXPECT_TRUE(solver.reduced());
      std::ostringstream what;
      what << "n " << n << ", g " << g;
      expect_solves_like_dense_lu(solver, A, b, what.str());
      // From J itself (what the integrator factors): the same matrix as A but for the
      // diagonal's rounding (one fma), so the same bound against A's dense LU; with that
      // rounding formed explicitly, the same answer to the last bit.
      ASSERT_TRUE(solver.factorize_newton(J.data(), g));
      EXPECT_TRUE(solver.reduced());
      expect_solves_like_dense_lu(solver, A, b, what.str() + ", from J");
      Eigen::VectorXd from_jacobian = b;
      solver.solve(from_jacobian.data());
      Eigen::MatrixXd formed = -g * J;
      for (int i = 0; i < n; ++i) formed(i, i) = std::fma(-g, J(i, i), 1.0);
      ASSERT_TRUE(solver.factorize(formed.data()));
      Eigen::VectorXd from_formed = b;
      solver.solve(from_formed.data());
      EXPECT_EQ((from_jacobian - from_formed).cwiseAbs().maxCoeff(), 0.0) << what.str();
      // Refactoring the same J for another gamma (as CVODE does between Jacobians) reuses the
      // pattern found for the first: the same answer, to the bit, as a fresh factorization.
      BlockSchurSolver fresh(n, structured.local_blocks(), pairs);
      ASSERT_TRUE(solver.factorize_newton(J.data(), g));
      for (const double g2 : {g / 3, 2 * g}) {
        ASSERT_TRUE(solver.factorize_newton(J.data(), g2, true));
        ASSERT_TRUE(fresh.factorize_newton(J.data(), g2));
        EXPECT_EQ(solver.reduced(), fresh.reduced());
        Eigen::VectorXd reused_solution = b, fresh_solution = b;
        solver.solve(reused_solution.data());
        fresh.solve(fresh_solution.data());
        EXPECT_EQ((reused_solution - fresh_solution).cwiseAbs().maxCoeff(), 0.0)
            << what.str() << ", g2 " << g2;
      }
      // The q rows with a rounding-level error, as a difference quotient of CVODE's gives them.
      Eigen::MatrixXd inexact = A;
      inexact(pairs[0].first, pairs[0].first) += std::numeric_limits<double>::epsilon();
      inexact(pairs[1].first, pairs[0].second) = 1e-14;
      ASSERT_TRUE(solver.factorize(inexact.data()));
      EXPECT_FALSE(solver.reduced());
      expect_solves_like_dense_lu(solver, inexact, b, what.str() + ", not kinematic");
    }
  }
}

// The joint angles of a scenario run every output row (columns q/<dof>).
std::vector<VecX> scenario_angles(const LoadedScenario& loaded, const IntegratorSettings& settings,
                                  RunSummary* summary = nullptr) {
  Scenario s = loaded.scenario;
  s.integrator = settings;
  RunTable table;
  const RunSummary run = run_scenario(loaded.model, s, "", nullptr, &table);
  if (summary) *summary = run;
  std::vector<int> columns;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    if (table.columns[i].rfind("q/", 0) == 0) columns.push_back(static_cast<int>(i));
  }
  std::vector<VecX> out;
  const size_t width = table.columns.size();
  for (size_t row = 0; row * width < table.values.size(); ++row) {
    VecX q(columns.size());
    for (size_t k = 0; k < columns.size(); ++k) q[k] = table.values[row * width + columns[k]];
    out.push_back(q);
  }
  return out;
}

// With hybrid lambda controllers (delay 0) on the right elbow's muscles: u_m then depends on
// the muscle's own l_CE and dl_CE, so the gamma rows gain l_CE, q and qd entries, and the
// hybrid law adds the open-loop u, which the Jacobian must start from each time. The gamma
// rows of the controlled muscles against central differences, with the bound of
// MatchesDifferenceQuotients.
TEST(StructuredJacobian, MatchesDifferenceQuotientsWithControllers) {
  const Model model = load_model(bundled_model_path());
  Simulation sim(model);
  std::mt19937 rng(4);
  const VecX y0 = perturbed_state(sim, sim.rest_state(VecX::Zero(model.nq), 0.2), rng);
  const StateLayout layout(model);
  const std::vector<int> muscles = {model.muscle_id("EF_r"), model.muscle_id("EE_r")};
  // lambda below l_CE and dlambda at dl_CE: unsaturated commands at y0, whose derivatives
  // include both gains.
  const Environment environment;
  Workspace workspace(model, environment);
  Data plain(model);
  VecX rates(layout.size);
  evaluate_rhs(model, environment, plain, workspace, 0, y0.data(), rates.data());
  std::vector<LambdaParameters> gains(muscles.size());
  for (size_t i = 0; i < muscles.size(); ++i) {
    gains[i].lambda = 0.97 * y0[layout.lce + muscles[i]];
    gains[i].dlambda = rates[layout.lce + muscles[i]];
  }
  ControllerSet& controllers = workspace.controllers;
  controllers.add(model, std::make_shared<LambdaController>(muscles, gains, 0.0, true));
  Data data(model);
  const auto open_loop = [](double, Eigen::VectorXd& u) { u.setConstant(0.3); };
  const RhsFunction rhs = [&](double t, const double* y, double* ydot) {
    open_loop(t, data.muscle_excitation);
    evaluate_rhs(model, environment, data, workspace, t, y, ydot);
  };
  const int n = layout.size;
  VecX f0(n), fp(n), fm(n), y = y0;
  rhs(0, y.data(), f0.data());
  controllers.start(model, 0, data);
  StructuredJacobian structured(model, environment, workspace);
  Eigen::MatrixXd J(n, n);
  structured.evaluate(data, rhs, open_loop, 0, y0.data(), J.data());
  rhs(0, y.data(), f0.data());
  int active = 0;
  for (int m : muscles) active += data.muscle_excitation[m] > 0.3 && data.muscle_excitation[m] < 1;
  EXPECT_EQ(active, 2);  // both controllers add to u, unsaturated
  for (int j = 0; j < n; ++j) {
    const double scale = std::max(std::abs(y0[j]), 1e-2);
    const double hc = std::cbrt(std::numeric_limits<double>::epsilon()) * scale;
    const double hf = structured.difference_step(j, y0[j]);
    y[j] = y0[j] + hc;
    rhs(0, y.data(), fp.data());
    y[j] = y0[j] - hc;
    rhs(0, y.data(), fm.data());
    const VecX central = (fp - fm) / (2 * hc);
    y[j] = y0[j] + hf;
    rhs(0, y.data(), fp.data());
    y[j] = y0[j];
    const VecX forward = (fp - f0) / hf;
    for (int m : muscles) {
      const int row = layout.gamma + m;
      const double bound =
          4 * std::abs(forward[row] - central[row]) + 1e-5 * central.cwiseAbs().maxCoeff() + 1e-12;
      EXPECT_LE(std::abs(J(row, j) - central[row]), bound)
          << state_name(model, row) << " / " << state_name(model, j) << ": structured " << J(row, j)
          << ", central " << central[row];
    }
  }
  // The controllers' own muscle entry is there (not held at zero).
  EXPECT_LT(J(layout.gamma + muscles[0], layout.lce + muscles[0]), -1.0);
}

// Passive braking (scenarios/braking-passive.yaml: prescribed root, planes in the vehicle frame,
// ellipsoids, ten contacts) with the structured Jacobian and Schur solver against CVODE's
// difference quotients and dense LU, both at the scenario's tolerances (rtol 1e-6, atol 1e-8). They
// must agree to the 1e-3 rad target. Against a reference at 1e-9 they were 6.2e-4 and
// 7.7e-5 rad off when this was written (both in the neck, which amplifies rounding-level
// differences: docs/simulation.md), and 6.3e-4 rad apart; 2.7e-4 rad apart over the first
// 0.7 s on the calibrated model.
TEST(StructuredJacobian, BrakingAgreesWithDifferenceQuotients) {
  const LoadedScenario loaded =
      load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/braking-passive.yaml");
  IntegratorSettings old_default = loaded.scenario.integrator;
  old_default.jacobian = JacobianMethod::difference_quotient;
  old_default.linear_solver = LinearSolverKind::dense;
  RunSummary structured_run, old_run;
  const auto structured = scenario_angles(loaded, loaded.scenario.integrator, &structured_run);
  const auto old = scenario_angles(loaded, old_default, &old_run);
  ASSERT_TRUE(structured_run.complete) << structured_run.error;
  ASSERT_EQ(structured.size(), old.size());
  // Compared over the first 0.7 s (140 of 161 rows): after that the unbelted passive trunk,
  // folded past 3 rad at the lumbar joint (no range stop in the seed's spine law, and the
  // calibrated lumbar MTUs' 1-2 cm levers do not stop it), amplifies rounding-level
  // differences to 3.5e-3 rad by 0.8 s (2.7e-4 at 0.7 s).
  const size_t compared = 140;
  ASSERT_GT(structured.size(), compared);
  const double difference =
      test::max_difference(std::vector<VecX>(structured.begin(), structured.begin() + compared),
                           std::vector<VecX>(old.begin(), old.begin() + compared));
  EXPECT_LT(difference, 1e-3);
  EXPECT_LT(structured_run.rhs_evaluations, old_run.rhs_evaluations);
  std::printf("braking: max |q_structured - q_dq| = %.3g rad; rhs %ld vs %ld; %.3g vs %.3g s\n",
              difference, structured_run.rhs_evaluations, old_run.rhs_evaluations,
              structured_run.wall_time, old_run.wall_time);
}

// The Jacobian interval reaches CVODE: with at most 5 steps between Jacobians nearly every
// Newton-matrix setup (at most 20 steps apart) evaluates one; with 1000 only convergence
// failures and large step changes ask for them (49 against 11 when written). The trajectories
// agree to within the tolerance.
TEST(StructuredJacobian, JacobianIntervalIsCvodes) {
  const test::SimulationCase c = test::arm_flexion_case();
  IntegratorSettings often, rarely;
  often.jacobian_interval = 5;
  rarely.jacobian_interval = 1000;
  IntegratorStats often_stats, rarely_stats;
  const auto q_often = test::run_case(c, often, &often_stats);
  const auto q_rarely = test::run_case(c, rarely, &rarely_stats);
  EXPECT_GT(often_stats.jacobian_evaluations, 3 * rarely_stats.jacobian_evaluations);
  // Both within the tolerance-level error of ArmFlexionConvergesToTheReference at 1e-6.
  EXPECT_LT(test::max_difference(q_often, q_rarely), 1e-3);
  std::printf("jacobian_interval 5: %ld Jacobians / %ld steps; 1000: %ld / %ld\n",
              often_stats.jacobian_evaluations, often_stats.steps,
              rarely_stats.jacobian_evaluations, rarely_stats.steps);
}

// Arm flexion (0.12 s) through Simulation with the structured Jacobian and Schur solver against
// CVODE's difference quotients and dense LU at 1e-11, with the bound and the tolerances 1e-7 and
// 1e-9 of Integrator.ArmFlexionImplicitAndExplicitAgree (1e3 x the tolerance; the error must
// also fall with it). The faster setting rtol 1e-5, atol 1e-7, BDF order <= 2 must meet the
// issue's 1e-3 rad.
TEST(StructuredJacobian, ArmFlexionConvergesToTheReference) {
  const test::SimulationCase c = test::arm_flexion_case();
  IntegratorSettings reference_settings;
  reference_settings.rtol = reference_settings.atol = 1e-11;
  reference_settings.jacobian = JacobianMethod::difference_quotient;
  reference_settings.linear_solver = LinearSolverKind::dense;
  const auto reference = test::run_case(c, reference_settings);
  double previous = 1;
  for (double tol : {1e-7, 1e-9}) {
    IntegratorSettings s;
    s.rtol = s.atol = tol;
    IntegratorStats stats;
    const double error = test::max_difference(test::run_case(c, s, &stats), reference);
    EXPECT_LT(error, 1e3 * tol);
    EXPECT_LT(error, previous);
    previous = error;
    // A wrong Newton matrix costs iterations, not accuracy: 1.5 per step when written, 2.3 to
    // 2.7 with the sign of gamma J flipped.
    const auto per_step = [](const IntegratorStats& st) {
      return static_cast<double>(st.nonlinear_iterations) / static_cast<double>(st.steps);
    };
    EXPECT_LT(per_step(stats), 2.0);
    std::printf(
        "structured + Schur at %g: max |q - q_ref| = %.3g rad, %.2f Newton iterations "
        "per step\n",
        tol, error, per_step(stats));
    // The structured Jacobian with the dense LU: the integrator forms I - gamma J itself.
    IntegratorSettings dense = s;
    dense.linear_solver = LinearSolverKind::dense;
    IntegratorStats dense_stats;
    const double dense_error =
        test::max_difference(test::run_case(c, dense, &dense_stats), reference);
    EXPECT_LT(dense_error, 1e3 * tol);
    EXPECT_GT(dense_stats.jacobian_evaluations, 0);
    const double iterations_per_step = per_step(dense_stats);
    EXPECT_LT(iterations_per_step, 2.0);
    std::printf(
        "structured + dense LU at %g: max |q - q_ref| = %.3g rad, %.2f Newton "
        "iterations per step\n",
        tol, dense_error, iterations_per_step);
  }
  IntegratorSettings fast;
  fast.rtol = 1e-5;
  fast.atol = 1e-7;
  fast.max_order = 2;
  const double error = test::max_difference(test::run_case(c, fast), reference);
  EXPECT_LT(error, 1e-3);
  std::printf("rtol 1e-5, atol 1e-7, order <= 2: max |q - q_ref| = %.3g rad\n", error);
}

// atol_per_state: equal entries behave exactly as the scalar atol; a wrong length is an error.
TEST(Integrator, PerStateToleranceMatchesScalar) {
  const auto rhs = [](double, const double* y, double* ydot) {
    ydot[0] = -y[0];
    ydot[1] = -50 * y[1];
  };
  for (IntegratorKind kind : {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk}) {
    IntegratorSettings scalar;
    scalar.kind = kind;
    scalar.rtol = scalar.atol = 1e-7;
    IntegratorSettings vector = scalar;
    vector.atol_per_state = {1e-7, 1e-7};
    Integrator a(2, rhs, scalar), b(2, rhs, vector);
    a.reset(0, Eigen::Vector2d(1, 1));
    b.reset(0, Eigen::Vector2d(1, 1));
    Eigen::VectorXd ya(2), yb(2);
    a.advance_to(1, ya);
    b.advance_to(1, yb);
    EXPECT_EQ(ya, yb);
    EXPECT_EQ(a.stats().steps, b.stats().steps);
    vector.atol_per_state = {1e-7};
    Integrator wrong(2, rhs, vector);
    EXPECT_THROW(wrong.reset(0, Eigen::Vector2d(1, 1)), IntegrationError);
  }
}

// Exploration for docs/simulation.md: the maximum joint-angle error of candidate settings on
// a scenario (ALLMIN_EXPLORE_SCENARIO, default braking-passive) against rtol = atol = 1e-9, with
// counts and wall time. It prints and asserts nothing, so it is disabled; run it with
// --gtest_also_run_disabled_tests --gtest_filter='*Explore*'.
TEST(StructuredJacobian, DISABLED_ExploreSettings) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const char* name = std::getenv("ALLMIN_EXPLORE_SCENARIO");
  const LoadedScenario loaded = load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/" +
                                              (name ? name : "braking-passive") + ".yaml");
  IntegratorSettings tight;
  tight.rtol = tight.atol = 1e-9;
  RunSummary summary;
  // The reference is slow (~65 s for braking): cached in /tmp between explorations.
  // Keyed by the scenario text, so that an edited scenario is not compared with a stale one.
  std::ifstream file(std::string(ALLMIN_SCENARIO_DIR) + "/" + (name ? name : "braking-passive") +
                     ".yaml");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string cache =
      "/tmp/allmin_reference_" + std::to_string(std::hash<std::string>{}(text));
  std::vector<VecX> reference;
  if (FILE* f = std::fopen(cache.c_str(), "rb")) {
    int rows = 0, cols = 0;
    if (std::fread(&rows, sizeof rows, 1, f) == 1 && std::fread(&cols, sizeof cols, 1, f) == 1) {
      for (int r = 0; r < rows; ++r) {
        VecX q(cols);
        if (std::fread(q.data(), sizeof(double), cols, f) != static_cast<size_t>(cols)) break;
        reference.push_back(q);
      }
    }
    std::fclose(f);
  }
  if (reference.empty()) {
    reference = scenario_angles(loaded, tight, &summary);
    std::printf("reference: %ld steps %ld rhs %.3g s\n", summary.steps, summary.rhs_evaluations,
                summary.wall_time);
    if (FILE* f = std::fopen(cache.c_str(), "wb")) {
      const int rows = static_cast<int>(reference.size());
      const int cols = static_cast<int>(reference[0].size());
      std::fwrite(&rows, sizeof rows, 1, f);
      std::fwrite(&cols, sizeof cols, 1, f);
      for (const VecX& q : reference) std::fwrite(q.data(), sizeof(double), cols, f);
      std::fclose(f);
    }
  }
  struct Candidate {
    const char* label;
    double rtol, atol;
    int order;
    JacobianMethod jacobian;
    LinearSolverKind solver;
    double atol_qd = 0;  // absolute tolerance of the velocities, if not 0 [rad/s]
  };
  const JacobianMethod dq = JacobianMethod::difference_quotient, st = JacobianMethod::structured;
  const LinearSolverKind dense = LinearSolverKind::dense, schur = LinearSolverKind::schur;
  const Candidate candidates[] = {
      {"DQ / dense 1e-6 / 1e-8 (old default)", 1e-6, 1e-8, 0, dq, dense},
      {"structured / Schur 1e-6 / 1e-8 (default)", 1e-6, 1e-8, 0, st, schur},
      {"structured / Schur 1e-6 / 1e-8 order <= 2", 1e-6, 1e-8, 2, st, schur},
      {"structured / Schur 1e-5 / 1e-7", 1e-5, 1e-7, 0, st, schur},
      {"structured / Schur 1e-5 / 1e-7 order <= 2", 1e-5, 1e-7, 2, st, schur},
      {"structured / Schur 1e-4 / 1e-6 order <= 2", 1e-4, 1e-6, 2, st, schur},
      {"1e-5 / 1e-7, qd 1e-5, order <= 2", 1e-5, 1e-7, 2, st, schur, 1e-5},
      {"1e-5 / 1e-7, qd 1e-4, order <= 2", 1e-5, 1e-7, 2, st, schur, 1e-4},
      {"1e-5 / 1e-7, qd 1e-3, order <= 2", 1e-5, 1e-7, 2, st, schur, 1e-3},
      {"1e-4 / 1e-6, qd 1e-3, order <= 2", 1e-4, 1e-6, 2, st, schur, 1e-3},
      {"1e-5 / 1e-6, qd 1e-3, order <= 2", 1e-5, 1e-6, 2, st, schur, 1e-3},
  };
  for (const Candidate& c : candidates) {
    IntegratorSettings s;
    s.rtol = c.rtol;
    s.atol = c.atol;
    s.max_order = c.order;
    s.jacobian = c.jacobian;
    s.linear_solver = c.solver;
    s.max_steps = 200000;
    if (c.atol_qd > 0) {
      const StateLayout layout(loaded.model, loaded.scenario.contacts.nstate());
      s.atol_per_state.assign(layout.size, c.atol);
      for (int i = 0; i < loaded.model.nv; ++i) s.atol_per_state[layout.qd + i] = c.atol_qd;
    }
    const auto run = scenario_angles(loaded, s, &summary);
    const double e = run.size() == reference.size() ? test::max_difference(run, reference) : -1;
    // Where the largest error is: joint and output row.
    Eigen::Index worst_joint = 0;
    size_t worst_row = 0;
    double worst = -1;
    for (size_t k = 0; k < std::min(run.size(), reference.size()); ++k) {
      Eigen::Index i = 0;
      const double v = (run[k] - reference[k]).cwiseAbs().maxCoeff(&i);
      if (v > worst) worst = v, worst_joint = i, worst_row = k;
    }
    const int joint_dof = loaded.model.root_nv() + static_cast<int>(worst_joint);
    std::printf("%s: error %.3g rad (%s, row %zu), %ld steps, %ld rhs, %.3g ms%s\n", c.label, e,
                loaded.model.dof_names[joint_dof].c_str(), worst_row, summary.steps,
                summary.rhs_evaluations, 1e3 * summary.wall_time,
                summary.complete ? "" : " INCOMPLETE");
  }
}

// Profiling aid (issue 8), not a check: which states limit the step size of a scenario. After
// every accepted step, the state with the largest weighted local error (the error test's
// RMS norm is over these) is counted; the table lists the states that were the limiter most
// often, with the step sizes at those steps. Run with
//   ALLMIN_EXPLORE_SCENARIO=braking build/tests/simulation/simulation_tests
//     --gtest_also_run_disabled_tests --gtest_filter='*ExploreStepLimiters*'
TEST(StructuredJacobian, DISABLED_ExploreStepLimiters) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const char* name = std::getenv("ALLMIN_EXPLORE_SCENARIO");
  const LoadedScenario loaded =
      load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/" + (name ? name : "braking") + ".yaml");
  struct Limiter {
    long steps = 0;
    double step_sum = 0;
  };
  std::map<std::string, Limiter> limiters;
  double last_t = 0;
  long steps = 0;
  IntegratorStats stats;
  const RunSummary summary =
      run_scenario(loaded.model, loaded.scenario, "", nullptr, nullptr, [&](Simulation& sim) {
        sim.set_step_observer([&, s = &sim](double t, const double*) {
          stats = s->stats();
          const VecX e = s->integrator().weighted_local_errors();
          if (e.size() == 0) return;
          Eigen::Index worst = 0;
          e.cwiseAbs().maxCoeff(&worst);
          Limiter& l = limiters[state_name(loaded.model, static_cast<int>(worst))];
          ++l.steps;
          l.step_sum += t - last_t;
          last_t = t;
          ++steps;
        });
      });
  std::vector<std::pair<std::string, Limiter>> sorted(limiters.begin(), limiters.end());
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.second.steps > b.second.steps; });
  std::printf(
      "%ld steps, %ld rhs, %.3g s wall; %ld Jacobians, %ld Newton-matrix setups, %ld "
      "Newton iterations, %ld convergence failures, %ld error-test failures\n",
      summary.steps, summary.rhs_evaluations, summary.wall_time, stats.jacobian_evaluations,
      stats.linear_setups, stats.nonlinear_iterations, stats.nonlinear_failures,
      stats.error_test_failures);
  for (size_t i = 0; i < sorted.size() && i < 25; ++i) {
    std::printf("%-36s %6ld steps (%5.1f %%), mean step %.3g ms\n", sorted[i].first.c_str(),
                sorted[i].second.steps,
                100.0 * static_cast<double>(sorted[i].second.steps) /
                    static_cast<double>(std::max(1L, steps)),
                1e3 * sorted[i].second.step_sum /
                    static_cast<double>(std::max(1L, sorted[i].second.steps)));
  }
}

}  // namespace
}  // namespace allmin
