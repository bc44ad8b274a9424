// The validation report as JSON: {"model", "passed", "checks": [{"name", "value", "reference",
// "band", "source", "pass", ...}], "curves": [...]} (docs/validation.md), for `allmin validate
// --json`, its figures and the Python module.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "allmin/validation/validation.hpp"

namespace allmin::validation {

nlohmann::json report_json(const Report& report, const std::string& model_file, bool with_curves);

}  // namespace allmin::validation
