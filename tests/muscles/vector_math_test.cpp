// The batched elementary functions agree with libm's scalar ones to a few ulp (glibc documents
// <= 4 ulp for libmvec), for every remainder length of the 4-wide groups.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "math/vector_math.hpp"

namespace allmin {
namespace {

TEST(VectorMath, SinCosAndExpMatchLibm) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-7, 7), exponent(-745, 5);
  for (int n = 0; n <= 41; ++n) {
    std::vector<double> x(n), s(n), c(n), e(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = angle(rng), e[i] = exponent(rng);
    sin_cos(x.data(), n, s.data(), c.data());
    exp_all(e.data(), n, y.data());
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(s[i], std::sin(x[i]), 4e-16);  // 4 ulp of 1 (|sin| <= 1)
      EXPECT_NEAR(c[i], std::cos(x[i]), 4e-16);
      EXPECT_NEAR(y[i], std::exp(e[i]), 4 * 2.3e-16 * std::exp(e[i]));
    }
  }
}

}  // namespace
}  // namespace allmin
