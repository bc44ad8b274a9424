// Seed section 3: the muscle-tendon unit of Haeufle, Guenther, Bayer & Schmitt (2014), exactly
// as ../shared/reference/muscle-model.md section 1 states it: contractile element (CE) with
// parallel elastic element (PEE), in series with an elastic tendon (SEE) and serial damper (SDE).
//
// Inputs l_CE, l_MTU, dl_MTU and the activity a; outputs F_MTU and dl_CE (the CE velocity that
// balances the forces), plus every element force for inspection and plotting.
#pragma once

#include "model/model.hpp"
#include "muscles/mtu_constants.hpp"

namespace allmin {

// Derives the constants of one MTU (compile_model stores them in Model::muscle_constants).
MtuConstants mtu_constants(const MuscleParameters& p);

// Which solution of the force balance produced dl_CE.
enum class MtuBranch { concentric, eccentric, no_real_root };

struct MtuForces {
  double F_MTU = 0;                                  // N, = F_SEE + F_SDE = F_CE + F_PEE
  double dl_CE = 0;                                  // m/s
  double F_SEE = 0, F_PEE = 0, F_CE = 0, F_SDE = 0;  // N
  double F_isom = 0;                                 // normalised force-length factor
  MtuBranch branch = MtuBranch::concentric;
};

// The element laws, also used by the static equilibrium search.
double isometric_force(const MtuConstants& c, double l_CE);  // F_isom, dimensionless
double pee_force(const MtuConstants& c, double l_CE);        // N
double see_force(const MtuConstants& c, double l_SEE);       // N

// The full MTU: solves the force balance F_CE + F_PEE = F_SEE + F_SDE for dl_CE in closed form.
MtuForces evaluate_mtu(const MtuConstants& c, double l_CE, double l_MTU, double dl_MTU, double a);

}  // namespace allmin
