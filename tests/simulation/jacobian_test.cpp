// The structured Jacobian and the block Schur solver: the Jacobian against central difference
// quotients of the whole right-hand side, the block structure the solver relies on, the solver
// against a dense LU, and whole runs against a reference at a very tight tolerance.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "model/load_model.hpp"
#include "simulation/block_schur_solver.hpp"
#include "simulation/jacobian.hpp"
#include "simulation/simulation.hpp"
#include "simulation_cases.hpp"

namespace allmin {
namespace {

// A matrix with the solver's structure (entries between different blocks zero) equals the
// dense LU's solution to rounding: relative residual and deviation of order eps cond(A).
TEST(BlockSchurSolver, MatchesDenseLu) {
  const int n = 12;
  const std::vector<std::vector<int>> blocks = {{3, 9}, {4, 5, 11}, {7}, {10, 8}};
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

struct JacobianCase {
  Model model;
  ContactModel contacts;
  VecX y;
};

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
    JacobianCase c{load_model(bundled_model_path()), {}, {}};
    Simulation sim(c.model);
    std::mt19937 rng(1);
    c.y = perturbed_state(sim, sim.rest_state(VecX::Zero(c.model.nq), 0.2), rng);
    cases.push_back(std::move(c));
  }
  {
    JacobianCase c{test::seated_occupant_model(), {}, {}};
    const VecX q = test::seated_posture(c.model);
    c.contacts = test::seated_contacts(c.model, q);
    Simulation sim(c.model, {}, {}, c.contacts);
    std::mt19937 rng(2);
    c.y = perturbed_state(sim, sim.rest_state(q, 0.2), rng);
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
    SCOPED_TRACE(c.contacts.pairs.empty() ? "arm model" : "seated occupant");
    RhsOptions options;
    ContactData contact_data(c.contacts);
    if (!c.contacts.pairs.empty())
      options.contacts = &c.contacts, options.contact_data = &contact_data;
    const StateLayout layout = state_layout(c.model, options);
    const int n = layout.size;
    Data data(c.model);
    data.muscle_excitation.setConstant(0.4);
    const RhsFunction rhs = [&](double, const double* y, double* ydot) {
      evaluate_rhs(c.model, data, options, y, ydot);
    };
    StructuredJacobian structured(c.model, options);
    Eigen::MatrixXd J(n, n);
    EXPECT_EQ(structured.evaluate(data, rhs, 0, c.y.data(), J.data()), 1 + c.model.nq + c.model.nv);
    if (!c.contacts.pairs.empty()) {
      // The case must exercise contact forces.
      evaluate_rhs(c.model, data, options, c.y.data(), VecX(n).data());
      int touching = 0;
      for (double f : contact_data.normal_force) touching += f > 0;
      EXPECT_GE(touching, 4);
    }
    VecX f0(n), fp(n), fm(n), y = c.y;
    rhs(0, y.data(), f0.data());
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
      rhs(0, y.data(), fp.data());
      y[j] = c.y[j] - hc;
      rhs(0, y.data(), fm.data());
      const VecX central = (fp - fm) / (2 * hc);
      y[j] = c.y[j] + hf;
      rhs(0, y.data(), fp.data());
      y[j] = c.y[j];
      const VecX forward = (fp - f0) / hf;
      const double column = central.cwiseAbs().maxCoeff();
      const double forward_error = (forward - central).cwiseAbs().maxCoeff();
      const double deviation = (J.col(j) - central).cwiseAbs().maxCoeff();
      const double bound = 4 * forward_error + 1e-5 * column + 1e-12;
      Eigen::Index row = 0;
      (J.col(j) - central).cwiseAbs().maxCoeff(&row);
      EXPECT_LE(deviation, bound) << "column " << state_name(c.model, j) << ", row "
                                  << state_name(c.model, static_cast<int>(row)) << " (structured "
                                  << J(row, j) << ", forward " << forward[row] << ", central "
                                  << central[row] << "), |J| " << column;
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

// Exploration (prints errors and counts of candidate settings; no assertion).
TEST(StructuredJacobian, DISABLED_ExploreSettings) {
  for (const test::SimulationCase& c : {test::arm_flexion_case(), test::seated_occupant_case()}) {
    std::setvbuf(stdout, nullptr, _IONBF, 0);
    IntegratorSettings tight;
    tight.rtol = tight.atol = c.contacts.pairs.empty() ? 1e-11 : 1e-9;
    IntegratorStats stats;
    const auto reference = test::run_case(c, tight, &stats);
    if (!c.contacts.pairs.empty()) {
      tight.rtol = tight.atol = 1e-10;
      std::printf("seated 1e-9 vs 1e-10: %.3g\n",
                  test::max_difference(test::run_case(c, tight), reference));
    }
    std::printf("%s reference: %ld steps %ld rhs\n", c.name, stats.steps, stats.rhs_evaluations);
    for (double rtol : {1e-4, 1e-6}) {
      for (double qd : {1e-5, 1e-3, 1e-1}) {
        for (double q : {1e-8, 1e-5}) {
          IntegratorSettings s;
          s.rtol = rtol;
          s.max_order = 2;
          StateTolerances t;
          t.q = q;
          t.qd = qd;
          t.lce = q / 10;
          t.gamma = q;
          t.anchor = q;
          s.atol_per_state = absolute_tolerances(StateLayout(c.model, c.contacts.nstate()), t);
          const auto run = test::run_case(c, s, &stats);
          const double e = test::max_difference(run, reference);
          Eigen::Index worst = 0;
          double worst_value = 0;
          for (size_t k = 0; k < run.size(); ++k) {
            Eigen::Index i;
            const double v = (run[k] - reference[k]).cwiseAbs().maxCoeff(&i);
            if (v > worst_value) worst_value = v, worst = i;
          }
          std::printf("rtol %g atol q %g qd %g: error %.3g rad (%s), %ld steps, %ld rhs, %ld jac\n",
                      rtol, q, qd, e, c.model.dof_names[c.model.root_nv() + worst].c_str(),
                      stats.steps, stats.rhs_evaluations, stats.jacobian_evaluations);
        }
      }
    }
  }
}

}  // namespace
}  // namespace allmin
