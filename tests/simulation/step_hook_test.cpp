// Integrator::set_step_hook: every accepted step is shown once, in order, and stepping one
// step at a time (ONE_STEP mode) gives the same results as the NORMAL mode.
#include <gtest/gtest.h>

#include <cmath>

#include "allmin/simulation/integrator.hpp"

namespace allmin {
namespace {

void oscillator(double, const double* y, double* ydot) {
  ydot[0] = y[1];
  ydot[1] = -100 * y[0] - 0.2 * y[1];
}

TEST(StepHook, SameResultsAsNormalModeAndEveryStepOnce) {
  for (const IntegratorKind kind :
       {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk, IntegratorKind::fixed_step}) {
    IntegratorSettings s;
    s.kind = kind;
    s.fixed_step = 1e-3;
    Integrator plain(2, oscillator, s), hooked(2, oscillator, s);
    long calls = 0;
    double last = -1, worst_derivative = 0;
    hooked.set_step_hook([&](double t, const double* y, const double* dydt) {
      EXPECT_GT(t, last);
      last = t;
      ++calls;
      double f[2];
      oscillator(t, y, f);  // the hook's derivative is f(t, y) to within the solver's accuracy
      worst_derivative = std::max(worst_derivative, std::abs(dydt[1] - f[1]));
    });
    plain.reset(0, Eigen::Vector2d(1, 0));
    hooked.reset(0, Eigen::Vector2d(1, 0));
    Eigen::VectorXd a(2), b(2);
    for (int k = 1; k <= 50; ++k) {
      plain.advance_to(0.02 * k, a);
      hooked.advance_to(0.02 * k, b);
      // The same steps and the same interpolation: equal up to rounding.
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-14) << to_string(kind) << " " << 0.02 * k;
    }
    EXPECT_EQ(calls, hooked.stats().steps) << to_string(kind);
    EXPECT_GE(last, 1.0);
    // f'' ~ 100 |y|: the derivative of the interpolant at the step matches f to well below it.
    EXPECT_LE(worst_derivative, 1e-3) << to_string(kind);
  }
}

}  // namespace
}  // namespace allmin
