// Seed section 3: the muscle-tendon unit of Haeufle, Guenther, Bayer & Schmitt (2014), exactly
// as the paper states it (J Biomech 47:1531): contractile element (CE) with
// parallel elastic element (PEE), in series with an elastic tendon (SEE) and serial damper (SDE).
//
// Inputs l_CE, l_MTU, dl_MTU and the activity a; outputs F_MTU and dl_CE (the CE velocity that
// balances the forces), plus every element force for inspection and plotting.
#pragma once

#include <cmath>

#include "allmin/model/model.hpp"
#include "allmin/model/mtu_constants.hpp"
#include "allmin/model/mtu_forces.hpp"
#include "allmin/muscles/mtu_equations.hpp"

namespace allmin {

// Derives the constants of one MTU (compile_model appends them to Model::muscle_constants).
MtuConstants mtu_constants(const MuscleParameters& p);

// The element laws (inline: the MTU evaluation and the equilibrium search call them per step),
// the scalar instantiations of muscles/mtu_equations.hpp.
// F_isom = exp(isometric_exponent): the exponent alone lets a stage batch the exp calls.
inline double isometric_exponent(const MtuConstants& c, double l_CE) {
  return isometric_exponent_of(c, l_CE);
}

// F_isom, dimensionless.
inline double isometric_force(const MtuConstants& c, double l_CE) {
  return std::exp(isometric_exponent(c, l_CE));
}

// F_PEE [N].
inline double pee_force(const MtuConstants& c, double l_CE) {
  return pee_force_of(c, l_CE);
}

// F_SEE [N] at tendon length l_SEE.
inline double see_force(const MtuConstants& c, double l_SEE) {
  return see_force_of(c, l_SEE);
}

// The full MTU: solves the force balance F_CE + F_PEE = F_SEE + F_SDE for dl_CE in closed form.
MtuForces evaluate_mtu(const MtuConstants& c, double l_CE, double l_MTU, double dl_MTU, double a);

// The same with F_isom = isometric_force(c, l_CE) already evaluated.
MtuForces evaluate_mtu_given_isometric(const MtuConstants& c, double F_isom, double l_CE,
                                       double l_MTU, double dl_MTU, double a);

}  // namespace allmin
