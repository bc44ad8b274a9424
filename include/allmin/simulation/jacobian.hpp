// The Jacobian J = df/dy of the whole-model right-hand side (rhs.hpp), assembled from the
// model's structure instead of one difference quotient per state:
//
//   columns q, qd (nq + nv):  difference quotients of the full right-hand side (for qd, of
//                             its stages after the position ones);
//   columns l_CE_m, gamma_m:  each muscle's rows depend only on its own (l_CE, gamma) and on
//                             L, dL/dt, so all muscles are perturbed at once in the muscle
//                             stage (one stage call per column type); their effect on the
//                             skeleton is exact through the chain rule,
//                             d qdd / d l_CE_m = M^-1 (-dL_m/dq)^T dF_m/dl_CE_m;
//   columns of anchors:       likewise per coordinate for all pairs at once in the contact
//                             stage, d qdd / d a = M^-1 J_p^T df/da for each pair's force f.
//
// For the bundled model (40 + 72 columns) that is 41 right-hand sides plus three muscle
// stages instead of 112 right-hand sides. The local blocks (one muscle's l_CE and gamma, one
// pair's anchor) are what BlockSchurSolver eliminates.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <utility>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/model/data.hpp"
#include "allmin/simulation/environment.hpp"
#include "allmin/simulation/integrator.hpp"
#include "allmin/simulation/rhs.hpp"

namespace allmin {

class StructuredJacobian {
 public:
  // `environment` and `workspace` as for evaluate_rhs; all three must outlive this object,
  // which reads the workspace's friction modes and controllers at every evaluation.
  StructuredJacobian(const Model& model, const Environment& environment, Workspace& workspace);

  // The state groups that couple only to q and qd: {l_CE_m, gamma_m} per muscle, the three
  // anchor coordinates per contact pair.
  std::vector<std::vector<int>> local_blocks() const;
  // The (q, qd) state pairs of the joint coordinates, whose J row q is exactly e_qd^T: the
  // rhs sets dq/dt = qd for them and the q rows' difference quotients are exact (the step is
  // exact in binary); a free root's 7 position rows (R v, quaternion rates) are not among
  // them.
  std::vector<std::pair<int, int>> kinematic_pairs() const;

  // Writes the stimulation u at t before any controller acts (what `rhs` starts from).
  using ExcitationFunction = std::function<void(double t, Eigen::VectorXd& u)>;

  // J at (t, y) into `jacobian` (column-major, size x size). `rhs(t, y, ydot)` must be the
  // right-hand side with its inputs (stimulation, loads) at t, evaluating evaluate_rhs on
  // `data` and the workspace. With controllers in the workspace, `open_loop` lets the muscle
  // columns re-run them from the open-loop u (a controller may add to it); without it, u is held at
  // the value rhs left. `same_positions_rhs`, if given, is `rhs` through
  // evaluate_rhs_same_positions: the qd columns then reuse the position stages of y (about half the
  // cost of a full rhs). Leaves `data` at an arbitrary perturbed state. Returns the number of rhs
  // calls (either kind).
  int evaluate(Data& data, const RhsFunction& rhs, const ExcitationFunction& open_loop, double t,
               const double* y, double* jacobian, const RhsFunction& same_positions_rhs = {});

  // The forward-difference step for state i at value y: sqrt(eps) max(|y|, typical size of
  // the state), exact in binary (typical: 1 rad, rad/s or m; l_CEopt; 0.1 for gamma).
  double difference_step(int i, double y) const;

 private:
  const Model& model_;
  const Environment& environment_;
  Workspace& workspace_;  // the caller's: controllers added later take part
  StateLayout layout_;
  ContactData contact_scratch_;
  // Workspace (no allocation in evaluate).
  Eigen::VectorXd y_, f0_, f_;
  Eigen::VectorXd lce0_, gamma0_, force0_, dlce0_, dgamma0_, step_;
  Eigen::VectorXd excitation0_, open_loop_excitation_;
  Eigen::MatrixXd skeleton_response_;  // M^-1 (-dL/dq)^T, nv x nmuscle
  Eigen::VectorXd tau_;
  std::vector<Vec3> contact_force0_;
  Eigen::VectorXd anchor_rates0_, anchor_rates_, anchors_;
  std::vector<Vec6> applied_wrench0_;
};

}  // namespace allmin
