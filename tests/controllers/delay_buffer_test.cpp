// The delay buffer alone: interpolation error against the cubic Hermite error bounds on a
// smooth signal sampled at irregular steps, holding outside the history, and bounded storage.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "allmin/controllers/delay_buffer.hpp"

namespace allmin {
namespace {

// x(t) = sin(w t) and x(t) = cos(2 w t) + t sampled with x' at random steps in [0.5, 1.5] ms,
// read at random times of the last `window`. Cubic Hermite on a segment of length h has
// |error| <= h^4 / 384 max|x''''| and |error'| <= (sqrt(3) / 216) h^3 max|x''''|
// (Hermite-Birkhoff remainder); the test asserts these bounds with h = 1.5 ms.
TEST(DelayBuffer, HermiteInterpolationWithinTheErrorBoundUnderIrregularSteps) {
  const double w = 2 * std::numbers::pi * 5, window = 0.03, h_max = 1.5e-3;
  const auto x = [&](double t, int k) {
    return k == 0 ? std::sin(w * t) : std::cos(2 * w * t) + t;
  };
  const auto dx = [&](double t, int k) {
    return k == 0 ? w * std::cos(w * t) : -2 * w * std::sin(2 * w * t) + 1;
  };
  const double d4 = std::pow(2 * w, 4);  // max |x''''| over both signals
  const double value_bound = std::pow(h_max, 4) / 384 * d4;
  const double rate_bound = std::sqrt(3.0) / 216 * std::pow(h_max, 3) * d4;

  DelayBuffer buffer(2, window, 4);  // a small capacity: the buffer must grow
  std::mt19937 random(7);
  std::uniform_real_distribution<double> step(0.5e-3, h_max), unit(0, 1);
  double t = 0;
  const auto sample = [&](double s, double* v, double* r) {
    for (int k = 0; k < 2; ++k) v[k] = x(s, k), r[k] = dx(s, k);
  };
  double v[2], r[2];
  sample(t, v, r);
  buffer.restart(t, v, r);
  Eigen::VectorXd value(2), rate(2);
  double worst_value = 0, worst_rate = 0;
  for (int n = 0; n < 2000; ++n) {
    t += step(random);
    sample(t, v, r);
    buffer.append(t, v, r);
    // Storage stays within the window's worth of the shortest steps.
    ASSERT_LE(buffer.size(), window / 0.5e-3 + 3);
    for (int q = 0; q < 5; ++q) {
      const double s = std::max(0.0, t - window * unit(random));
      buffer.read(s, value, rate);
      for (int k = 0; k < 2; ++k) {
        worst_value = std::max(worst_value, std::abs(value[k] - x(s, k)));
        worst_rate = std::max(worst_rate, std::abs(rate[k] - dx(s, k)));
      }
    }
  }
  std::printf("Hermite: value error %.2e (bound %.2e), rate error %.2e (bound %.2e)\n", worst_value,
              value_bound, worst_rate, rate_bound);
  EXPECT_LE(worst_value, value_bound);
  EXPECT_LE(worst_rate, rate_bound);
  // At a sample the stored values come back exactly.
  buffer.read(t, value, rate);
  EXPECT_EQ(value[0], v[0]);
  EXPECT_EQ(rate[1], r[1]);
}

TEST(DelayBuffer, HoldsTheEndValuesOutsideTheHistory) {
  DelayBuffer buffer(1, 1.0);
  const double v0 = 2, r0 = 0.5, v1 = 3, r1 = -1;
  buffer.restart(1.0, &v0, &r0);
  Eigen::VectorXd value(1), rate(1);
  buffer.read(0.2, value, rate);  // before the start: the initial values
  EXPECT_EQ(value[0], v0);
  EXPECT_EQ(rate[0], r0);
  buffer.append(1.5, &v1, &r1);
  buffer.read(2.0, value, rate);  // past the last accepted step: its values
  EXPECT_EQ(value[0], v1);
  EXPECT_EQ(rate[0], r1);
  EXPECT_THROW(buffer.append(1.5, &v1, &r1), std::logic_error);
}

}  // namespace
}  // namespace allmin
