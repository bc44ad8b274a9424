// Export of a Model to MuJoCo's MJCF (XML), for MuJoCo 2.2 and later. Bodies nest as the
// kinematic tree, children in joint file order; every DoF becomes a hinge (a universal joint
// two, in the order of the model file) and a free root a free joint. Names are ours: bodies,
// hinges (= DoF names), tendons and muscle actuators (= MTU names), path-point sites. What is
// mapped how, and what MuJoCo cannot represent, is in docs/interop.md.
#pragma once

#include <string>

#include "allmin/model/model.hpp"

namespace allmin {

struct MjcfOptions {
  double timestep = 0.001;  // s, MuJoCo's <option timestep>
  int cylinder_sides = 32;  // polygon sides of the mesh that draws each elliptic cylinder
};

// The MJCF document. Throws std::invalid_argument on a non-positive timestep or fewer than 3
// cylinder sides.
std::string to_mjcf(const Model& model, const MjcfOptions& options = {});

// Name of the free joint of a free root (MuJoCo's free joint is one joint of six DoFs; the
// model's six root DoF names cannot all be attached to it): "<root body>_root".
std::string mjcf_free_joint_name(const Model& model);

}  // namespace allmin
