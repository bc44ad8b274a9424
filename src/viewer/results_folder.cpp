#include "viewer/results_folder.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "allmin/io/csv.hpp"
#include "allmin/io/input_error.hpp"

namespace allmin {
namespace {

namespace fs = std::filesystem;

Vec3 json_vec3(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

Mat3 json_mat3(const nlohmann::json& j) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j.at(3 * r + c).get<double>();
  return m;
}

RootMode root_mode_from(const std::string& file, const std::string& mode) {
  if (mode == "fixed") return RootMode::fixed;
  if (mode == "prescribed") return RootMode::prescribed;
  if (mode == "free") return RootMode::free;
  throw InputError(file, {}, "root.mode", "unknown root mode '" + mode + "'");
}

}  // namespace

int ResultsTable::column(std::string_view name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

ResultsTable read_results_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, {}, "", "cannot open the file");
  ResultsTable table;
  table.file = file;
  CsvReader csv(in, file);
  table.columns = csv.read_header("starting with 'time'");
  if (table.columns[0] != "time") csv.fail(0, "header", "the first column must be 'time'");
  while (csv.next_row()) {
    // A row of another length is where a run was cut off mid-write (or a damaged file).
    csv.require_header_length(" (is the file cut off?)");
    for (size_t c = 0; c < table.columns.size(); ++c)
      table.values.push_back(csv.number(c, table.columns[c]));
  }
  if (table.rows() == 0) csv.fail_line("no rows after the header");
  return table;
}

Scene read_scene_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, {}, "", "cannot open the file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, {}, "", std::string("not valid JSON: ") + e.what());
  }
  Scene scene;
  scene.file = file;
  std::string field;
  try {
    field = "format";
    if (j.at("format").get<std::string>() != "allmin-scene/1")
      throw InputError(file, {}, field, "expected 'allmin-scene/1'");
    field = "model";
    scene.model_file = j.at("model").get<std::string>();
    field = "root";
    const nlohmann::json& root = j.at("root");
    scene.root_mode = root_mode_from(file, root.at("mode").get<std::string>());
    scene.root_body = root.at("body").get<std::string>();
    scene.root_position = json_vec3(root.at("position"));
    scene.root_rotation = json_mat3(root.at("rotation"));
    field = "planes";
    for (const nlohmann::json& p : j.at("planes")) {
      ContactPlane plane;
      plane.name = p.at("name").get<std::string>();
      plane.point = json_vec3(p.at("point"));
      plane.normal = json_vec3(p.at("normal"));
      plane.frame =
          p.at("frame").get<std::string>() == "vehicle" ? PlaneFrame::vehicle : PlaneFrame::world;
      scene.planes.push_back(plane);
    }
    field = "spheres";
    for (const nlohmann::json& s : j.at("spheres")) {
      ContactSphere sphere;
      sphere.name = s.at("name").get<std::string>();
      sphere.center = json_vec3(s.at("center"));
      sphere.radii = json_vec3(s.at("radii"));
      sphere.rotation = json_mat3(s.at("rotation"));
      scene.sphere_bodies.push_back(s.at("body").get<std::string>());
      scene.spheres.push_back(sphere);
    }
    field = "pairs";
    for (const nlohmann::json& p : j.at("pairs")) scene.pairs.push_back(p.get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, {}, field, std::string("missing or malformed: ") + e.what());
  }
  return scene;
}

ResultsFolder read_results_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir, {}, "", "no such results folder (write one with 'allmin simulate')");
  ResultsFolder folder;
  folder.dir = dir;
  const fs::path csv = fs::path(dir) / "results.csv";
  const fs::path scene = fs::path(dir) / "scene.json";
  for (const fs::path& f : {csv, scene}) {
    if (!fs::exists(f, ec)) {
      throw InputError(f.string(), {}, "",
                       "missing: not a complete results folder of 'allmin simulate'");
    }
  }
  folder.table = read_results_csv(csv.string());
  folder.scene = read_scene_json(scene.string());
  return folder;
}

}  // namespace allmin
