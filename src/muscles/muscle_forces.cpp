#include "muscles/muscle_forces.hpp"

#include "math/vector_math.hpp"

#include "muscles/activation.hpp"
#include "muscles/mtu.hpp"

namespace allmin {

void muscle_forces(const Model& model, Data& data) {
  // The force-length exponentials of all MTUs in one batched call, then each MTU.
  for (int m = 0; m < model.nmuscle(); ++m) {
    data.muscle_isometric[m] = isometric_exponent(model.muscle_constants[m], data.muscle_lce[m]);
  }
  exp_all(data.muscle_isometric.data(), model.nmuscle(), data.muscle_isometric.data());
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MtuConstants& c = model.muscle_constants[m];
    const double l_CE = data.muscle_lce[m];
    const double a =
        activity_relative(model.activation, data.muscle_gamma[m], l_CE * c.inv_l_CEopt);
    const MtuForces f = evaluate_mtu_given_isometric(
        c, data.muscle_isometric[m], l_CE, data.muscle_length[m], data.muscle_velocity[m], a);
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
