// The derived constants of one Haeufle et al. (2014) muscle-tendon unit (see mtu.hpp), kept
// in the immutable Model so that no MTU evaluation recomputes them.
#pragma once

#include <cmath>
#include <vector>

namespace allmin {

// x^nu for the exponents of the model, with the integer and half-integer cases (3, 1.5, 2.5:
// the standard parameter set) as multiplications and one sqrt instead of pow (same value to
// rounding, far cheaper than std::pow). x >= 0.
class PowerLaw {
 public:
  PowerLaw() = default;
  explicit PowerLaw(double nu);
  double operator()(double x) const {
    if (general_) return std::pow(x, nu_);
    double y = half_ ? std::sqrt(x) : 1.0;
    for (int i = 0; i < whole_; ++i) y *= x;
    return y;
  }
  // The form of the power, for the batched MTU stage (muscles/mtu_batch.cpp), which repeats
  // the operations above lane by lane.
  int whole() const { return whole_; }
  bool half() const { return half_; }
  bool general() const { return general_; }
  double exponent() const { return nu_; }
  bool operator==(const PowerLaw& o) const { return nu_ == o.nu_; }

 private:
  double nu_ = 1;
  int whole_ = 1;      // integer part, when nu is a whole or half-whole number <= 8
  bool half_ = false;  // nu = whole_ + 1/2
  bool general_ = false;
};

// Everything of one MTU that depends only on its parameters, derived once (compile_model).
struct MtuConstants {
  double F_max = 0, l_CEopt = 0;
  double inv_F_max = 0, inv_l_CEopt = 0;  // the hot path multiplies instead of dividing
  // Force-length (isometric CE), per branch: 1 / (dW l_CEopt) and the exponent nu.
  double inv_width_asc = 0, inv_width_des = 0;
  PowerLaw pow_asc, pow_des;
  // PEE: F_PEE = K_PEE (l_CE - l_PEE0)^nu_PEE beyond l_PEE0.
  double l_PEE0 = 0, K_PEE = 0;
  PowerLaw pow_PEE;
  // SEE: slack below l_SEE0, nonlinear up to l_SEEnll, linear beyond.
  double l_SEE0 = 0, l_SEEnll = 0, K_SEEnl = 0, K_SEEl = 0, dF_SEE0 = 0;  // dF_SEE0 in N
  PowerLaw pow_SEE;
  // Hill hyperbolae and serial damping.
  double A_rel0 = 0, B_rel0 = 0, S_e = 0, F_e = 0;
  double d_SEmax = 0, R_SE = 0;
};

// The constants of all MTUs as one array per constant (structure of arrays), for the stage
// that evaluates four MTUs per instruction (muscles/mtu_batch.hpp). Only built when every MTU
// has the same four exponents (the standard parameter set does); else `uniform` is false and
// the stage stays scalar.
struct MtuConstantArrays {
  bool uniform = false;
  PowerLaw pow_asc, pow_des, pow_PEE, pow_SEE;  // shared by all MTUs
  std::vector<double> F_max, inv_F_max, l_CEopt, inv_l_CEopt, inv_width_asc, inv_width_des;
  std::vector<double> l_PEE0, K_PEE, l_SEE0, l_SEEnll, K_SEEnl, K_SEEl, dF_SEE0;
  std::vector<double> A_rel0, B_rel0, S_e, F_e, d_SEmax, R_SE;
};

}  // namespace allmin
