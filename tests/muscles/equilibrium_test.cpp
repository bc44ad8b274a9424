// Static equilibrium of an MTU: the returned CE length balances the forces at rest and is the
// longest such length; the slack and no-equilibrium cases are reported.
#include <gtest/gtest.h>

#include "allmin/model_file/load_model.hpp"
#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/equilibrium.hpp"

namespace allmin {
namespace {

double residual(const MtuConstants& c, double l_MTU, double a, double l) {
  return c.F_max * a * isometric_force(c, l) + pee_force(c, l) - see_force(c, l_MTU - l);
}

TEST(Equilibrium, BalancesEveryBundledMuscleAtRest) {
  const Model model = load_model(bundled_model_path());
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MtuConstants& c = model.muscle_constants[m];
    for (double stretch : {1.0, 1.05, 1.2}) {
      const double l_MTU = stretch * (c.l_CEopt + c.l_SEE0);
      for (double a : {0.005, 0.1, 0.5, 1.0}) {
        const Equilibrium e = equilibrium_lce(c, l_MTU, a);
        ASSERT_EQ(e.status, EquilibriumStatus::ok) << model.muscle_names[m];
        // TOMS 748 to 52 bits in l_CE; the residual's slope is at most ~ the SEE stiffness
        // K_SEEl = 0.4 F_max / (0.017 l_SEE0), so |r| <= K_SEEl * 2 eps l_CE ~ 1e-11 F_max.
        EXPECT_LE(std::fabs(residual(c, l_MTU, a, e.l_CE)), 1e-9 * c.F_max);
        // At rest with this l_CE the full MTU model gives dl_CE = 0.
        const MtuForces f = evaluate_mtu(c, e.l_CE, l_MTU, 0.0, a);
        EXPECT_NEAR(f.dl_CE, 0.0, 1e-9) << model.muscle_names[m];
        // Longest equilibrium: no sign change of r on a fine grid above it.
        const double longest = l_MTU - c.l_SEE0;
        for (int k = 1; k <= 200; ++k) {
          const double l = e.l_CE + (longest - e.l_CE) * k / 200.0;
          EXPECT_GE(residual(c, l_MTU, a, l), -1e-9 * c.F_max);
        }
      }
    }
  }
}

// A passive muscle (a = 0) whose PEE is slack rests with its tendon just taut,
// l_CE = l_MTU - l_SEE0, even where l_MTU - (l_MTU - l_SEE0) rounds above l_SEE0.
TEST(Equilibrium, PassiveMuscleWithSlackPeeRestsWithTheTendonJustTaut) {
  const Model model = load_model(bundled_model_path());
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MtuConstants& c = model.muscle_constants[m];
    for (int k = 0; k < 50; ++k) {
      const double l_MTU = c.l_SEE0 + (0.5 + 0.0087 * k) * c.l_CEopt;  // l_CE < l_PEE0
      const Equilibrium e = equilibrium_lce(c, l_MTU, 0.0);
      ASSERT_EQ(e.status, EquilibriumStatus::ok) << model.muscle_names[m] << " " << k;
      EXPECT_EQ(e.l_CE, l_MTU - c.l_SEE0);
    }
  }
}

TEST(Equilibrium, WithActivityFromCalcium) {
  const Model model = load_model(bundled_model_path());
  const MtuConstants& c = model.muscle_constants[0];
  const double l_MTU = c.l_CEopt + c.l_SEE0;
  const Equilibrium e = equilibrium_lce_for_calcium(c, model.activation, l_MTU, 0.3);
  ASSERT_EQ(e.status, EquilibriumStatus::ok);
  const double a = activity(model.activation, 0.3, e.l_CE, c.l_CEopt);
  EXPECT_LE(std::fabs(residual(c, l_MTU, a, e.l_CE)), 1e-9 * c.F_max);
}

TEST(Equilibrium, ReportsSlackTendonAndMissingEquilibrium) {
  const Model model = load_model(bundled_model_path());
  const MtuConstants& c = model.muscle_constants[0];
  const Equilibrium slack = equilibrium_lce(c, 0.9 * c.l_SEE0, 0.5);
  EXPECT_EQ(slack.status, EquilibriumStatus::tendon_slack);
  EXPECT_EQ(slack.l_CE, kShortestRelativeCeLength * c.l_CEopt);
  // Tendon barely longer than its slack length: even the shortest CE out-pulls it.
  const Equilibrium none = equilibrium_lce(c, c.l_SEE0 + 0.01 * c.l_CEopt, 1.0);
  EXPECT_EQ(none.status, EquilibriumStatus::no_equilibrium);
  EXPECT_EQ(to_string(none.status), "no_equilibrium");
}

}  // namespace
}  // namespace allmin
