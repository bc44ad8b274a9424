#include "allmin/muscles/equilibrium.hpp"

#include <boost/math/tools/roots.hpp>
#include <cstdint>

#include "allmin/muscles/activation.hpp"

namespace allmin {

std::string_view to_string(EquilibriumStatus status) {
  switch (status) {
    case EquilibriumStatus::ok:
      return "ok";
    case EquilibriumStatus::tendon_slack:
      return "tendon_slack";
    case EquilibriumStatus::no_equilibrium:
      return "no_equilibrium";
  }
  return "?";
}

namespace {

// Grid intervals scanned for the sign change; narrower dips of r can be missed, which the
// force-length curve of the model (width dW >= 0.3 l_CEopt) does not produce.
constexpr int kScanIntervals = 64;

template <class Activity>
Equilibrium solve(const MtuConstants& c, double l_MTU, Activity&& activity_at) {
  const double shortest = kShortestRelativeCeLength * c.l_CEopt;
  const double longest = l_MTU - c.l_SEE0;  // tendon at rest length: F_SEE = 0
  if (longest <= shortest) return {shortest, EquilibriumStatus::tendon_slack};
  const auto residual = [&](double l) {
    return c.F_max * activity_at(l) * isometric_force(c, l) + pee_force(c, l) -
           see_force(c, l_MTU - l);
  };
  // From the longest CE length down: the first interval where r goes from < 0 to >= 0.
  // At the longest length the tendon is at rest by definition: F_SEE = 0 exactly (computing
  // l_MTU - (l_MTU - l_SEE0) can land one rounding step above l_SEE0).
  double hi = longest, r_hi = c.F_max * activity_at(hi) * isometric_force(c, hi) + pee_force(c, hi);
  for (int i = kScanIntervals - 1; i >= 0; --i) {
    const double lo = shortest + (longest - shortest) * i / kScanIntervals;
    const double r_lo = residual(lo);
    if (r_lo < 0 && r_hi >= 0) {
      if (r_hi == 0) return {hi, EquilibriumStatus::ok};
      std::uintmax_t iterations = 200;
      const auto root = boost::math::tools::toms748_solve(
          residual, lo, hi, r_lo, r_hi, boost::math::tools::eps_tolerance<double>(52), iterations);
      return {0.5 * (root.first + root.second), EquilibriumStatus::ok};
    }
    hi = lo;
    r_hi = r_lo;
  }
  return {shortest, EquilibriumStatus::no_equilibrium};
}

}  // namespace

Equilibrium equilibrium_lce(const MtuConstants& c, double l_MTU, double a) {
  return solve(c, l_MTU, [a](double) { return a; });
}

Equilibrium equilibrium_lce_for_calcium(const MtuConstants& c, const ActivationParameters& p,
                                        double l_MTU, double gamma) {
  return solve(c, l_MTU, [&](double l) { return activity(p, gamma, l, c.l_CEopt); });
}

StaticMtu static_mtu(const MtuConstants& c, double l_MTU, double a) {
  StaticMtu out;
  out.equilibrium = equilibrium_lce(c, l_MTU, a);
  if (out.equilibrium.status != EquilibriumStatus::tendon_slack) {
    out.F_MTU = see_force(c, l_MTU - out.equilibrium.l_CE);
    out.F_PEE = pee_force(c, out.equilibrium.l_CE);
  }
  return out;
}

}  // namespace allmin
