// allmin's mass matrix, bias forces and forward dynamics against Simbody on the bundled model
// and on random trees (mixed joint types, fixed and free roots), at 100 random states each.
// Agreement is required to 1e-9 relative to the largest entry: both sides are exact O(n)
// recursions in double precision, so only rounding (~1e-15 per operation, amplified by the
// condition of M for the accelerations) separates them.
#include <gtest/gtest.h>

#include "allmin/multibody/dynamics.hpp"
#include "random_models.hpp"
#include "simbody_tree.hpp"

namespace allmin {
namespace {

double relative_error(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& oracle) {
  return (ours - oracle).cwiseAbs().maxCoeff() / std::max(1.0, oracle.cwiseAbs().maxCoeff());
}

struct Worst {
  double M = 0, bias = 0, qdd = 0;
};

Worst compare_with_simbody(const Model& model, std::mt19937& rng, int states) {
  test::SimbodyTree oracle(model);
  Data data(model);
  Worst worst;
  Eigen::VectorXd q, qd;
  for (int s = 0; s < states; ++s) {
    test::random_state(model, rng, q, qd);
    const Eigen::VectorXd tau = Eigen::VectorXd::Random(model.nv) * 50;
    oracle.set_state(q, qd);
    worst.M = std::max(worst.M, relative_error(mass_matrix(model, data, q), oracle.mass_matrix()));
    worst.bias =
        std::max(worst.bias, relative_error(bias_forces(model, data, q, qd), oracle.bias_forces()));
    worst.qdd = std::max(worst.qdd, relative_error(forward_dynamics(model, data, q, qd, tau),
                                                   oracle.forward_dynamics(tau)));
  }
  return worst;
}

constexpr double kTolerance = 1e-9;

TEST(SimbodyOracle, BundledModel) {
  const Model model = load_model(bundled_model_path());
  std::mt19937 rng(1);
  const Worst worst = compare_with_simbody(model, rng, 100);
  RecordProperty("max_rel_M", std::to_string(worst.M));
  EXPECT_LT(worst.M, kTolerance);
  EXPECT_LT(worst.bias, kTolerance);
  EXPECT_LT(worst.qdd, kTolerance);
  std::printf("bundled model vs Simbody, max relative deviation: M %.2e, C %.2e, qdd %.2e\n",
              worst.M, worst.bias, worst.qdd);
}

TEST(SimbodyOracle, BundledModelOnAFreeRoot) {
  // The standing/falling configuration: the same bodies with a 6-DoF root.
  std::string text = test::read_text(bundled_model_path());
  const size_t at = text.find("mode: fixed");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "mode: free");
  const Model model = load_model(test::write_temp("allmin_free.yaml", text));
  ASSERT_EQ(model.nv, 26);
  ASSERT_EQ(model.nq, 27);
  std::mt19937 rng(2);
  const Worst worst = compare_with_simbody(model, rng, 100);
  EXPECT_LT(worst.M, kTolerance);
  EXPECT_LT(worst.bias, kTolerance);
  EXPECT_LT(worst.qdd, kTolerance);
}

TEST(SimbodyOracle, RandomTrees) {
  std::mt19937 rng(3);
  Worst worst;
  for (int t = 0; t < 20; ++t) {
    test::RandomTreeOptions options;
    options.bodies = 2 + t % 11;
    options.free_root = t % 2 == 1;
    const std::string file =
        test::write_temp("random_tree.yaml", test::random_tree_yaml(rng, options));
    const Model model = load_model(file);
    SCOPED_TRACE(file + " #" + std::to_string(t));
    const Worst w = compare_with_simbody(model, rng, 100);
    EXPECT_LT(w.M, kTolerance);
    EXPECT_LT(w.bias, kTolerance);
    EXPECT_LT(w.qdd, kTolerance);
    worst.M = std::max(worst.M, w.M);
    worst.bias = std::max(worst.bias, w.bias);
    worst.qdd = std::max(worst.qdd, w.qdd);
  }
  std::printf("random trees vs Simbody, max relative deviation: M %.2e, C %.2e, qdd %.2e\n",
              worst.M, worst.bias, worst.qdd);
}

}  // namespace
}  // namespace allmin
