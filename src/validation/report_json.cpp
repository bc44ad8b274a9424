#include "allmin/validation/report_json.hpp"

#include <cmath>

namespace allmin::validation {
namespace {

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json check_json(const Check& c) {
  nlohmann::json j = {
      {"name", c.name},
      {"group", c.group},
      {"value", number(c.value)},
      {"unit", c.unit},
      {"reference", number(c.reference)},
      {"reference_sd", number(c.reference_sd)},
      {"band", {number(c.band_low), number(c.band_high)}},
      {"source", c.source},
      {"detail", c.detail},
      {"status", std::string(to_string(c.status))},
      {"pass", c.status == CheckStatus::skipped ? nlohmann::json()
                                                : nlohmann::json(c.status == CheckStatus::pass)}};
  if (c.group == "strength")
    j.update({{"dof", c.dof},
              {"muscle_type", c.muscle_type},
              {"direction", c.direction},
              {"angle_deg", c.angle_deg}});
  return j;
}

nlohmann::json curve_json(const Curve& c) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : c.points)
    points.push_back({{"x", p.x}, {"mean", p.mean}, {"sd", p.sd}, {"label", p.label}});
  const bool has_reference = !c.reference.empty();
  return {
      {"joint", c.joint},
      {"dof", c.dof},
      {"kind", c.kind},
      {"label", c.label},
      {"x_label", c.x_label},
      {"y_label", c.y_label},
      {"x", c.x},
      {"model", c.model},
      {"reference", has_reference ? nlohmann::json(c.reference) : nlohmann::json()},
      {"reference_sd", c.reference_sd.empty() ? nlohmann::json() : nlohmann::json(c.reference_sd)},
      {"reference_label",
       has_reference || !c.points.empty() ? nlohmann::json(c.reference_label) : nlohmann::json()},
      {"points", points},
      {"band", c.band_high > 0 ? nlohmann::json({c.band_low, c.band_high}) : nlohmann::json()}};
}

}  // namespace

nlohmann::json report_json(const Report& report, const std::string& model_file, bool with_curves) {
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : report.checks) checks.push_back(check_json(c));
  nlohmann::json out = {{"model", model_file}, {"passed", report.passed()}, {"checks", checks}};
  if (with_curves) {
    nlohmann::json curves = nlohmann::json::array();
    for (const Curve& c : report.curves) curves.push_back(curve_json(c));
    out["curves"] = curves;
  }
  return out;
}

}  // namespace allmin::validation
