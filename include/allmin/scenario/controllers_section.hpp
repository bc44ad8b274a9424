// The `controllers:` section of scenario files (allmin-scenario/1), read apart from the other
// sections of scenario.cpp:
//
//   controllers:
//     - kind: lambda          # lambda | hybrid | reflex
//       muscles: all          # default; or a list of muscle names
//       kp: 3                 # dimensionless; or a map {MUSCLE: kp} (others 3)
//       kd: 1                 # s; or a map {MUSCLE: kd} (others 1)
//       delay: 0.0            # s
//       lambda: initial       # default (the initial l_CE); or a map {MUSCLE: l_CE in m}
//       dlambda: 0            # m/s
//     - kind: reflex
//       muscles: [EF_r, EE_r]
//       threshold: 0.05       # CE strain
//       delay: 0.025          # s
//       reference: initial    # l_ref: default the initial l_CE; or a map {MUSCLE: m}
//
// A hybrid controller adds its lambda command to the muscle's `stimulation`; a reflex muscle
// not triggered keeps its `stimulation`. Each muscle has at most one controller.
#pragma once

#include <string>
#include <vector>

#include "allmin/controllers/controller_spec.hpp"
#include "allmin/model_file/yaml_reader.hpp"
#include "allmin/simulation/integrator.hpp"

namespace allmin {

// Throws ModelError naming file, line, column and field (also for a delay shorter than a fixed
// integrator step: delayed signals must come from accepted steps).
std::vector<ControllerSpec> read_controllers(const yaml::Reader& reader, const YAML::Node& node,
                                             const std::string& field, const Model& model,
                                             const IntegratorSettings& integrator);

}  // namespace allmin
