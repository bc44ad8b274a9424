// Activation dynamics (seed eqs. 3-4) against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "allmin/muscles/activation.hpp"

namespace allmin {
namespace {

ActivationParameters kistemaker(RhoModel model = RhoModel::rockenfeller_guenther_2018) {
  return {model, 11.3, 0.005, 3, 1.37e-4, 5.27e4, 2.9};
}

TEST(Activation, SteadyStateIsTheClosedForm) {
  const ActivationParameters p = kistemaker();
  const double l_opt = 0.2;
  for (double u : {0.0, 0.01, 0.2, 0.5, 1.0}) {
    EXPECT_EQ(calcium_rate(p, u, u), 0.0);  // gamma = u is the fixed point of eq. 3
    for (double rel : {0.5, 1.0, 1.3}) {
      const double w = std::pow(u * 1.37e-4 * 5.27e4 * rel, 3);
      EXPECT_NEAR(activity(p, u, rel * l_opt, l_opt), (0.005 + w) / (1 + w), 1e-15);
    }
  }
  EXPECT_NEAR(activity(p, 0.0, l_opt, l_opt), 0.005, 1e-18);  // basal activity a0
  // Far above saturation a -> 1 as 1 - (1 - a0)/(1 + w).
  const double w = std::pow(1.37e-4 * 5.27e4 * 100, 3);
  EXPECT_NEAR(activity(p, 1.0, 100 * l_opt, l_opt), 1 - 0.995 / (1 + w), 1e-15);
}

TEST(Activation, HatzeRhoHasItsLengthDependence) {
  const ActivationParameters p = kistemaker(RhoModel::hatze_1977);
  const double l_opt = 0.2, gc_rho0 = 1.37e-4 * 5.27e4;
  // (k - 1)/(k - rel) rel: equal to the Rockenfeller-Guenther form at l_opt.
  EXPECT_NEAR(calcium_sensitivity(p, l_opt, l_opt), gc_rho0, 1e-12);
  EXPECT_NEAR(calcium_sensitivity(p, 0.5 * l_opt, l_opt), gc_rho0 * 1.9 / 2.4 * 0.5, 1e-12);
  EXPECT_TRUE(std::isinf(calcium_sensitivity(p, 2.95 * l_opt, l_opt)));
  EXPECT_EQ(activity(p, 0.3, 3.0 * l_opt, l_opt), 1.0);
  EXPECT_EQ(activity(p, 0.0, 3.0 * l_opt, l_opt), 0.005);
}

// The step response of eq. 3 is gamma(t) = u (1 - exp(-M_H t)): a classical RK4 of the rate
// function at dt = 1e-4 s (error ~ (M_H dt)^4 / 120 per unit time ~ 1e-12) reproduces it,
// including the time constant 1/M_H (gamma = (1 - 1/e) u there).
TEST(Activation, StepResponseTimeConstant) {
  const ActivationParameters p = kistemaker();
  const double u = 0.8, dt = 1e-4;
  double gamma = 0, t = 0;
  const double tau = 1 / p.M_H;
  const auto f = [&](double g) { return calcium_rate(p, u, g); };
  while (t + dt <= tau + 1e-15) {
    const double k1 = f(gamma), k2 = f(gamma + 0.5 * dt * k1), k3 = f(gamma + 0.5 * dt * k2),
                 k4 = f(gamma + dt * k3);
    gamma += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
  }
  EXPECT_NEAR(gamma, u * (1 - std::exp(-p.M_H * t)), 1e-10);
  EXPECT_NEAR(u * (1 - std::exp(-1.0)), gamma, 0.8 * p.M_H * std::fabs(t - tau) + 1e-10);
}

TEST(Activation, StimulationIsClampedSoGammaStaysInRange) {
  const ActivationParameters p = kistemaker();
  EXPECT_EQ(calcium_rate(p, 1.7, 1.0), 0.0);
  EXPECT_EQ(calcium_rate(p, -0.3, 0.0), 0.0);
}

TEST(Activation, InverseRoundTrips) {
  for (RhoModel model : {RhoModel::rockenfeller_guenther_2018, RhoModel::hatze_1977}) {
    const ActivationParameters p = kistemaker(model);
    for (double a : {0.01, 0.1, 0.5, 0.9}) {
      const double gamma = calcium_for_activity(p, a, 0.25, 0.2);
      EXPECT_NEAR(activity(p, gamma, 0.25, 0.2), a, 1e-12);
    }
    EXPECT_EQ(calcium_for_activity(p, 0.005, 0.2, 0.2), 0.0);
  }
}

}  // namespace
}  // namespace allmin
