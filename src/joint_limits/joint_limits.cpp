#include "allmin/joint_limits/joint_limits.hpp"

#include <cassert>

namespace allmin {

void joint_limit_forces(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        Eigen::Ref<Eigen::VectorXd> out) {
  assert(q.size() == model.nq && qd.size() == model.nv && out.size() == model.nv);
  const int root_nv = model.root_nv();
  out.head(root_nv).setZero();
  // Joint DoF i has position coordinate i + (nq - nv): the free root's quaternion adds one.
  const int q_offset = model.nq - model.nv;
  for (int i = root_nv; i < model.nv; ++i) {
    out[i] =
        -limit_element_force(q[i + q_offset], qd[i], model.dof_limit_lower[i],
                             model.dof_limit_upper[i], model.dof_limit_k[i], model.dof_limit_d[i]);
  }
}

}  // namespace allmin
