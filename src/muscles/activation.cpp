#include "muscles/activation.hpp"

#include <limits>

namespace allmin {

double calcium_sensitivity(const ActivationParameters& p, double l_CE, double l_CEopt) {
  const double relative = std::max(l_CE, 0.0) / l_CEopt;
  const double rho = p.gamma_c * p.rho0 * relative;
  if (p.rho_model == RhoModel::rockenfeller_guenther_2018) return rho;
  if (relative >= p.k) return std::numeric_limits<double>::infinity();
  return rho * (p.k - 1) / (p.k - relative);
}

double activity(const ActivationParameters& p, double gamma, double l_CE, double l_CEopt) {
  const double rho = calcium_sensitivity(p, l_CE, l_CEopt);
  if (rho == std::numeric_limits<double>::infinity()) return gamma > 0 ? 1.0 : p.a0;
  const double g = std::max(gamma, 0.0) * rho;
  // nu = 3 (and 2) as products: pow is the single most expensive call here otherwise.
  const double w = p.nu == 3 ? g * g * g : p.nu == 2 ? g * g : std::pow(g, p.nu);
  return (p.a0 + w) / (1 + w);
}

double calcium_for_activity(const ActivationParameters& p, double a, double l_CE, double l_CEopt) {
  const double rho = calcium_sensitivity(p, l_CE, l_CEopt);
  a = std::clamp(a, p.a0, std::nextafter(1.0, 0.0));
  const double w = (a - p.a0) / (1 - a);
  // Where no gamma in [0, 1] gives `a` (rho = 0 at l_CE <= 0, rho = inf beyond Hatze's pole,
  // or a too high for this length), the nearest gamma in [0, 1].
  if (rho == 0 || rho == std::numeric_limits<double>::infinity()) return a > p.a0 ? 1.0 : 0.0;
  return std::min(std::pow(w, 1 / p.nu) / rho, 1.0);
}

}  // namespace allmin
