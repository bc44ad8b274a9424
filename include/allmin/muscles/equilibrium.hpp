// Static equilibrium of one MTU (initial states): at rest (dl_MTU = dl_CE = 0, so F_SDE = 0)
// the CE length where F_CE + F_PEE = F_SEE, i.e. the root of
//   r(l_CE) = F_max a F_isom(l_CE) + F_PEE(l_CE) - F_SEE(l_MTU - l_CE).
// r rises from its value at the shortest CE length to r >= 0 at l_CE = l_MTU - l_SEE0 (tendon
// just taut). The search brackets a sign change on a grid and refines it with TOMS 748
// (Boost.Math), which converges whenever the bracket holds.
#pragma once

#include "allmin/model/model.hpp"
#include "allmin/muscles/mtu.hpp"

namespace allmin {

enum class EquilibriumStatus {
  ok,
  // l_MTU <= l_SEE0 (+ the shortest CE length): no CE length tensions the tendon.
  tendon_slack,
  // The CE's force exceeds the tendon's at every CE length (r > 0 throughout): the tendon is
  // too short to hold the active CE, which would shorten to its minimum.
  no_equilibrium,
};

std::string_view to_string(EquilibriumStatus status);

struct Equilibrium {
  double l_CE = 0;  // the equilibrium; for the other statuses the shortest CE length searched
  EquilibriumStatus status = EquilibriumStatus::ok;
};

// The shortest CE length the search considers, as a fraction of l_CEopt.
inline constexpr double kShortestRelativeCeLength = 1e-3;

// Equilibrium at a fixed activity a. Where several exist (r falls and rises again on the
// descending force-length branch), the longest CE length: the one an active CE reaches first
// when it shortens from a slack tendon. Each is stable (r rises through it).
Equilibrium equilibrium_lce(const MtuConstants& c, double l_MTU, double a);

// The forces in that equilibrium: F_MTU = F_SEE and F_PEE, both 0 when the tendon is slack (the
// CE length is then undetermined); without an equilibrium the CE sits at its shortest length and
// the tendon carries what it then holds.
struct StaticMtu {
  Equilibrium equilibrium;
  double F_MTU = 0, F_PEE = 0;  // N
};
StaticMtu static_mtu(const MtuConstants& c, double l_MTU, double a);

// The same with the activity following the CE length through eq. 4 at calcium level gamma
// (the Rockenfeller-Guenther rho depends on l_CE).
Equilibrium equilibrium_lce_for_calcium(const MtuConstants& c, const ActivationParameters& p,
                                        double l_MTU, double gamma);

}  // namespace allmin
