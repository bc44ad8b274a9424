#include "allmin/muscles/mtu.hpp"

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

MtuForces evaluate_mtu(const MtuConstants& c, double l_CE, double l_MTU, double dl_MTU, double a) {
  return evaluate_mtu_given_isometric(c, isometric_force(c, l_CE), l_CE, l_MTU, dl_MTU, a);
}

MtuForces evaluate_mtu_given_isometric(const MtuConstants& c, double F_isom, double l_CE,
                                       double l_MTU, double dl_MTU, double a) {
  const MtuForcesOf<double> f = mtu_forces_of(c, F_isom, l_CE, l_MTU, dl_MTU, a);
  MtuForces out;
  out.F_MTU = f.F_MTU;
  out.dl_CE = f.dl_CE;
  out.F_SEE = f.F_SEE;
  out.F_PEE = f.F_PEE;
  out.F_CE = f.F_CE;
  out.F_SDE = f.F_SDE;
  out.F_isom = f.F_isom;
  out.branch = f.no_real_root ? MtuBranch::no_real_root
               : f.eccentric  ? MtuBranch::eccentric
                              : MtuBranch::concentric;
  return out;
}

}  // namespace allmin
