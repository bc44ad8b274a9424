// The Haeufle et al. (2014) MTU equations written once, as templates over the number type T:
// double (one MTU: muscles/mtu.hpp, mtu.cpp) or a four-lane vector (four MTUs per instruction:
// muscles/mtu_batch.cpp), with the few operations that differ between the two from LaneOps<T>
// (muscles/lane_ops.hpp). Every arithmetic operation is written once, in one order, and each
// instantiation keeps the block structure its former separate implementation had (the scalar
// code branches, the lanes never jump and call the force balance out of line), so GCC fuses
// multiplies and adds (FMA, only ever within one block) as before: both compute what the two
// implementations computed, bit for bit.
#pragma once

#include <cmath>

#include "allmin/model/mtu_constants.hpp"
#include "allmin/muscles/lane_ops.hpp"

namespace allmin {

// The force-length exponent: F_isom = exp(isometric_exponent), so that a stage can batch the
// exp calls.
template <class T>
[[gnu::always_inline]] inline T isometric_exponent_of(const MtuConstantsOf<T>& c, T l_CE) {
  using O = LaneOps<T>;
  const T stretch = l_CE - c.l_CEopt;
  return O::if_else(
      stretch >= 0, [&] { return -O::power(c.pow_des, stretch * c.inv_width_des); },
      [&] { return -O::power(c.pow_asc, -stretch * c.inv_width_asc); });
}

// F_PEE [N]. max0 keeps the power's argument >= 0 on lanes where the other side is selected.
template <class T>
[[gnu::always_inline]] inline T pee_force_of(const MtuConstantsOf<T>& c, T l_CE) {
  using O = LaneOps<T>;
  return O::if_else(
      l_CE > c.l_PEE0, [&] { return c.K_PEE * O::power(c.pow_PEE, O::max0(l_CE - c.l_PEE0)); },
      [&] { return O::broadcast(0.0); });
}

// F_SEE [N] at tendon length l_SEE: slack, nonlinear, linear.
template <class T>
[[gnu::always_inline]] inline T see_force_of(const MtuConstantsOf<T>& c, T l_SEE) {
  using O = LaneOps<T>;
  return O::if_else(
      l_SEE <= c.l_SEE0, [&] { return O::broadcast(0.0); },
      [&] {
        return O::if_else(
            l_SEE < c.l_SEEnll,
            [&] { return c.K_SEEnl * O::power(c.pow_SEE, O::max0(l_SEE - c.l_SEE0)); },
            [&] { return c.dF_SEE0 + c.K_SEEl * (l_SEE - c.l_SEEnll); });
      });
}

// One root of the force balance; `ok` false where the discriminant is negative (x is then
// meaningless).
template <class T>
struct MtuBalance {
  T x;
  typename LaneOps<T>::Mask ok;
};

// The force balance as C2 x^2 + C1 x + C0 = 0 in x = dl_CE (reference sheet section 1), and
// the published choice of root: the smaller one ("-" sign) for the concentric hyperbola, the
// larger one ("+") for the eccentric. Both are taken in the cancellation-free form
// q = -(C1 + sign(C1) sqrt(disc)) / 2, roots q / C2 and C0 / q: the root that stays finite as
// C2 -> 0 (the linear solution -C0/C1) is then never computed as a difference of near-equal
// numbers.
template <class T>
[[gnu::always_inline]] inline MtuBalance<T> solve_balance_of(const MtuConstantsOf<T>& c, T A_rel,
                                                             T B_rel, T aF, T F_PEE, T F_SEE,
                                                             T dl_MTU, bool larger_root) {
  using O = LaneOps<T>;
  const T lB = c.l_CEopt * B_rel;
  const T P = F_PEE * c.inv_F_max;
  const T R = c.R_SE;
  const T D0 = lB * c.d_SEmax * (R + (1 - R) * (aF + P));
  const T C2 = c.d_SEmax * (R - (A_rel - P) * (1 - R));
  const T C1 = -C2 * dl_MTU - D0 - F_SEE + F_PEE - c.F_max * A_rel;
  const T C0 = D0 * dl_MTU + lB * (F_SEE - F_PEE - c.F_max * aF);
  const T disc = C1 * C1 - 4 * C2 * C0;
  const auto ok = O::negate(disc < 0);
  if (!O::may_hold(ok)) return {O::broadcast(0.0), ok};
  const T s = O::sqrt(disc);  // NaN on lanes that are not ok
  const auto C1_nonnegative = C1 >= 0;
  const T q = O::if_else(
      C1_nonnegative, [&] { return -0.5 * (C1 + s); }, [&] { return 0.5 * (s - C1); });
  // With C1 >= 0, q/C2 is the "-" root; with C1 < 0 it is the "+" root.
  const auto want_q_over_C2 = larger_root ? O::negate(C1_nonnegative) : C1_nonnegative;
  // C0/q otherwise; for C2 = 0 the equation is linear and this is its only root.
  const T x = O::if_else(
      O::both(want_q_over_C2, C2 != 0), [&] { return q / C2; },
      [&] {
        return O::if_else(
            q != 0, [&] { return C0 / q; }, [&] { return O::broadcast(0.0); });
      });
  return {x, ok};
}

// The force balance as a function of its own (two calls per evaluation), for the lanes: GCC fuses
// multiplies and adds differently when it inlines the two calls into one body, so each
// instantiation keeps the form its separate implementation had (LaneOps<T>::kInlineBalance).
template <class T>
[[gnu::noinline]] MtuBalance<T> solve_balance_outlined(const MtuConstantsOf<T>& c, T A_rel, T B_rel,
                                                       T aF, T F_PEE, T F_SEE, T dl_MTU,
                                                       bool larger_root) {
  return solve_balance_of(c, A_rel, B_rel, aF, F_PEE, F_SEE, dl_MTU, larger_root);
}

// Everything evaluate_mtu returns, on T; the branch as two masks.
template <class T>
struct MtuForcesOf {
  T F_MTU, dl_CE, F_SEE, F_PEE, F_CE, F_SDE, F_isom;
  typename LaneOps<T>::Mask eccentric, no_real_root;
};

// The full MTU with F_isom given: solves F_CE + F_PEE = F_SEE + F_SDE for dl_CE in closed form.
template <class T>
[[gnu::always_inline]] inline MtuForcesOf<T> mtu_forces_of(const MtuConstantsOf<T>& c, T F_isom,
                                                           T l_CE, T l_MTU, T dl_MTU, T a) {
  using O = LaneOps<T>;
  const auto solve = [&](T A_rel, T B_rel, T aF, T F_PEE, T F_SEE, bool larger_root) {
    if constexpr (O::kInlineBalance) {
      return solve_balance_of(c, A_rel, B_rel, aF, F_PEE, F_SEE, dl_MTU, larger_root);
    } else {
      return solve_balance_outlined(c, A_rel, B_rel, aF, F_PEE, F_SEE, dl_MTU, larger_root);
    }
  };
  MtuForcesOf<T> out;
  out.F_isom = F_isom;
  out.F_PEE = pee_force_of(c, l_CE);
  out.F_SEE = see_force_of(c, O::abs(l_MTU - l_CE));
  const T aF = a * F_isom;
  const auto descending = l_CE >= c.l_CEopt;
  // Concentric Hill parameters (L_A = 1 on the ascending branch, F_isom on the descending).
  const T A_act = c.A_rel0 * (0.25 + 0.75 * a);
  T A_rel = O::if_else(
      descending, [&] { return F_isom * A_act; }, [&] { return A_act; });
  T B_rel = c.B_rel0 * (3 + 4 * a) * (1.0 / 7);

  const MtuBalance<T> concentric = solve(A_rel, B_rel, aF, out.F_PEE, out.F_SEE, false);
  T x = concentric.x;
  out.no_real_root = O::negate(concentric.ok);  // x = 0 then, as the published code
  out.eccentric = O::both(concentric.ok, concentric.x > 0);
  if (O::may_hold(out.eccentric)) {
    // Eccentric hyperbola. a F_isom / (a F_isom + A_rel) is written with F_isom cancelled on
    // the descending branch, so that it stays defined when F_isom underflows to 0.
    const T active_share = O::if_else(
        descending, [&] { return a / (a + A_act); }, [&] { return aF / (aF + A_act); });
    const T B_ecc = active_share * (1 - c.F_e) * B_rel / c.S_e;
    const T A_ecc = -c.F_e * aF;
    const MtuBalance<T> second = solve(A_ecc, B_ecc, aF, out.F_PEE, out.F_SEE, true);
    x = O::select(out.eccentric, second.x, x);
    A_rel = O::select(out.eccentric, A_ecc, A_rel);
    B_rel = O::select(out.eccentric, B_ecc, B_rel);
    out.no_real_root = O::either(out.no_real_root, O::both(out.eccentric, O::negate(second.ok)));
  }
  x = O::select(out.no_real_root, O::broadcast(0.0), x);
  out.dl_CE = x;
  // F_CE in the form (a F_isom + A_rel) lB / (lB - x) - A_rel, which stays finite when
  // lB -> 0 (a F_isom -> 0 in the eccentric branch).
  const T lB = c.l_CEopt * B_rel;
  out.F_CE = O::if_else(
      x == 0, [&] { return c.F_max * aF; },
      [&] { return c.F_max * ((aF + A_rel) * lB / (lB - x) - A_rel); });
  out.F_SDE =
      c.d_SEmax * ((1 - c.R_SE) * (out.F_CE + out.F_PEE) * c.inv_F_max + c.R_SE) * (dl_MTU - x);
  out.F_MTU = out.F_SEE + out.F_SDE;
  return out;
}

}  // namespace allmin
