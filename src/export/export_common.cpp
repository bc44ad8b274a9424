#include "export/export_common.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace allmin::export_detail {

std::string num(double x) {
  if (x == 0) return "0";  // also writes -0 as 0
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (result.ec != std::errc()) throw std::logic_error("export: to_chars failed");
  return std::string(buffer, result.ptr);
}

std::string nums(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string out;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += num(v[i]);
  }
  return out;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string comment(std::string_view text) {
  std::string out(text);
  for (size_t at = out.find("--"); at != std::string::npos; at = out.find("--", at)) {
    out.replace(at, 2, "- -");
  }
  return out;
}

std::string path_point_name(const Model& model, int muscle, int k) {
  const std::string& name = model.muscle_names[muscle];
  if (k == 0) return name + "_origin";
  if (k == model.muscle_pathnum[muscle] - 1) return name + "_insertion";
  return name + "_deflection" + std::to_string(k);
}

double max_contraction_velocity(const MuscleParameters& p) {
  return p.B_rel0 / p.A_rel0;
}

double half_force_strain_ascending(const MuscleParameters& p) {
  return -p.dW_asc * std::pow(std::log(2.0), 1 / p.nu_asc);
}

double half_force_strain_descending(const MuscleParameters& p) {
  return p.dW_des * std::pow(std::log(2.0), 1 / p.nu_des);
}

double parallel_force(const MuscleParameters& p, double l_rel) {
  if (l_rel <= p.L_PEE0) return 0;
  return p.F_PEE * std::pow((l_rel - p.L_PEE0) / (p.dW_des + 1 - p.L_PEE0), p.nu_PEE);
}

double tendon_strain_at_max_force(const MuscleParameters& p) {
  // dF_SEE0 (fraction of F_max) is reached at strain dU_SEEnll; the linear part then needs
  // (1 - dF_SEE0) / dF_SEE0 times its strain dU_SEEl per dF_SEE0.
  return p.dU_SEEnll + (1 - p.dF_SEE0) / p.dF_SEE0 * p.dU_SEEl;
}

}  // namespace allmin::export_detail
