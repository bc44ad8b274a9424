// Seed section 3: the muscle stage of the right-hand side. From each MTU's state (l_CE, gamma),
// its stimulation u and the path stage's L, dL/dt: the activity a (eq. 4), the MTU forces and
// dl_CE (Haeufle et al. 2014) and d gamma/dt (eq. 3). All muscles, no allocation.
#pragma once

#include "allmin/model/data.hpp"

namespace allmin {

// Reads data.muscle_lce, muscle_gamma, muscle_length, muscle_velocity; writes muscle_activity,
// muscle_mtu (every element force), muscle_force (F_MTU) and muscle_dlce.
void muscle_forces(const Model& model, Data& data);

// Reads data.muscle_excitation (u) and muscle_gamma; writes muscle_dgamma.
void activation_rates(const Model& model, Data& data);

}  // namespace allmin
