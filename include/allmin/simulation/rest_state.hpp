// A state at rest, the usual start of a simulation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "allmin/model/data.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/simulation/environment.hpp"

namespace allmin {

// y (state_layout(model, environment)) at rest: posture q (nq entries), zero velocities, every
// muscle at calcium level gamma with its static-equilibrium CE length
// (equilibrium_lce_for_calcium), contact anchors at the contact points (a prescribed root at
// its pose at t = 0 from environment.root_motion, else as data.root_* holds it). `data` is
// scratch; it is left with the kinematics and muscle paths at q. `statuses`, if given,
// receives each muscle's equilibrium status. Throws std::invalid_argument on a q of the wrong
// size.
Eigen::VectorXd rest_state(const Model& model, const Environment& environment, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                           std::vector<EquilibriumStatus>* statuses = nullptr);

// The same without contacts or vehicle motion: y = [q | 0 | l_CE | gamma].
Eigen::VectorXd rest_state(const Model& model, Data& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q, double gamma,
                           std::vector<EquilibriumStatus>* statuses = nullptr);

}  // namespace allmin
