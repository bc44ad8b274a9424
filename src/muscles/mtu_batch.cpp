#include "muscles/mtu_batch.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace allmin {
namespace {

// Four doubles in one register (GCC/Clang vector extensions: arithmetic, comparisons and the
// lane-wise ?: compile to AVX instructions with -march=x86-64-v3, to SSE2 pairs without).
// A comparison gives a Mask, -1 (all bits) in the lanes where it holds, 0 elsewhere.
using Lanes = double __attribute__((vector_size(8 * kMtuLanes)));
using Mask = long long __attribute__((vector_size(8 * kMtuLanes)));

Lanes broadcast(double x) {
  return Lanes{} + x;
}
Lanes load(const double* x) {
  Lanes v;
  std::memcpy(&v, x, sizeof v);
  return v;
}
Lanes load(const std::vector<double>& x, int first) {
  return load(x.data() + first);
}
void store(const Lanes& v, double* x) {
  std::memcpy(x, &v, sizeof v);
}
Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
  return m ? a : b;
}
// std::max(x, 0.0): x unless x < 0 (a NaN stays NaN).
Lanes max0(const Lanes& x) {
  return x < 0 ? broadcast(0.0) : x;
}
Lanes abs(const Lanes& x) {
  Lanes y;
  for (int i = 0; i < kMtuLanes; ++i) y[i] = std::fabs(x[i]);
  return y;
}
Lanes sqrt(const Lanes& x) {
#if defined(__AVX__)
  static_assert(kMtuLanes == 4);
  return _mm256_sqrt_pd(x);
#else
  Lanes y;
  for (int i = 0; i < kMtuLanes; ++i) y[i] = std::sqrt(x[i]);
  return y;
#endif
}
// PowerLaw::operator() lane by lane, the same operations in the same order.
Lanes power(const PowerLaw& law, const Lanes& x) {
  Lanes y;
  if (law.general()) {
    for (int i = 0; i < kMtuLanes; ++i) y[i] = std::pow(x[i], law.exponent());
    return y;
  }
  y = law.half() ? sqrt(x) : broadcast(1.0);
  for (int i = 0; i < law.whole(); ++i) y *= x;
  return y;
}

// The scalar solve_balance (mtu.cpp) on four lanes; `ok` false where the discriminant is
// negative (x is then meaningless there).
struct Balance {
  Lanes x;
  Mask ok;
};

Balance solve_balance(const MtuConstantArrays& c, int first, const Lanes& A_rel, const Lanes& B_rel,
                      const Lanes& aF, const Lanes& F_PEE, const Lanes& F_SEE, const Lanes& dl_MTU,
                      bool larger_root) {
  const Lanes l_CEopt = load(c.l_CEopt, first), d_SEmax = load(c.d_SEmax, first);
  const Lanes R = load(c.R_SE, first), F_max = load(c.F_max, first);
  const Lanes lB = l_CEopt * B_rel;
  const Lanes P = F_PEE * load(c.inv_F_max, first);
  const Lanes D0 = lB * d_SEmax * (R + (1 - R) * (aF + P));
  const Lanes C2 = d_SEmax * (R - (A_rel - P) * (1 - R));
  const Lanes C1 = -C2 * dl_MTU - D0 - F_SEE + F_PEE - F_max * A_rel;
  const Lanes C0 = D0 * dl_MTU + lB * (F_SEE - F_PEE - F_max * aF);
  const Lanes disc = C1 * C1 - 4 * C2 * C0;
  const Lanes s = sqrt(disc);  // NaN where disc < 0: those lanes are not ok
  const Mask C1_nonnegative = C1 >= 0;
  const Lanes q = select(C1_nonnegative, -0.5 * (C1 + s), 0.5 * (s - C1));
  // q / C2 is the "-" root where C1 >= 0, the "+" root elsewhere.
  const Mask want_q_over_C2 = larger_root ? ~C1_nonnegative : C1_nonnegative;
  const Lanes linear = select(q != 0, C0 / q, broadcast(0.0));
  return {select(want_q_over_C2 & (C2 != 0), q / C2, linear), ~(disc < 0)};
}

}  // namespace

void isometric_exponents_four(const MtuConstantArrays& c, int first, const double* l_CE,
                              double* exponent) {
  const Lanes stretch = load(l_CE) - load(c.l_CEopt, first);
  // Each power law also runs on the other branch's (negative) argument: NaN, not selected.
  const Lanes descending = -power(c.pow_des[first], stretch * load(c.inv_width_des, first));
  const Lanes ascending = -power(c.pow_asc[first], -stretch * load(c.inv_width_asc, first));
  store(select(stretch >= 0, descending, ascending), exponent);
}

void activities_four(const ActivationParameters& p, const MtuConstantArrays& c, int first,
                     const double* gamma_in, const double* l_CE, double* a) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Lanes relative = max0(load(l_CE) * load(c.inv_l_CEopt, first));
  Lanes rho = p.gamma_c * p.rho0 * relative;
  if (p.rho_model != RhoModel::rockenfeller_guenther_2018) {
    rho = select(relative >= p.k, broadcast(inf), rho * (p.k - 1) / (p.k - relative));
  }
  const Lanes gamma = load(gamma_in);
  const Lanes g = max0(gamma) * rho;
  Lanes w;
  if (p.nu == 3) {
    w = g * g * g;
  } else if (p.nu == 2) {
    w = g * g;
  } else {
    for (int i = 0; i < kMtuLanes; ++i) w[i] = std::pow(g[i], p.nu);
  }
  const Lanes saturated = select(gamma > 0, broadcast(1.0), broadcast(p.a0));
  store(select(rho == inf, saturated, (p.a0 + w) / (1 + w)), a);
}

void evaluate_four_mtus(const MtuConstantArrays& c, int first, const double* F_isom_in,
                        const double* l_CE_in, const double* l_MTU, const double* dl_MTU_in,
                        const double* a_in, MtuForces* out) {
  const Lanes F_isom = load(F_isom_in), l_CE = load(l_CE_in), dl_MTU = load(dl_MTU_in);
  const Lanes a = load(a_in);
  const Lanes F_max = load(c.F_max, first), l_CEopt = load(c.l_CEopt, first);

  // The element laws (mtu.hpp); the power laws' arguments clamped at 0 where not selected.
  const Lanes l_PEE0 = load(c.l_PEE0, first);
  const Lanes F_PEE =
      select(l_CE > l_PEE0, load(c.K_PEE, first) * power(c.pow_PEE[first], max0(l_CE - l_PEE0)),
             broadcast(0.0));
  const Lanes l_SEE = abs(load(l_MTU) - l_CE);
  const Lanes l_SEE0 = load(c.l_SEE0, first), l_SEEnll = load(c.l_SEEnll, first);
  const Lanes nonlinear = load(c.K_SEEnl, first) * power(c.pow_SEE[first], max0(l_SEE - l_SEE0));
  const Lanes linear = load(c.dF_SEE0, first) + load(c.K_SEEl, first) * (l_SEE - l_SEEnll);
  const Lanes F_SEE =
      select(l_SEE <= l_SEE0, broadcast(0.0), select(l_SEE < l_SEEnll, nonlinear, linear));

  // evaluate_mtu_given_isometric (mtu.cpp), both hyperbolae on every lane.
  const Lanes aF = a * F_isom;
  const Mask descending = l_CE >= l_CEopt;
  const Lanes A_act = load(c.A_rel0, first) * (0.25 + 0.75 * a);
  const Lanes A_con = select(descending, F_isom * A_act, A_act);
  const Lanes B_con = load(c.B_rel0, first) * (3 + 4 * a) * (1.0 / 7);
  const Balance concentric = solve_balance(c, first, A_con, B_con, aF, F_PEE, F_SEE, dl_MTU, false);
  const Mask eccentric = concentric.ok & (concentric.x > 0);

  const Lanes active_share = select(descending, a / (a + A_act), aF / (aF + A_act));
  const Lanes F_e = load(c.F_e, first);
  const Lanes B_ecc = active_share * (1 - F_e) * B_con / load(c.S_e, first);
  const Lanes A_ecc = -F_e * aF;
  const Balance second = solve_balance(c, first, A_ecc, B_ecc, aF, F_PEE, F_SEE, dl_MTU, true);

  const Mask no_root = ~concentric.ok | (eccentric & ~second.ok);
  const Lanes x = select(no_root, broadcast(0.0), select(eccentric, second.x, concentric.x));
  const Lanes A_rel = select(eccentric, A_ecc, A_con), B_rel = select(eccentric, B_ecc, B_con);
  const Lanes lB = l_CEopt * B_rel;
  const Lanes F_CE = select(x == 0, F_max * aF, F_max * ((aF + A_rel) * lB / (lB - x) - A_rel));
  const Lanes R = load(c.R_SE, first);
  const Lanes F_SDE = load(c.d_SEmax, first) *
                      ((1 - R) * (F_CE + F_PEE) * load(c.inv_F_max, first) + R) * (dl_MTU - x);
  const Lanes F_MTU = F_SEE + F_SDE;

  for (int i = 0; i < kMtuLanes; ++i) {
    MtuForces& f = out[i];
    f.F_MTU = F_MTU[i];
    f.dl_CE = x[i];
    f.F_SEE = F_SEE[i];
    f.F_PEE = F_PEE[i];
    f.F_CE = F_CE[i];
    f.F_SDE = F_SDE[i];
    f.F_isom = F_isom[i];
    f.branch = no_root[i]     ? MtuBranch::no_real_root
               : eccentric[i] ? MtuBranch::eccentric
                              : MtuBranch::concentric;
  }
}

}  // namespace allmin
