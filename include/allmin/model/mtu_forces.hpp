// The outputs of one muscle-tendon unit evaluation (muscles/mtu.hpp), a model type so that
// Data (model/data.hpp) can hold them without including the equations.
#pragma once

namespace allmin {

// Which solution of the force balance produced dl_CE.
enum class MtuBranch { concentric, eccentric, no_real_root };

struct MtuForces {
  double F_MTU = 0;                                  // N, = F_SEE + F_SDE = F_CE + F_PEE
  double dl_CE = 0;                                  // m/s
  double F_SEE = 0, F_PEE = 0, F_CE = 0, F_SDE = 0;  // N
  double F_isom = 0;                                 // normalised force-length factor
  MtuBranch branch = MtuBranch::concentric;
};

}  // namespace allmin
