// Stage 1 of loading: YAML file -> ModelSpec (syntax, keys, types, units, signs).
#pragma once

#include <string>

#include "allmin/model_file/model_spec.hpp"

namespace allmin {

// Throws ModelError naming file, line, column and field on the first problem.
ModelSpec parse_model_yaml(const std::string& file);

}  // namespace allmin
