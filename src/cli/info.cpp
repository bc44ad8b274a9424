// `allmin info [MODEL] [--json]`: what a model file contains, for people and for scripts.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "allmin/model_file/load_model.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string spans_of(const Model& m, int muscle) {
  std::string text;
  for (int i = 0; i < m.muscle_spannum[muscle]; ++i) {
    text += (i ? "," : "") + m.dof_names[m.span_dof[m.muscle_spanadr[muscle] + i]];
  }
  return text;
}

nlohmann::json to_json(const Model& m) {
  using nlohmann::json;
  json out;
  out["name"] = m.name;
  out["file"] = m.source_file;
  out["counts"] = {
      {"bodies", m.nbody()}, {"joints", m.njoint()}, {"dofs", m.ndof()}, {"muscles", m.nmuscle()}};
  out["total_mass"] = m.total_mass();
  out["root"] = {{"body", m.body_names[m.root_body]}, {"mode", to_string(m.root_mode)}};
  out["gravity"] = {m.gravity.x(), m.gravity.y(), m.gravity.z()};
  json bodies = json::array();
  for (int b = 0; b < m.nbody(); ++b) {
    const Vec3& c = m.body_com[b];
    bodies.push_back(
        {{"name", m.body_names[b]},
         {"mass", m.body_mass[b]},
         {"parent", m.body_parent[b] < 0 ? json() : json(m.body_names[m.body_parent[b]])},
         {"com", {c.x(), c.y(), c.z()}}});
  }
  out["bodies"] = bodies;
  json joints = json::array();
  for (int j = 0; j < m.njoint(); ++j) {
    json dofs = json::array();
    for (int i = 0; i < m.joint_dofnum[j]; ++i) dofs.push_back(m.dof_names[m.joint_dofadr[j] + i]);
    joints.push_back({{"name", m.joint_names[j]},
                      {"type", to_string(m.joint_type[j])},
                      {"parent", m.body_names[m.joint_parent[j]]},
                      {"child", m.body_names[m.joint_child[j]]},
                      {"dofs", dofs}});
  }
  out["joints"] = joints;
  json dofs = json::array();
  for (int d = 0; d < m.ndof(); ++d) {
    dofs.push_back({{"name", m.dof_names[d]},
                    // A free root's six DoFs belong to no joint.
                    {"joint", m.dof_joint[d] < 0 ? json() : json(m.joint_names[m.dof_joint[d]])},
                    {"range_deg", {m.dof_range_lower[d] * kDeg, m.dof_range_upper[d] * kDeg}},
                    {"limit_law", m.dof_limit_law[d]},
                    {"limit_k", m.dof_limit_k[d]},
                    {"limit_d", m.dof_limit_d[d]}});
  }
  out["dofs"] = dofs;
  json muscles = json::array();
  for (int i = 0; i < m.nmuscle(); ++i) {
    const MuscleParameters& p = m.muscle_params[i];
    json spans = json::array();
    for (int k = 0; k < m.muscle_spannum[i]; ++k)
      spans.push_back(m.dof_names[m.span_dof[m.muscle_spanadr[i] + k]]);
    muscles.push_back({{"name", m.muscle_names[i]},
                       {"type", m.muscle_type[i]},
                       {"spans", spans},
                       {"F_max", p.F_max},
                       {"l_CEopt", p.l_CEopt},
                       {"dW_asc", p.dW_asc},
                       {"l_SEE0", p.l_SEE0},
                       {"path_points", m.muscle_pathnum[i]}});
  }
  out["muscles"] = muscles;
  return out;
}

void print_text(const Model& m) {
  std::printf("model '%s' (%s)\n", m.name.c_str(), m.source_file.c_str());
  std::printf("  %d bodies, %d joints, %d DoFs, %d MTUs; total mass %.2f kg; root '%s' (%s)\n\n",
              m.nbody(), m.njoint(), m.ndof(), m.nmuscle(), m.total_mass(),
              m.body_names[m.root_body].c_str(), std::string(to_string(m.root_mode)).c_str());
  std::printf("%-4s %-22s %-16s %-10s %18s   %s\n", "#", "DoF", "joint", "type", "range [deg]",
              "limit law (k N m/rad, d N m s/rad)");
  for (int d = 0; d < m.ndof(); ++d) {
    const int j = m.dof_joint[d];
    std::printf("%-4d %-22s %-16s %-10s %8.1f ... %6.1f   %s (k %g, d %g)\n", d,
                m.dof_names[d].c_str(), j < 0 ? "(root)" : m.joint_names[j].c_str(),
                j < 0 ? "free" : std::string(to_string(m.joint_type[j])).c_str(),
                m.dof_range_lower[d] * kDeg, m.dof_range_upper[d] * kDeg,
                m.dof_limit_law[d].c_str(), m.dof_limit_k[d], m.dof_limit_d[d]);
  }
  if (m.nmuscle() == 0) return;
  std::printf("\n%-4s %-8s %-6s %-22s %9s %11s %7s %10s  %s\n", "#", "MTU", "type", "spans",
              "F_max [N]", "l_CEopt [m]", "dW_asc", "l_SEE0 [m]", "path");
  for (int i = 0; i < m.nmuscle(); ++i) {
    const MuscleParameters& p = m.muscle_params[i];
    const int first = m.muscle_pathadr[i], last = first + m.muscle_pathnum[i] - 1;
    std::printf("%-4d %-8s %-6s %-22s %9.1f %11.4f %7.3f %10.4f  %s -> %s (%d points)\n", i,
                m.muscle_names[i].c_str(), m.muscle_type[i].c_str(), spans_of(m, i).c_str(),
                p.F_max, p.l_CEopt, p.dW_asc, p.l_SEE0,
                m.body_names[m.path_points[first].body].c_str(),
                m.body_names[m.path_points[last].body].c_str(), m.muscle_pathnum[i]);
  }
}

}  // namespace

int run_info(const InfoOptions& options) {
  const std::string file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(file);
  if (options.json) {
    std::cout << to_json(model).dump(2) << '\n';
  } else {
    print_text(model);
  }
  return 0;
}

}  // namespace allmin::cli
