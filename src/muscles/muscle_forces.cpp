#include "allmin/muscles/muscle_forces.hpp"

#include "math/vector_math.hpp"

#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/mtu.hpp"
#include "muscles/mtu_batch.hpp"

namespace allmin {

void muscle_forces(const Model& model, Data& data) {
  const int nm = model.nmuscle();
  // Four MTUs at a time where the constants allow it (mtu_batch.hpp), the rest one by one.
  const MtuConstantArrays& arrays = model.muscle_constants;
  const int batched = arrays.uniform ? nm - nm % kMtuLanes : 0;
  const double* l_CE = data.muscle_lce.data();
  double* F_isom = data.muscle_isometric.data();
  // The force-length exponentials of all MTUs in one batched call, then each MTU.
  for (int m = 0; m < batched; m += kMtuLanes) {
    isometric_exponents_four(arrays, m, l_CE + m, F_isom + m);
  }
  for (int m = batched; m < nm; ++m) {
    F_isom[m] = isometric_exponent(model.muscle_constants[m], l_CE[m]);
  }
  exp_all(F_isom, nm, F_isom);
  for (int m = 0; m < batched; m += kMtuLanes) {
    double* a = data.muscle_activity.data() + m;
    activities_four(model.activation, arrays, m, data.muscle_gamma.data() + m, l_CE + m, a);
    MtuForces* f = data.muscle_mtu.data() + m;
    evaluate_four_mtus(arrays, m, F_isom + m, l_CE + m, data.muscle_length.data() + m,
                       data.muscle_velocity.data() + m, a, f);
    for (int i = 0; i < kMtuLanes; ++i) {
      data.muscle_force[m + i] = f[i].F_MTU;
      data.muscle_dlce[m + i] = f[i].dl_CE;
    }
  }
  for (int m = batched; m < nm; ++m) {
    const MtuConstants& c = model.muscle_constants[m];
    const double a =
        activity_relative(model.activation, data.muscle_gamma[m], l_CE[m] * c.inv_l_CEopt);
    const MtuForces f = evaluate_mtu_given_isometric(c, F_isom[m], l_CE[m], data.muscle_length[m],
                                                     data.muscle_velocity[m], a);
    data.muscle_activity[m] = a;
    data.muscle_mtu[m] = f;
    data.muscle_force[m] = f.F_MTU;
    data.muscle_dlce[m] = f.dl_CE;
  }
}

void activation_rates(const Model& model, Data& data) {
  for (int m = 0; m < model.nmuscle(); ++m) {
    data.muscle_dgamma[m] =
        calcium_rate(model.activation, data.muscle_excitation[m], data.muscle_gamma[m]);
  }
}

}  // namespace allmin
