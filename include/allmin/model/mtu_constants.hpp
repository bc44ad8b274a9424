// The derived constants of one Haeufle et al. (2014) muscle-tendon unit (muscles/mtu.hpp
// derives them and evaluates the MTU), kept in the immutable Model so that no MTU evaluation
// recomputes them. A model type: it lives in model/ so that Model needs nothing from muscles/.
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
  explicit PowerLaw(double nu) : nu_(nu) {
    const double twice = 2 * nu;
    if (nu >= 0 && nu <= 8 && twice == std::floor(twice)) {
      whole_ = static_cast<int>(std::floor(nu));
      half_ = twice != 2 * whole_;
    } else {
      general_ = true;
    }
  }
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

// The constants of one MTU that depend only on its parameters, derived once (mtu_constants() in
// muscles/mtu.hpp), one list for the scalar struct and the structure-of-arrays store:
//   F_max, l_CEopt; inv_F_max, inv_l_CEopt (the hot path multiplies instead of dividing);
//   force-length, per branch: inv_width_asc/des = 1 / (dW l_CEopt), exponents pow_asc/des;
//   PEE: F_PEE = K_PEE (l_CE - l_PEE0)^nu_PEE beyond l_PEE0;
//   SEE: slack below l_SEE0, nonlinear (K_SEEnl, pow_SEE) up to l_SEEnll, linear (K_SEEl)
//   beyond, dF_SEE0 in N; Hill hyperbolae A_rel0, B_rel0, S_e, F_e; serial damping d_SEmax, R_SE.
// clang-format off
#define ALLMIN_MTU_CONSTANTS(X) \
  X(F_max) \
  X(l_CEopt) \
  X(inv_F_max) \
  X(inv_l_CEopt) \
  X(inv_width_asc) \
  X(inv_width_des) \
  X(l_PEE0) \
  X(K_PEE) \
  X(l_SEE0) \
  X(l_SEEnll) \
  X(K_SEEnl) \
  X(K_SEEl) \
  X(dF_SEE0) \
  X(A_rel0) \
  X(B_rel0) \
  X(S_e) \
  X(F_e) \
  X(d_SEmax) \
  X(R_SE)
// clang-format on
#define ALLMIN_MTU_POWER_LAWS(X) X(pow_asc) X(pow_des) X(pow_PEE) X(pow_SEE)

// The constants of one MTU with T = double, or of several MTUs, one per lane, with T a lane type
// (muscles/mtu_batch.cpp); the equations (muscles/mtu_equations.hpp) take either.
template <class T>
struct MtuConstantsOf {
#define ALLMIN_X(name) T name{};
  ALLMIN_MTU_CONSTANTS(ALLMIN_X)
#undef ALLMIN_X
  PowerLaw pow_asc, pow_des, pow_PEE, pow_SEE;
};
using MtuConstants = MtuConstantsOf<double>;

// The constants of all MTUs, one array per constant (structure of arrays: Model::
// muscle_constants), so that a stage loads four MTUs' constants per instruction. `uniform` says
// that every MTU has the same four exponents (the standard parameter set does): only then does
// the four-lane stage (muscles/mtu_batch.hpp) run, else the stage stays scalar.
struct MtuConstantArrays {
  bool uniform = false;
#define ALLMIN_X(name) std::vector<double> name;
  ALLMIN_MTU_CONSTANTS(ALLMIN_X)
#undef ALLMIN_X
#define ALLMIN_X(name) std::vector<PowerLaw> name;
  ALLMIN_MTU_POWER_LAWS(ALLMIN_X)
#undef ALLMIN_X

  int size() const {
    return static_cast<int>(F_max.size());
  }
  // The constants of MTU m, gathered (a copy).
  MtuConstants operator[](int m) const {
    MtuConstants c;
#define ALLMIN_X(name) c.name = name[m];
    ALLMIN_MTU_CONSTANTS(ALLMIN_X)
    ALLMIN_MTU_POWER_LAWS(ALLMIN_X)
#undef ALLMIN_X
    return c;
  }
  void push_back(const MtuConstants& c) {
    uniform = F_max.empty() || (uniform && c.pow_asc == pow_asc[0] && c.pow_des == pow_des[0] &&
                                c.pow_PEE == pow_PEE[0] && c.pow_SEE == pow_SEE[0]);
#define ALLMIN_X(name) name.push_back(c.name);
    ALLMIN_MTU_CONSTANTS(ALLMIN_X)
    ALLMIN_MTU_POWER_LAWS(ALLMIN_X)
#undef ALLMIN_X
  }
};

}  // namespace allmin
