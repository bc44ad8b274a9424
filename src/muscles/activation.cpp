#include "allmin/muscles/activation.hpp"

#include <limits>

namespace allmin {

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
