// Seed section 3, eqs. 3-4: activation dynamics after Hatze (1977), simplified by Rockenfeller
// & Guenther (2018). The state gamma is the normalised free calcium concentration; the activity
// a that drives the CE follows from gamma and the CE length.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/model.hpp"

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

inline double calcium_sensitivity_relative(const ActivationParameters& p, double relative) {
  relative = std::max(relative, 0.0);
  const double rho = p.gamma_c * p.rho0 * relative;
  if (p.rho_model == RhoModel::rockenfeller_guenther_2018) return rho;
  if (relative >= p.k) return std::numeric_limits<double>::infinity();
  return rho * (p.k - 1) / (p.k - relative);
}

inline double calcium_sensitivity(const ActivationParameters& p, double l_CE, double l_CEopt) {
  return calcium_sensitivity_relative(p, l_CE / l_CEopt);
}

// Eq. 4 at the relative CE length l_CE / l_CEopt.
inline double activity_relative(const ActivationParameters& p, double gamma, double relative) {
  const double rho = calcium_sensitivity_relative(p, relative);
  if (rho == std::numeric_limits<double>::infinity()) return gamma > 0 ? 1.0 : p.a0;
  const double g = std::max(gamma, 0.0) * rho;
  // nu = 3 (and 2) as products: pow is the single most expensive call here otherwise.
  const double w = p.nu == 3 ? g * g * g : p.nu == 2 ? g * g : std::pow(g, p.nu);
  return (p.a0 + w) / (1 + w);
}

// Eq. 4: a = (a0 + w) / (1 + w), w = (gamma rho)^nu; gamma and l_CE below 0 count as 0.
inline double activity(const ActivationParameters& p, double gamma, double l_CE, double l_CEopt) {
  return activity_relative(p, gamma, l_CE / l_CEopt);
}

// The gamma that gives activity `a` at CE length l_CE (the inverse of eq. 4), for setting an
// initial state from an activity; a is clamped to [a0, 1) and the result to [0, 1].
double calcium_for_activity(const ActivationParameters& p, double a, double l_CE, double l_CEopt);

}  // namespace allmin
