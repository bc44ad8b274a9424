#include "muscles/mtu.hpp"

#include <cmath>

namespace allmin {

MtuConstants mtu_constants(const MuscleParameters& p) {
  MtuConstants c;
  c.F_max = p.F_max;
  c.inv_F_max = 1 / p.F_max;
  c.inv_l_CEopt = 1 / p.l_CEopt;
  c.l_CEopt = p.l_CEopt;
  c.inv_width_asc = 1 / (p.dW_asc * p.l_CEopt);
  c.inv_width_des = 1 / (p.dW_des * p.l_CEopt);
  c.pow_asc = PowerLaw(p.nu_asc);
  c.pow_des = PowerLaw(p.nu_des);
  c.l_PEE0 = p.L_PEE0 * p.l_CEopt;
  c.pow_PEE = PowerLaw(p.nu_PEE);
  c.K_PEE = p.F_PEE * p.F_max / std::pow(p.l_CEopt * (p.dW_des + 1 - p.L_PEE0), p.nu_PEE);
  c.l_SEE0 = p.l_SEE0;
  c.l_SEEnll = (1 + p.dU_SEEnll) * p.l_SEE0;
  c.dF_SEE0 = p.dF_SEE0 * p.F_max;
  const double nu_SEE = p.dU_SEEnll / p.dU_SEEl;
  c.pow_SEE = PowerLaw(nu_SEE);
  c.K_SEEnl = c.dF_SEE0 / std::pow(p.dU_SEEnll * p.l_SEE0, nu_SEE);
  c.K_SEEl = c.dF_SEE0 / (p.dU_SEEl * p.l_SEE0);
  c.A_rel0 = p.A_rel0;
  c.B_rel0 = p.B_rel0;
  c.S_e = p.S_e;
  c.F_e = p.F_e;
  c.d_SEmax = p.D_SE * p.F_max * p.A_rel0 / (p.l_CEopt * p.B_rel0);
  c.R_SE = p.R_SE;
  return c;
}

namespace {

struct Hyperbola {
  double A_rel, B_rel;
};

// The force balance as C2 x^2 + C1 x + C0 = 0 in x = dl_CE (reference sheet section 1), and
// the published choice of root: the smaller one ("-" sign) for the concentric hyperbola, the
// larger one ("+") for the eccentric. Both are taken in the cancellation-free form
// q = -(C1 + sign(C1) sqrt(disc)) / 2, roots q / C2 and C0 / q: the root that stays finite as
// C2 -> 0 (the linear solution -C0/C1) is then never computed as a difference of near-equal
// numbers. Returns false where the discriminant is negative.
[[gnu::always_inline]] inline bool solve_balance(const MtuConstants& c, const Hyperbola& h,
                                                 double aF, double F_PEE, double F_SEE,
                                                 double dl_MTU, bool larger_root, double& x) {
  const double lB = c.l_CEopt * h.B_rel;
  const double P = F_PEE * c.inv_F_max;
  const double R = c.R_SE;
  const double D0 = lB * c.d_SEmax * (R + (1 - R) * (aF + P));
  const double C2 = c.d_SEmax * (R - (h.A_rel - P) * (1 - R));
  const double C1 = -C2 * dl_MTU - D0 - F_SEE + F_PEE - c.F_max * h.A_rel;
  const double C0 = D0 * dl_MTU + lB * (F_SEE - F_PEE - c.F_max * aF);
  const double disc = C1 * C1 - 4 * C2 * C0;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  const double q = C1 >= 0 ? -0.5 * (C1 + s) : 0.5 * (s - C1);
  // With C1 >= 0, q/C2 is the "-" root; with C1 < 0 it is the "+" root.
  const bool want_q_over_C2 = (C1 >= 0) != larger_root;
  if (want_q_over_C2 && C2 != 0) {
    x = q / C2;
  } else {
    // C0/q; for C2 = 0 the equation is linear and this is its only root.
    x = q != 0 ? C0 / q : 0.0;
  }
  return true;
}

}  // namespace

MtuForces evaluate_mtu(const MtuConstants& c, double l_CE, double l_MTU, double dl_MTU, double a) {
  return evaluate_mtu_given_isometric(c, isometric_force(c, l_CE), l_CE, l_MTU, dl_MTU, a);
}

MtuForces evaluate_mtu_given_isometric(const MtuConstants& c, double F_isom, double l_CE,
                                       double l_MTU, double dl_MTU, double a) {
  MtuForces out;
  out.F_isom = F_isom;
  out.F_PEE = pee_force(c, l_CE);
  out.F_SEE = see_force(c, std::abs(l_MTU - l_CE));
  const double aF = a * out.F_isom;
  const bool descending = l_CE >= c.l_CEopt;
  // Concentric Hill parameters (L_A = 1 on the ascending branch, F_isom on the descending).
  const double A_act = c.A_rel0 * (0.25 + 0.75 * a);
  Hyperbola h{descending ? out.F_isom * A_act : A_act, c.B_rel0 * (3 + 4 * a) * (1.0 / 7)};

  double x = 0;
  if (!solve_balance(c, h, aF, out.F_PEE, out.F_SEE, dl_MTU, false, x)) {
    out.branch = MtuBranch::no_real_root;
    x = 0;  // as the published code
  } else if (x > 0) {
    // Eccentric hyperbola. a F_isom / (a F_isom + A_rel) is written with F_isom cancelled on
    // the descending branch, so that it stays defined when F_isom underflows to 0.
    const double active_share = descending ? a / (a + A_act) : aF / (aF + A_act);
    h.B_rel = active_share * (1 - c.F_e) * h.B_rel / c.S_e;
    h.A_rel = -c.F_e * aF;
    out.branch = MtuBranch::eccentric;
    if (!solve_balance(c, h, aF, out.F_PEE, out.F_SEE, dl_MTU, true, x)) {
      out.branch = MtuBranch::no_real_root;
      x = 0;
    }
  }
  out.dl_CE = x;
  // F_CE in the form (a F_isom + A_rel) lB / (lB - x) - A_rel, which stays finite when
  // lB -> 0 (a F_isom -> 0 in the eccentric branch).
  const double lB = c.l_CEopt * h.B_rel;
  out.F_CE = x == 0 ? c.F_max * aF : c.F_max * ((aF + h.A_rel) * lB / (lB - x) - h.A_rel);
  out.F_SDE =
      c.d_SEmax * ((1 - c.R_SE) * (out.F_CE + out.F_PEE) * c.inv_F_max + c.R_SE) * (dl_MTU - x);
  out.F_MTU = out.F_SEE + out.F_SDE;
  return out;
}

}  // namespace allmin
