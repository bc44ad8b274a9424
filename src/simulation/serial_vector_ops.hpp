// The integrators' vector arithmetic compiled with this project's optimisation flags.
//
// Debian 12's SUNDIALS 6.4.1 package is built without optimisation: its serial N_Vector
// kernels keep every loop variable in memory (N_VLinearSum_Serial ran at about 26 instructions
// per element under callgrind), and they were about 15 % of a `braking` run. SUNDIALS lets an
// application supply its own vector operations (the N_Vector ops table); this installs
// equivalent loops for the operations CVODE and ARKODE use, and the optional fused operations
// (linear combinations, scale-add-multi, vector arrays) so that their multi-vector updates
// take one pass instead of one N_VLinearSum per vector. Vectors cloned from a vector with
// these ops (the integrators' work vectors) inherit them.
#pragma once

#include <sundials/sundials_nvector.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace allmin {

// `v` must be a serial N_Vector (N_VNew_Serial).
void install_fast_serial_ops(N_Vector v);

// The same for a dense SUNMatrix: a flat zero and copy, I + cA in one loop, and clones that
// keep these ops (CVODE's saved Jacobian).
void install_fast_dense_ops(SUNMatrix A);

}  // namespace allmin
