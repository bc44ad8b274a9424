// The error of every input that is not a model or scenario file: CSV tables (io/csv.hpp),
// results folders (results.csv, scene.json) and command-line data files. It reads as a
// ModelError, "FILE:LINE:COLUMN: error: FIELD: message" (model/model_error.hpp), and derives
// from it, so that every caller that reports input errors (the command line, the Python
// binding) reports these the same way.
#pragma once

#include "allmin/model_file/model_error.hpp"

namespace allmin {

class InputError : public ModelError {
 public:
  using ModelError::ModelError;
};

}  // namespace allmin
