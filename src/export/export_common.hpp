// Helpers shared by the MJCF and OpenSim exporters: shortest round-trip numbers (so that an
// exported model reproduces ours to the last bit), XML escaping, the names exported objects
// take from ours, and the muscle quantities both mappings use (docs/interop.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "allmin/model/model.hpp"

namespace allmin::export_detail {

// The shortest decimal that reads back as exactly `x`.
std::string num(double x);
// The entries of `v` separated by spaces, each with num().
std::string nums(const Eigen::Ref<const Eigen::VectorXd>& v);
// `text` with &, <, >, " and ' replaced by their entities.
std::string escape(std::string_view text);

// `text` for inside an XML comment, which must not contain "--".
std::string comment(std::string_view text);

// Name of path point k (0-based, origin ... insertion) of `muscle`: <muscle>_origin,
// <muscle>_deflection<i> (1-based), <muscle>_insertion.
std::string path_point_name(const Model& model, int muscle, int k);

// Maximum shortening velocity of the CE at full activation and optimal length, in l_CEopt/s:
// B_rel0 / A_rel0 (Hill's v_max = b l_opt / a, Haeufle et al. 2014 eqs. 4-7 at a = 1).
double max_contraction_velocity(const MuscleParameters& p);
// Fibre strains (l_CE/l_CEopt - 1) where the active force-length curve of Haeufle et al. 2014,
// exp(-|strain / dW|^nu), falls to half its peak on the ascending (< 0) and descending (> 0)
// limb.
double half_force_strain_ascending(const MuscleParameters& p);
double half_force_strain_descending(const MuscleParameters& p);
// The PEE force F_PEE/F_max at CE length l_CE = l_rel l_CEopt (0 below L_PEE0 l_CEopt).
double parallel_force(const MuscleParameters& p, double l_rel);
// Tendon strain (l_SEE/l_SEE0 - 1) at F_SEE = F_max (end of the nonlinear toe region plus the
// linear part up to F_max).
double tendon_strain_at_max_force(const MuscleParameters& p);

}  // namespace allmin::export_detail
