// Seed section 3, eqs. 3-4: activation dynamics after Hatze (1977), simplified by Rockenfeller
// & Guenther (2018). The state gamma is the normalised free calcium concentration; the activity
// a that drives the CE follows from gamma and the CE length.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "allmin/model/model.hpp"
#include "allmin/muscles/lane_ops.hpp"

namespace allmin {

// Eq. 3: d gamma/dt = M_H (u - gamma). The stimulation u is clamped to [0, 1], so gamma stays in
// [0, 1] when it starts there (the right-hand side points inward at both ends).
inline double calcium_rate(const ActivationParameters& p, double u, double gamma) {
  return p.M_H * (std::clamp(u, 0.0, 1.0) - gamma);
}

// rho(l_CE): the length dependence of the calcium sensitivity. Rockenfeller & Guenther 2018:
// gamma_c rho0 l_CE/l_CEopt. Hatze 1977: gamma_c rho0 (k - 1)/(k - l_CE/l_CEopt) l_CE/l_CEopt,
// which has a pole at l_CE = k l_CEopt (2.9 l_CEopt, far beyond physiological lengths); there
// and beyond it returns +infinity, so the activity tends to its limit 1 from below.

// Written once for one MTU (T = double) and four in lanes (muscles/mtu_batch.cpp, LaneOps).
template <class T>
[[gnu::always_inline]] inline T calcium_sensitivity_of(const ActivationParameters& p, T relative) {
  using O = LaneOps<T>;
  relative = O::max0(relative);
  const T rho = p.gamma_c * p.rho0 * relative;
  if (p.rho_model == RhoModel::rockenfeller_guenther_2018) return rho;
  return O::if_else(
      relative >= p.k, [&] { return O::broadcast(std::numeric_limits<double>::infinity()); },
      [&] { return rho * (p.k - 1) / (p.k - relative); });
}

inline double calcium_sensitivity_relative(const ActivationParameters& p, double relative) {
  return calcium_sensitivity_of(p, relative);
}

inline double calcium_sensitivity(const ActivationParameters& p, double l_CE, double l_CEopt) {
  return calcium_sensitivity_relative(p, l_CE / l_CEopt);
}

// Eq. 4 at the relative CE length l_CE / l_CEopt.
template <class T>
[[gnu::always_inline]] inline T activity_of(const ActivationParameters& p, T gamma, T relative) {
  using O = LaneOps<T>;
  const T rho = calcium_sensitivity_of(p, relative);
  return O::if_else(
      rho == std::numeric_limits<double>::infinity(),
      [&] {
        return O::if_else(
            gamma > 0, [&] { return O::broadcast(1.0); }, [&] { return O::broadcast(p.a0); });
      },
      [&] {
        const T g = O::max0(gamma) * rho;
        // nu = 3 (and 2) as products: pow is the single most expensive call here otherwise.
        T w;
        if (p.nu == 3) {
          w = g * g * g;
        } else if (p.nu == 2) {
          w = g * g;
        } else {
          w = O::pow(g, p.nu);
        }
        return (p.a0 + w) / (1 + w);
      });
}

inline double activity_relative(const ActivationParameters& p, double gamma, double relative) {
  return activity_of(p, gamma, relative);
}

// Eq. 4: a = (a0 + w) / (1 + w), w = (gamma rho)^nu; gamma and l_CE below 0 count as 0.
inline double activity(const ActivationParameters& p, double gamma, double l_CE, double l_CEopt) {
  return activity_relative(p, gamma, l_CE / l_CEopt);
}

// The gamma that gives activity `a` at CE length l_CE (the inverse of eq. 4), for setting an
// initial state from an activity; a is clamped to [a0, 1) and the result to [0, 1].
double calcium_for_activity(const ActivationParameters& p, double a, double l_CE, double l_CEopt);

}  // namespace allmin
