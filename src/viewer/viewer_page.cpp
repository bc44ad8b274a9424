#include "viewer/viewer_page.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "model/data.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/parse_model.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/root_motion.hpp"
#include "muscles/muscle_path.hpp"
#include "simulation/state.hpp"
#include "viewer/results_folder.hpp"

#ifndef ALLMIN_VIEWER_BUILD_DIR
#define ALLMIN_VIEWER_BUILD_DIR ""
#endif

namespace allmin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string base64(const void* bytes, size_t size) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const uint32_t n = (uint32_t{p[i]} << 16) | (i + 1 < size ? uint32_t{p[i + 1]} << 8 : 0) |
                       (i + 2 < size ? uint32_t{p[i + 2]} : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

std::vector<double> vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
std::vector<double> mat(const Mat3& m) {
  std::vector<double> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  return out;
}

std::string read_file(const fs::path& file, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw std::runtime_error(file.string() + ": cannot read the viewer's " + what +
                             " (build the project with scripts/build, or set ALLMIN_VIEWER_DIR)");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Text placed inside <script>: "</" would end the element early (HTML, not JS, rule).
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

void replace_once(std::string& text, const std::string& marker, const std::string& with,
                  const std::string& file) {
  const size_t at = text.find(marker);
  if (at == std::string::npos) throw std::runtime_error(file + ": no " + marker + " marker");
  text.replace(at, marker.size(), with);
}

// The model of the run: the scene's model file with the scene's root (a scenario may have
// changed it), compiled as the scenario did.
Model scene_model(const Scene& scene, const std::string& override_file) {
  const std::string file = override_file.empty() ? scene.model_file : override_file;
  if (!fs::exists(file)) {
    throw ModelError(scene.file, {}, "model",
                     "the model file '" + file + "' no longer exists (pass it with --model)");
  }
  ModelSpec spec = parse_model_yaml(file);
  spec.root_mode = scene.root_mode;
  spec.root_position = scene.root_position;
  spec.root_rotation = scene.root_rotation;
  return compile_model(spec);
}

int required_column(const ResultsTable& table, const std::string& name, const Model& model) {
  const int c = table.column(name);
  if (c < 0) {
    throw ModelError(table.file, {1, 1}, "header",
                     "no column '" + name + "' for model '" + model.name + "' (" +
                         model.source_file + "): was the run made with another model?");
  }
  return c;
}

}  // namespace

std::string default_viewer_assets_dir() {
  if (const char* dir = std::getenv("ALLMIN_VIEWER_DIR"); dir && *dir) return dir;
  return ALLMIN_VIEWER_BUILD_DIR;
}

ViewerReport write_viewer(const ViewerOptions& options) {
  if (options.max_frames < 2) throw std::runtime_error("--max-frames must be at least 2");
  const ResultsFolder folder = read_results_folder(options.results);
  const ResultsTable& table = folder.table;
  const Scene& scene = folder.scene;
  const Model model = scene_model(scene, options.model);
  const int nb = model.nbody(), nm = model.nmuscle();
  const int njc = model.njoint_coordinates();

  // Columns of the model's coordinates, the root pose, activities and forces.
  std::vector<int> q_col(model.nq), a_col(nm), f_col(nm), root_col;
  for (int i = 0; i < model.nq; ++i) q_col[i] = required_column(table, state_name(model, i), model);
  for (int m = 0; m < nm; ++m) {
    a_col[m] = required_column(table, "a/" + model.muscle_names[m], model);
    f_col[m] = required_column(table, "f/" + model.muscle_names[m], model);
  }
  const bool prescribed = model.root_mode == RootMode::prescribed;
  if (prescribed) {
    for (const char* c : {".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"})
      root_col.push_back(
          required_column(table, "root/" + model.body_names[model.root_body] + c, model));
  }
  std::vector<int> sphere_body;
  for (size_t i = 0; i < scene.spheres.size(); ++i) {
    const int b = model.body_id(scene.sphere_bodies[i]);
    if (b < 0) {
      throw ModelError(scene.file, {}, "spheres",
                       "sphere '" + scene.spheres[i].name + "' is on body '" +
                           scene.sphere_bodies[i] + "', which the model does not have");
    }
    sphere_body.push_back(b);
  }
  std::vector<int> moving_points;  // deflection ellipses: their rim point moves on the body
  for (int p = 0; p < static_cast<int>(model.path_points.size()); ++p)
    if (!model.path_points[p].is_fixed()) moving_points.push_back(p);

  // Frames: every row, or every stride-th and the last.
  const long rows = table.rows();
  const long stride = (rows + options.max_frames - 2) / (options.max_frames - 1);
  std::vector<long> frame_rows;
  for (long r = 0; r < rows; r += stride) frame_rows.push_back(r);
  if (frame_rows.back() != rows - 1) frame_rows.push_back(rows - 1);
  const long nf = static_cast<long>(frame_rows.size());

  std::vector<float> time(nf), body_pose(nf * nb * 7), moving(nf * moving_points.size() * 3),
      vehicle(prescribed ? nf * 7 : 0), activity(nf * nm), force(nf * nm), angles(nf * njc);
  std::vector<uint8_t> moving_on(nf * moving_points.size());
  Data data(model);
  Eigen::VectorXd q(model.nq);
  const auto put_pose = [](float* out, const Transform& X) {
    const Eigen::Quaterniond r(X.R);
    const double v[7] = {X.p.x(), X.p.y(), X.p.z(), r.x(), r.y(), r.z(), r.w()};
    for (int k = 0; k < 7; ++k) out[k] = static_cast<float>(v[k]);
  };
  for (long f = 0; f < nf; ++f) {
    const long r = frame_rows[f];
    time[f] = static_cast<float>(table.at(r, 0));
    for (int i = 0; i < model.nq; ++i) q[i] = table.at(r, q_col[i]);
    if (prescribed) {
      data.root_pose.p = {table.at(r, root_col[0]), table.at(r, root_col[1]),
                          table.at(r, root_col[2])};
      data.root_pose.R = Eigen::Quaterniond(table.at(r, root_col[3]), table.at(r, root_col[4]),
                                            table.at(r, root_col[5]), table.at(r, root_col[6]))
                             .normalized()
                             .toRotationMatrix();
      put_pose(&vehicle[f * 7], vehicle_pose(model, data));
    }
    kinematics_position(model, data, q);
    for (int b = 0; b < nb; ++b) put_pose(&body_pose[(f * nb + b) * 7], data.body_pose[b]);
    if (!moving_points.empty()) {
      muscle_paths(model, data);
      muscle_path_points(model, data);
      for (size_t k = 0; k < moving_points.size(); ++k) {
        const size_t at = f * moving_points.size() + k;
        for (int c = 0; c < 3; ++c)
          moving[at * 3 + c] = static_cast<float>(data.path_point_world[moving_points[k]][c]);
        moving_on[at] = data.path_point_active[moving_points[k]] ? 1 : 0;
      }
    }
    for (int m = 0; m < nm; ++m) {
      activity[f * nm + m] = static_cast<float>(table.at(r, a_col[m]));
      force[f * nm + m] = static_cast<float>(table.at(r, f_col[m]));
    }
    for (int j = 0; j < njc; ++j)
      angles[f * njc + j] = static_cast<float>(q[model.nq - njc + j] * 180.0 / M_PI);
  }

  json j;
  j["format"] = "allmin-view/1";
  j["title"] = fs::path(options.results).lexically_normal().filename().string();
  j["model_name"] = model.name;
  j["model_file"] = model.source_file;
  j["root_mode"] = std::string(to_string(model.root_mode));
  j["root_body"] = model.root_body;
  j["rows"] = rows;
  j["frames"] = nf;
  j["stride"] = stride;
  j["bodies"] = json::array();
  for (int b = 0; b < nb; ++b) {
    const EllipticCylinder& g = model.body_geometry[b];
    j["bodies"].push_back(
        {{"name", model.body_names[b]},
         {"parent", model.body_parent[b]},
         {"color", vec(model.body_color[b])},
         {"com", vec(model.body_com[b])},
         {"shape", {{"rx", g.r_x}, {"ry", g.r_y}, {"hz", g.h_z}, {"rotation", mat(g.rotation)}}}});
  }
  j["muscles"] = json::array();
  for (int m = 0; m < nm; ++m) {
    j["muscles"].push_back({{"name", model.muscle_names[m]},
                            {"F_max", model.muscle_params[m].F_max},
                            {"first", model.muscle_pathadr[m]},
                            {"count", model.muscle_pathnum[m]}});
  }
  j["path_points"] = json::array();
  for (const PathPoint& p : model.path_points)
    j["path_points"].push_back({{"body", p.body}, {"point", vec(p.center)}});
  j["moving_points"] = moving_points;
  j["dofs"] = std::vector<std::string>(model.dof_names.end() - njc, model.dof_names.end());
  j["planes"] = json::array();
  for (const ContactPlane& p : scene.planes) {
    j["planes"].push_back({{"name", p.name},
                           {"point", vec(p.point)},
                           {"normal", vec(p.normal)},
                           {"frame", p.frame == PlaneFrame::vehicle ? "vehicle" : "world"}});
  }
  j["spheres"] = json::array();
  for (size_t i = 0; i < scene.spheres.size(); ++i) {
    const ContactSphere& s = scene.spheres[i];
    j["spheres"].push_back({{"name", s.name},
                            {"body", sphere_body[i]},
                            {"center", vec(s.center)},
                            {"radii", vec(s.radii)},
                            {"rotation", mat(s.rotation)}});
  }
  j["arrays"] = {{"time", base64(time)},       {"body_pose", base64(body_pose)},
                 {"moving", base64(moving)},   {"moving_on", base64(moving_on)},
                 {"vehicle", base64(vehicle)}, {"activity", base64(activity)},
                 {"force", base64(force)},     {"angles", base64(angles)}};

  const std::string assets =
      options.assets_dir.empty() ? default_viewer_assets_dir() : options.assets_dir;
  const fs::path template_file = fs::path(assets) / "viewer.html";
  std::string page = read_file(template_file, "page template");
  const std::string script = read_file(fs::path(assets) / "allmin-viewer.js", "script");
  replace_once(page, "<!--ALLMIN_TITLE-->", j["title"].get<std::string>(), template_file.string());
  replace_once(
      page, "<!--ALLMIN_DATA-->",
      "<script type=\"application/json\" id=\"allmin-data\">" + script_safe(j.dump()) + "</script>",
      template_file.string());
  replace_once(page, "<!--ALLMIN_SCRIPT-->", "<script>" + script_safe(script) + "</script>",
               template_file.string());

  ViewerReport report;
  report.file =
      options.out.empty() ? (fs::path(options.results) / "view.html").string() : options.out;
  std::ofstream out(report.file, std::ios::binary);
  if (!out) throw std::runtime_error(report.file + ": cannot write the viewer page");
  out << page;
  out.close();
  if (!out) throw std::runtime_error(report.file + ": writing the viewer page failed");
  report.rows = rows;
  report.frames = nf;
  report.stride = stride;
  report.bytes = page.size();
  return report;
}

}  // namespace allmin
