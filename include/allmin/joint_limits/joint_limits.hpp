// Seed section 2, eq. 2: joint limitations as linear one-sided spring-dampers on each DoF,
//   f = k (q - q_l) + d qd   for q < q_l,   0 inside [q_l, q_u],   k (q - q_u) + d qd   for q >
//   q_u,
// with the thresholds at the range of motion (k = 100 N m/rad, d = 0.001 N m s/rad), or at zero
// for the passive springs of the lumbar and cervical spine and the wrists.
//
// Sign: eq. 2 gives the force the limit element exerts *against* the DoF (a spring stretched
// past q_u with k > 0 gives f > 0; with zero thresholds eq. 2 is f = k q + d qd, a spring).
// It therefore enters the generalized forces of eq. 1 as -f; with +f the spring would push the
// joint further out of its range and the damper would feed energy in. The damping acts only
// outside [q_l, q_u], exactly as eq. 2 states.
#pragma once

#include <Eigen/Core>

#include "allmin/model/model.hpp"

namespace allmin {

// Generalized joint-limit forces -f_lmt for every DoF (0 for a free root's DoFs), nv entries.
void joint_limit_forces(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        Eigen::Ref<Eigen::VectorXd> out);

// Eq. 2 for one DoF: the limit element's force f (the generalized force is -f).
inline double limit_element_force(double q, double qd, double lower, double upper, double k,
                                  double d) {
  if (q < lower) return k * (q - lower) + d * qd;
  if (q > upper) return k * (q - upper) + d * qd;
  return 0.0;
}

}  // namespace allmin
