// Export of a Model to an OpenSim 4 model document (.osim, Version 40000). Every joint with
// DoFs becomes a CustomJoint (its DoFs rotational coordinates in file order, a universal
// joint's two axes as rotation1 and rotation2), a fixed joint a WeldJoint, the root a
// WeldJoint (fixed or prescribed root) or FreeJoint named "<root body>_root". Muscles become
// Thelen2003Muscle with mapped parameters, the seed's joint-limit laws CoordinateLimitForce or
// SpringGeneralizedForce. Mapping and limits: docs/interop.md.
#pragma once

#include <string>

#include "allmin/model/model.hpp"

namespace allmin {

std::string to_osim(const Model& model);

}  // namespace allmin
