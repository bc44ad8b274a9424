// The Haeufle et al. (2014) MTU against the paper's equations (J Biomech 47:1531),
// transcribed here independently (long double, the textbook quadratic formula) and against the
// force balance itself.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "allmin/model_file/load_model.hpp"
#include "allmin/muscles/mtu.hpp"

namespace allmin {
namespace {

// The standard parameter set (2017) with the elbow flexor of seed Table 4.
MuscleParameters elbow_flexor() {
  MuscleParameters p;
  p.F_max = 1420;
  p.l_CEopt = 0.1885;
  p.dW_asc = 1.0;
  p.l_SEE0 = 0.1845;
  p.dW_des = 0.45;
  p.nu_des = 1.5;
  p.nu_asc = 3.0;
  p.A_rel0 = 0.2;
  p.B_rel0 = 2.0;
  p.S_e = 2;
  p.F_e = 1.5;
  p.L_PEE0 = 0.95;
  p.nu_PEE = 2.5;
  p.F_PEE = 2.0;
  p.dU_SEEnll = 0.0425;
  p.dU_SEEl = 0.017;
  p.dF_SEE0 = 0.4;
  p.D_SE = 0.3;
  p.R_SE = 0.01;
  return p;
}

// ---- Independent transcription of the reference sheet, long double ---------------------
using LD = long double;

struct Reference {
  LD F_MTU, dl_CE;
  bool no_real_root;
};

LD ref_isom(const MuscleParameters& p, LD l) {
  const LD rel = l / p.l_CEopt - 1;
  const LD w = l >= p.l_CEopt ? p.dW_des : p.dW_asc;
  const LD nu = l >= p.l_CEopt ? p.nu_des : p.nu_asc;
  return std::exp(-std::pow(std::fabs(rel / w), nu));
}
LD ref_pee(const MuscleParameters& p, LD l) {
  const LD l0 = p.L_PEE0 * p.l_CEopt;
  const LD K =
      p.F_PEE * p.F_max / std::pow(LD(p.l_CEopt) * (p.dW_des + 1 - p.L_PEE0), LD(p.nu_PEE));
  return l >= l0 ? K * std::pow(l - l0, LD(p.nu_PEE)) : 0;
}
LD ref_see(const MuscleParameters& p, LD l_SEE) {
  const LD nll = (1 + p.dU_SEEnll) * LD(p.l_SEE0);
  const LD nu = LD(p.dU_SEEnll) / p.dU_SEEl;
  const LD dF = p.dF_SEE0 * p.F_max;
  const LD Knl = dF / std::pow(LD(p.dU_SEEnll) * p.l_SEE0, nu);
  const LD Kl = dF / (LD(p.dU_SEEl) * p.l_SEE0);
  if (l_SEE <= p.l_SEE0) return 0;
  if (l_SEE < nll) return Knl * std::pow(l_SEE - p.l_SEE0, nu);
  return dF + Kl * (l_SEE - nll);
}

Reference reference_mtu(const MuscleParameters& p, LD l_CE, LD l_MTU, LD dl_MTU, LD a) {
  const LD Fisom = ref_isom(p, l_CE), Fpee = ref_pee(p, l_CE);
  const LD Fsee = ref_see(p, std::fabs(l_MTU - l_CE));
  const LD LA = l_CE < p.l_CEopt ? 1 : Fisom;
  LD A = LA * p.A_rel0 * (1 + 3 * a) / 4;
  LD B = p.B_rel0 * (3 + 4 * a) / 7;
  const LD d = p.D_SE * p.F_max * p.A_rel0 / (p.l_CEopt * p.B_rel0);
  const LD R = p.R_SE, Fmax = p.F_max, lopt = p.l_CEopt;
  const auto solve = [&](LD Ar, LD Br, int sign, LD& x) {
    const LD D0 = lopt * Br * d * (R + (1 - R) * (a * Fisom + Fpee / Fmax));
    const LD C2 = d * (R - (Ar - Fpee / Fmax) * (1 - R));
    const LD C1 = -C2 * dl_MTU - D0 - Fsee + Fpee - Fmax * Ar;
    const LD C0 = D0 * dl_MTU + lopt * Br * (Fsee - Fpee - Fmax * a * Fisom);
    const LD disc = C1 * C1 - 4 * C2 * C0;
    if (disc < 0) return false;
    x = (-C1 + sign * std::sqrt(disc)) / (2 * C2);
    return true;
  };
  LD x = 0;
  bool no_root = !solve(A, B, -1, x);
  if (no_root) x = 0;
  if (x > 0) {
    B = a * Fisom * (1 - p.F_e) / (a * Fisom + A) * B / p.S_e;
    A = -p.F_e * a * Fisom;
    if (!solve(A, B, +1, x)) no_root = true, x = 0;
  }
  const LD Fce = Fmax * ((a * Fisom + A) / (1 - x / (lopt * B)) - A);
  const LD Fsde = d * ((1 - R) * (Fce + Fpee) / Fmax + R) * (dl_MTU - x);
  return {Fsee + Fsde, x, no_root};
}

// The tendon length at which the SEE carries `force` (bisection on the SEE law).
double tendon_length_for_force(const MtuConstants& c, double force) {
  double lo = c.l_SEE0, hi = 2 * c.l_SEE0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (see_force(c, mid) > force ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double balance_residual(const MtuForces& f, double F_max) {
  return (f.F_CE + f.F_PEE - f.F_SEE - f.F_SDE) / F_max;
}

struct RandomState {
  double l_CE, l_MTU, dl_MTU, a;
};

RandomState random_state(std::mt19937& rng, const MuscleParameters& p) {
  std::uniform_real_distribution<double> rel(0.5, 1.5), stretch(-0.01, 0.09), u01(0, 1),
      speed(-1.5, 1.5);
  RandomState s;
  s.l_CE = rel(rng) * p.l_CEopt;
  s.l_MTU = s.l_CE + (1 + stretch(rng)) * p.l_SEE0;
  s.dl_MTU = speed(rng);
  s.a = u01(rng);
  return s;
}

TEST(Mtu, ElementIdentities) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  EXPECT_DOUBLE_EQ(isometric_force(c, p.l_CEopt), 1.0);
  EXPECT_NEAR(pee_force(c, (1 + p.dW_des) * p.l_CEopt) / (p.F_PEE * p.F_max), 1.0, 1e-12);
  EXPECT_EQ(pee_force(c, p.L_PEE0 * p.l_CEopt), 0.0);
  const double l_nll = (1 + p.dU_SEEnll) * p.l_SEE0;
  EXPECT_NEAR(see_force(c, l_nll) / (p.dF_SEE0 * p.F_max), 1.0, 1e-12);
  EXPECT_EQ(see_force(c, p.l_SEE0), 0.0);
  // Continuous slope at l_SEEnll: one-sided differences of both branches. Their truncation
  // error is h F''/2 with F'' ~ K_nl nu (nu-1) (dU l_SEE0)^(nu-2) ~ 4e7 N/m^2, so h = 1e-9 m
  // gives 0.02 N/m against a slope of ~2e5 N/m: 1e-6 relative.
  const double h = 1e-9;
  const double left = (see_force(c, l_nll) - see_force(c, l_nll - h)) / h;
  const double right = (see_force(c, l_nll + h) - see_force(c, l_nll)) / h;
  EXPECT_NEAR(left / right, 1.0, 1e-5);
  // The force-length branches meet at F_isom = 1 with zero slope on both sides.
  EXPECT_NEAR(isometric_force(c, p.l_CEopt * (1 - 1e-6)), 1.0, 1e-12);
  EXPECT_NEAR(isometric_force(c, p.l_CEopt * (1 + 1e-6)), 1.0, 1e-8);
  // Ascending / descending widths: F_isom = exp(-1) one width away on either side.
  EXPECT_NEAR(isometric_force(c, p.l_CEopt * (1 - p.dW_asc)), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(isometric_force(c, p.l_CEopt * (1 + p.dW_des)), std::exp(-1.0), 1e-15);
}

TEST(Mtu, PowerLawMatchesPow) {
  for (double nu : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 2.7, 8.5}) {
    const PowerLaw power(nu);
    for (double x : {0.0, 1e-8, 0.3, 1.0, 7.5}) {
      EXPECT_NEAR(power(x), std::pow(x, nu), 4e-16 * std::max(1.0, std::pow(x, nu))) << nu;
    }
  }
}

// At >= 1000 random states (concentric and eccentric, slack to stretched tendons): the force
// balance holds, and dl_CE and F_MTU agree with the long-double textbook transcription.
// The transcription's own error (the textbook quadratic formula) is ~1e-16 / (relative size
// of the cancelling terms); states where |C2| is tiny are covered separately below.
TEST(Mtu, MatchesReferenceTranscriptionAndBalances) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  std::mt19937 rng(7);
  int eccentric = 0, concentric = 0;
  for (int i = 0; i < 2000; ++i) {
    const RandomState s = random_state(rng, p);
    const MtuForces f = evaluate_mtu(c, s.l_CE, s.l_MTU, s.dl_MTU, s.a);
    const Reference r = reference_mtu(p, s.l_CE, s.l_MTU, s.dl_MTU, s.a);
    ASSERT_EQ(f.branch == MtuBranch::no_real_root, r.no_real_root) << i;
    if (f.branch == MtuBranch::eccentric) ++eccentric;
    if (f.branch == MtuBranch::concentric) ++concentric;
    const double scale_v = p.l_CEopt * p.B_rel0;  // velocity scale (1/s times length)
    EXPECT_NEAR(f.dl_CE, double(r.dl_CE), 1e-9 * std::max(scale_v, std::fabs(double(r.dl_CE))))
        << i;
    EXPECT_NEAR(f.F_MTU, double(r.F_MTU), 1e-9 * p.F_max) << i;
    if (f.branch != MtuBranch::no_real_root) {
      EXPECT_LE(std::fabs(balance_residual(f, p.F_max)), 1e-9) << i;
    }
    EXPECT_NEAR(f.F_MTU, f.F_SEE + f.F_SDE, 1e-12 * p.F_max);
  }
  EXPECT_GT(eccentric, 200);
  EXPECT_GT(concentric, 200);
}

// Across the switch from the concentric to the eccentric hyperbola (dl_CE = 0), dl_CE and
// F_MTU are continuous: both hyperbolae give F_CE = a F_isom F_max there.
TEST(Mtu, ContinuousAcrossConcentricEccentricSwitch) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  for (double a : {0.05, 0.5, 1.0}) {
    for (double rel : {0.8, 1.0, 1.2}) {
      // The tendon carries the isometric CE + PEE force: dl_CE = 0 at dl_MTU = 0, and the
      // sign of dl_CE follows that of dl_MTU.
      const double l_CE = rel * p.l_CEopt;
      const double l_MTU =
          l_CE +
          tendon_length_for_force(c, a * p.F_max * isometric_force(c, l_CE) + pee_force(c, l_CE));
      // Bisect for the MTU velocity at which dl_CE changes sign.
      double lo = -2, hi = 2;
      ASSERT_LT(evaluate_mtu(c, l_CE, l_MTU, lo, a).dl_CE, 0);
      ASSERT_GT(evaluate_mtu(c, l_CE, l_MTU, hi, a).dl_CE, 0);
      for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
        const double mid = 0.5 * (lo + hi);
        (evaluate_mtu(c, l_CE, l_MTU, mid, a).dl_CE > 0 ? hi : lo) = mid;
      }
      const MtuForces below = evaluate_mtu(c, l_CE, l_MTU, lo, a);
      const MtuForces above = evaluate_mtu(c, l_CE, l_MTU, hi, a);
      EXPECT_EQ(below.branch, MtuBranch::concentric);
      EXPECT_EQ(above.branch, MtuBranch::eccentric);
      EXPECT_NEAR(below.dl_CE, above.dl_CE, 1e-9);
      EXPECT_NEAR(below.F_MTU / p.F_max, above.F_MTU / p.F_max, 1e-9);
    }
  }
}

// C2 -> 0 in the concentric branch (A_rel - F_PEE/F_max = R_SE/(1 - R_SE)): the textbook
// (-C1 - sqrt)/(2 C2) loses every digit there, our form does not. Continuity through C2 = 0 and
// the balance are checked; the PEE is stretched to reach this state.
TEST(Mtu, SafeWhenC2VanishesInConcentricBranch) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  const double a = 1.0;  // A_rel = F_isom A_rel0 (1 + 3a)/4 on the descending branch
  // Find l_CE where C2 = d (R - (A_rel - P)(1 - R)) = 0 by bisection.
  const auto C2 = [&](double l) {
    const double A = isometric_force(c, l) * p.A_rel0 * (1 + 3 * a) / 4;
    return p.R_SE - (A - pee_force(c, l) / p.F_max) * (1 - p.R_SE);
  };
  double lo = c.l_PEE0, hi = 1.6 * p.l_CEopt;
  ASSERT_LT(C2(lo), 0);
  ASSERT_GT(C2(hi), 0);
  for (int k = 0; k < 200; ++k) ((C2(0.5 * (lo + hi)) > 0) ? hi : lo) = 0.5 * (lo + hi);
  const double l0 = 0.5 * (lo + hi);
  double previous = NAN;
  for (int k = -4; k <= 4; ++k) {
    const double l_CE = l0 * (1 + k * 1e-12);
    const double l_MTU = l_CE + 1.02 * p.l_SEE0;
    const MtuForces f = evaluate_mtu(c, l_CE, l_MTU, -0.3, a);
    ASSERT_TRUE(std::isfinite(f.dl_CE));
    EXPECT_EQ(f.branch, MtuBranch::concentric);
    EXPECT_LE(std::fabs(balance_residual(f, p.F_max)), 1e-9);
    if (!std::isnan(previous)) {
      EXPECT_NEAR(f.dl_CE, previous, 1e-9);
    }
    previous = f.dl_CE;
  }
}

// a F_isom -> 0 in the eccentric branch: the eccentric B_rel and A_rel vanish, the textbook
// F_CE = (a F_isom + A_rel)/(1 - dl_CE/(l_CEopt B_rel)) is 0/0. F_CE must tend to 0, the
// balance hold, and the limit agree with a -> 0.
TEST(Mtu, SafeWhenActiveForceVanishesInEccentricBranch) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  const double l_CE = 1.1 * p.l_CEopt, l_MTU = l_CE + 1.03 * p.l_SEE0, dl_MTU = 1.0;
  const MtuForces zero = evaluate_mtu(c, l_CE, l_MTU, dl_MTU, 0.0);
  ASSERT_EQ(zero.branch, MtuBranch::eccentric);
  EXPECT_EQ(zero.F_CE, 0.0);
  EXPECT_LE(std::fabs(balance_residual(zero, p.F_max)), 1e-12);
  // Without active force the balance is F_PEE = F_SEE + F_SDE: dl_CE in closed form.
  const double P = zero.F_PEE / p.F_max;
  const double expected =
      dl_MTU - (zero.F_PEE - zero.F_SEE) / (c.d_SEmax * ((1 - p.R_SE) * P + p.R_SE));
  EXPECT_NEAR(zero.dl_CE, expected, 1e-12);
  for (double a : {1e-6, 1e-9, 1e-12}) {
    const MtuForces f = evaluate_mtu(c, l_CE, l_MTU, dl_MTU, a);
    EXPECT_EQ(f.branch, MtuBranch::eccentric);
    // |d dl_CE / da| <= F_max / (R_SE d_SEmax) ~ 630 m/s (the active force over the smallest
    // damping coefficient), so the limit is approached within 1e3 a.
    EXPECT_NEAR(f.dl_CE, zero.dl_CE, 1e3 * a) << a;
    EXPECT_LE(std::fabs(balance_residual(f, p.F_max)), 1e-9) << a;
  }
  // F_isom underflowing to exactly 0 on the descending branch (exp(-(39/0.45)^1.5)), a > 0.
  const double very_long = 40 * p.l_CEopt;
  ASSERT_EQ(isometric_force(c, very_long), 0.0);
  const MtuForces f = evaluate_mtu(c, very_long, very_long + 1.03 * p.l_SEE0, dl_MTU, 0.7);
  EXPECT_TRUE(std::isfinite(f.F_MTU) && std::isfinite(f.dl_CE));
  EXPECT_LE(std::fabs(balance_residual(f, p.F_max)), 1e-9);
}

// Very short CE (far down the ascending branch), slack tendon and CE longer than the MTU:
// finite outputs that satisfy the balance (or the published no-root rule).
TEST(Mtu, DefinedAtExtremeLengths) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  for (double l_CE : {1e-9, 1e-6, 1e-3, 0.02}) {
    for (double l_MTU : {l_CE + 0.5 * p.l_SEE0, l_CE + 1.05 * p.l_SEE0}) {
      for (double dl : {-1.0, 0.0, 1.0}) {
        const MtuForces f = evaluate_mtu(c, l_CE, l_MTU, dl, 0.8);
        ASSERT_TRUE(std::isfinite(f.F_MTU) && std::isfinite(f.dl_CE)) << l_CE;
        if (f.branch != MtuBranch::no_real_root) {
          EXPECT_LE(std::fabs(balance_residual(f, p.F_max)), 1e-9);
        }
      }
    }
  }
  // Slack tendon, MTU at rest: only the damper can hold the CE, so the CE shortens (dl_CE < 0)
  // at the speed where F_CE + F_PEE equals the damper force.
  const MtuForces slack = evaluate_mtu(c, p.l_CEopt, p.l_CEopt + 0.9 * p.l_SEE0, 0.0, 0.5);
  EXPECT_EQ(slack.F_SEE, 0.0);
  EXPECT_LT(slack.dl_CE, 0.0);
  EXPECT_LE(std::fabs(balance_residual(slack, p.F_max)), 1e-9);
}

// Isometric at equilibrium: dl_MTU = 0 and F_CE + F_PEE = F_SEE with dl_CE = 0 gives back
// dl_CE = 0 and F_MTU = F_SEE.
TEST(Mtu, IsometricEquilibriumIsAFixedPoint) {
  const MuscleParameters p = elbow_flexor();
  const MtuConstants c = mtu_constants(p);
  const double a = 0.4, l_CE = p.l_CEopt;
  const double target = a * p.F_max + pee_force(c, l_CE);
  const double l_MTU = l_CE + tendon_length_for_force(c, target);
  const MtuForces f = evaluate_mtu(c, l_CE, l_MTU, 0.0, a);
  // dl_CE = C0 / q with C0 ~ lB (F_SEE - F_PEE - F_max a) ~ rounding of ~1e-13 N.
  EXPECT_NEAR(f.dl_CE, 0.0, 1e-12);
  EXPECT_NEAR(f.F_MTU / target, 1.0, 1e-9);
}

}  // namespace
}  // namespace allmin
