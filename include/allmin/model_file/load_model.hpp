// Loading a model file: parse (YAML -> ModelSpec) then compile (ModelSpec -> Model).
#pragma once

#include <string>

#include "allmin/model/model.hpp"
#include "allmin/model_file/model_spec.hpp"

namespace allmin {

// Stage 2: checks names, the kinematic tree, inertias, ranges and muscle paths; builds the
// immutable Model. Throws ModelError naming file, line and field on the first problem.
Model compile_model(const ModelSpec& spec);

// Parse and compile `file`. Throws ModelError.
Model load_model(const std::string& file);

// Path of the bundled allmin model: $ALLMIN_MODEL_DIR/allmin.yaml when that variable is set,
// otherwise the source tree's models/ folder, otherwise the installed share/allmin/models.
std::string bundled_model_path();

}  // namespace allmin
