#include "allmin/viewer/viewer_page.hpp"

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

#include "allmin/io/input_error.hpp"
#include "allmin/io/output_file.hpp"
#include "allmin/model/data.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/parse_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/multibody/root_motion.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/scenario/results_schema.hpp"
#include "allmin/simulation/state.hpp"
#include "io/geometry_json.hpp"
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
    throw InputError(scene.file, {}, "model",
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
    throw InputError(table.file, {1, 1}, "header",
                     "no column '" + name + "' for model '" + model.name + "' (" +
                         model.source_file + "): was the run made with another model?");
  }
  return c;
}

// The table's columns of a results_schema group (every one required).
std::vector<int> group_columns(const ResultsTable& table, const ResultsSchema& schema,
                               const char* group, const Model& model) {
  std::vector<int> columns;
  for (const std::string& name : schema.names(group))
    columns.push_back(required_column(table, name, model));
  return columns;
}

// The model's columns in the results: coordinates, activities, forces and a prescribed root's
// pose (the groups that depend on the model alone).
struct ViewerColumns {
  std::vector<int> q, a, f, root;
};

ViewerColumns viewer_columns(const ResultsTable& table, const Model& model) {
  const ResultsSchema schema = results_schema(model, ResultsContent{});
  return {group_columns(table, schema, "q", model), group_columns(table, schema, "a", model),
          group_columns(table, schema, "f", model), group_columns(table, schema, "root", model)};
}

// A belt of the run, found by its results columns (scenario/results_schema.hpp): belt/<name>/
// force (tension, N), /strain and /<k>.x, .y, .z for k = 0 .. npoint - 1 (its path in the world,
// anchors first and last). A results folder lists its belts nowhere else.
struct ViewerBelt {
  std::string name;
  int force = -1, strain = -1;
  std::vector<int> points;  // each path point's x, y, z columns, point-major
};

std::vector<ViewerBelt> viewer_belts(const ResultsTable& table) {
  const std::string& prefix = column_prefix("belt");
  const std::string force = "/force";
  std::vector<ViewerBelt> belts;
  for (const std::string& column : table.columns) {
    if (!column.starts_with(prefix) || !column.ends_with(force)) continue;
    ViewerBelt belt;
    belt.name = column.substr(prefix.size(), column.size() - prefix.size() - force.size());
    const std::string base = prefix + belt.name + "/";
    belt.force = table.column(column);
    belt.strain = table.column(base + "strain");
    for (int k = 0; table.column(base + std::to_string(k) + ".x") >= 0; ++k) {
      for (const char* c : {".x", ".y", ".z"}) {
        const std::string name = base + std::to_string(k) + c;
        belt.points.push_back(table.column(name));
        if (belt.points.back() < 0)
          throw InputError(table.file, {1, 1}, "header", "no column '" + name + "'");
      }
    }
    if (belt.strain < 0 || belt.points.size() < 6) {
      throw InputError(
          table.file, {1, 1}, "header",
          "belt '" + belt.name + "' lacks its " +
              (belt.strain < 0 ? "strain column" : "path points (" + base + "0.x ...)"));
    }
    belts.push_back(std::move(belt));
  }
  return belts;
}

// The scene's spheres' bodies in the model.
std::vector<int> sphere_bodies(const Scene& scene, const Model& model) {
  std::vector<int> bodies;
  for (size_t i = 0; i < scene.spheres.size(); ++i) {
    const int b = model.body_id(scene.sphere_bodies[i]);
    if (b < 0) {
      throw InputError(scene.file, {}, "spheres",
                       "sphere '" + scene.spheres[i].name + "' is on body '" +
                           scene.sphere_bodies[i] + "', which the model does not have");
    }
    bodies.push_back(b);
  }
  return bodies;
}

// The motion per frame, as float32 (and uint8) arrays for the page.
struct Frames {
  long rows = 0, stride = 1, count = 0;
  std::vector<int> moving_points;  // deflection ellipses: their rim point moves on the body
  std::vector<float> time, body_pose, moving, vehicle, activity, force, angles;
  std::vector<uint8_t> moving_on;
  long belt_points = 0;  // path points of all belts, per frame
  std::vector<float> belt_force, belt_strain, belt_path;
};

// Frames: every row, or every stride-th and the last.
Frames frame_rows(const ResultsTable& table, const Model& model,
                  const std::vector<ViewerBelt>& belts, long max_frames, std::vector<long>& rows) {
  Frames fr;
  fr.rows = table.rows();
  fr.stride = (fr.rows + max_frames - 2) / (max_frames - 1);
  for (long r = 0; r < fr.rows; r += fr.stride) rows.push_back(r);
  if (rows.back() != fr.rows - 1) rows.push_back(fr.rows - 1);
  fr.count = static_cast<long>(rows.size());
  for (int p = 0; p < static_cast<int>(model.path_points.size()); ++p)
    if (!model.path_points[p].is_fixed()) fr.moving_points.push_back(p);
  const long nf = fr.count, nm = model.nmuscle(), nmove = fr.moving_points.size();
  fr.time.resize(nf);
  fr.body_pose.resize(nf * model.nbody() * 7);
  fr.moving.resize(nf * nmove * 3);
  fr.moving_on.resize(nf * nmove);
  fr.vehicle.resize(model.root_mode == RootMode::prescribed ? nf * 7 : 0);
  fr.activity.resize(nf * nm);
  fr.force.resize(nf * nm);
  fr.angles.resize(nf * model.njoint_coordinates());
  for (const ViewerBelt& b : belts) fr.belt_points += static_cast<long>(b.points.size() / 3);
  fr.belt_force.resize(nf * belts.size());
  fr.belt_strain.resize(nf * belts.size());
  fr.belt_path.resize(nf * fr.belt_points * 3);
  return fr;
}

// The belts' tension, strain and path points of the sampled rows (columns as they are: the
// path is already in the world frame).
void sample_belts(const ResultsTable& table, const std::vector<ViewerBelt>& belts,
                  const std::vector<long>& rows, Frames& fr) {
  const size_t nbelt = belts.size();
  for (long f = 0; f < fr.count; ++f) {
    const long r = rows[f];
    float* path = fr.belt_path.data() + f * fr.belt_points * 3;  // no &v[i]: empty without belts
    for (size_t i = 0; i < nbelt; ++i) {
      fr.belt_force[f * nbelt + i] = static_cast<float>(table.at(r, belts[i].force));
      fr.belt_strain[f * nbelt + i] = static_cast<float>(table.at(r, belts[i].strain));
      for (const int c : belts[i].points) *path++ = static_cast<float>(table.at(r, c));
    }
  }
}

void put_pose(float* out, const Transform& X) {
  const Eigen::Quaterniond r(X.R);
  const double v[7] = {X.p.x(), X.p.y(), X.p.z(), r.x(), r.y(), r.z(), r.w()};
  for (int k = 0; k < 7; ++k) out[k] = static_cast<float>(v[k]);
}

Frames sample_frames(const ResultsTable& table, const Model& model, const ViewerColumns& col,
                     const std::vector<ViewerBelt>& belts, long max_frames) {
  std::vector<long> rows;
  Frames fr = frame_rows(table, model, belts, max_frames, rows);
  sample_belts(table, belts, rows, fr);
  const int nb = model.nbody(), nm = model.nmuscle(), njc = model.njoint_coordinates();
  const std::vector<int>& moving = fr.moving_points;
  Data data(model);
  Eigen::VectorXd q(model.nq);
  for (long f = 0; f < fr.count; ++f) {
    const long r = rows[f];
    fr.time[f] = static_cast<float>(table.at(r, 0));
    for (int i = 0; i < model.nq; ++i) q[i] = table.at(r, col.q[i]);
    if (!col.root.empty()) {
      const auto at = [&](int k) { return table.at(r, col.root[k]); };
      data.root_pose.p = {at(0), at(1), at(2)};
      data.root_pose.R =
          Eigen::Quaterniond(at(3), at(4), at(5), at(6)).normalized().toRotationMatrix();
      put_pose(&fr.vehicle[f * 7], vehicle_pose(model, data));
    }
    kinematics_position(model, data, q);
    for (int b = 0; b < nb; ++b) put_pose(&fr.body_pose[(f * nb + b) * 7], data.body_pose[b]);
    if (!moving.empty()) {
      muscle_paths(model, data);
      muscle_path_points(model, data);
      for (size_t k = 0; k < moving.size(); ++k) {
        const size_t at = f * moving.size() + k;
        for (int c = 0; c < 3; ++c)
          fr.moving[at * 3 + c] = static_cast<float>(data.path_point_world[moving[k]][c]);
        fr.moving_on[at] = data.path_point_active[moving[k]] ? 1 : 0;
      }
    }
    for (int m = 0; m < nm; ++m) {
      fr.activity[f * nm + m] = static_cast<float>(table.at(r, col.a[m]));
      fr.force[f * nm + m] = static_cast<float>(table.at(r, col.f[m]));
    }
    for (int j = 0; j < njc; ++j)
      fr.angles[f * njc + j] = static_cast<float>(q[model.nq - njc + j] * 180.0 / M_PI);
  }
  return fr;
}

// The page's data: the model's bodies, muscles and path points, the scene's contact geometry,
// the belts and the frames (format allmin-view/1, viewer/src/data.js; the belts and their
// arrays were added to it, so a page without belts reads as before).
json page_data(const ViewerOptions& options, const Model& model, const Scene& scene,
               const std::vector<ViewerBelt>& belts, const Frames& fr) {
  const int njc = model.njoint_coordinates();
  const std::vector<int> sphere_body = sphere_bodies(scene, model);
  json j;
  j["format"] = "allmin-view/1";
  j["title"] = fs::path(options.results).lexically_normal().filename().string();
  j["model_name"] = model.name;
  j["model_file"] = model.source_file;
  j["root_mode"] = std::string(to_string(model.root_mode));
  j["root_body"] = model.root_body;
  j["rows"] = fr.rows;
  j["frames"] = fr.count;
  j["stride"] = fr.stride;
  j["bodies"] = json::array();
  for (int b = 0; b < model.nbody(); ++b) {
    const EllipticCylinder& g = model.body_geometry[b];
    j["bodies"].push_back(
        {{"name", model.body_names[b]},
         {"parent", model.body_parent[b]},
         {"color", json_vec(model.body_color[b])},
         {"com", json_vec(model.body_com[b])},
         {"shape",
          {{"rx", g.r_x}, {"ry", g.r_y}, {"hz", g.h_z}, {"rotation", json_mat(g.rotation)}}}});
  }
  j["muscles"] = json::array();
  for (int m = 0; m < model.nmuscle(); ++m) {
    j["muscles"].push_back({{"name", model.muscle_names[m]},
                            {"F_max", model.muscle_params[m].F_max},
                            {"first", model.muscle_pathadr[m]},
                            {"count", model.muscle_pathnum[m]}});
  }
  j["path_points"] = json::array();
  for (const PathPoint& p : model.path_points)
    j["path_points"].push_back({{"body", p.body}, {"point", json_vec(p.center)}});
  j["moving_points"] = fr.moving_points;
  j["dofs"] = std::vector<std::string>(model.dof_names.end() - njc, model.dof_names.end());
  j["planes"] = json::array();
  for (const ContactPlane& p : scene.planes) j["planes"].push_back(plane_json(p));
  j["spheres"] = json::array();
  for (size_t i = 0; i < scene.spheres.size(); ++i)
    j["spheres"].push_back(sphere_json(scene.spheres[i], sphere_body[i], scene.spheres[i].radii));
  j["belts"] = json::array();
  long first = 0;
  for (const ViewerBelt& b : belts) {
    const long count = static_cast<long>(b.points.size() / 3);
    j["belts"].push_back({{"name", b.name}, {"first", first}, {"count", count}});
    first += count;
  }
  j["arrays"] = {{"time", base64(fr.time)},
                 {"body_pose", base64(fr.body_pose)},
                 {"moving", base64(fr.moving)},
                 {"moving_on", base64(fr.moving_on)},
                 {"vehicle", base64(fr.vehicle)},
                 {"activity", base64(fr.activity)},
                 {"force", base64(fr.force)},
                 {"angles", base64(fr.angles)},
                 {"belt_force", base64(fr.belt_force)},
                 {"belt_strain", base64(fr.belt_strain)},
                 {"belt_path", base64(fr.belt_path)}};
  return j;
}

}  // namespace

std::string default_viewer_assets_dir() {
  if (const char* dir = std::getenv("ALLMIN_VIEWER_DIR"); dir && *dir) return dir;
  return ALLMIN_VIEWER_BUILD_DIR;
}

ViewerReport write_viewer(const ViewerOptions& options) {
  if (options.max_frames < 2) throw std::runtime_error("--max-frames must be at least 2");
  const ResultsFolder folder = read_results_folder(options.results);
  const Model model = scene_model(folder.scene, options.model);
  const ViewerColumns columns = viewer_columns(folder.table, model);
  const std::vector<ViewerBelt> belts = viewer_belts(folder.table);
  const Frames frames = sample_frames(folder.table, model, columns, belts, options.max_frames);
  const json j = page_data(options, model, folder.scene, belts, frames);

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
  write_file(report.file, page);  // io/output_file.hpp: all at once, every write checked
  report.rows = frames.rows;
  report.frames = frames.count;
  report.stride = frames.stride;
  report.bytes = page.size();
  return report;
}

}  // namespace allmin
