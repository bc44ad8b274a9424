#include "viewer/results_folder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/model_error.hpp"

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
  throw ModelError(file, {}, "root.mode", "unknown root mode '" + mode + "'");
}

}  // namespace

int ResultsTable::column(std::string_view name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

ResultsTable read_results_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ModelError(file, {}, "", "cannot open the file");
  ResultsTable table;
  table.file = file;
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw ModelError(file, {1, 1}, "header", "the file is empty (no header line)");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) table.columns.push_back(name);
  }
  if (table.columns.empty() || table.columns[0] != "time")
    throw ModelError(file, {1, 1}, "header", "the first column must be 'time'");
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    size_t start = 0;
    size_t count = 0;
    while (start <= line.size()) {
      const size_t end = std::min(line.find(',', start), line.size());
      const std::string field = line.substr(start, end - start);
      const int col = static_cast<int>(start) + 1;
      if (count >= table.columns.size()) {
        throw ModelError(file, {line_number, col}, "",
                         "more fields than the header's " + std::to_string(table.columns.size()));
      }
      // The last field of a short row, whatever it holds (nothing after a comma, "-", "1e"), is
      // where the row was cut off: reported as such below.
      if (end == line.size() && count + 1 < table.columns.size()) break;
      char* parse_end = nullptr;
      const double v = std::strtod(field.c_str(), &parse_end);
      if (field.empty() || *parse_end != '\0' || !std::isfinite(v)) {
        throw ModelError(file, {line_number, col}, table.columns[count],
                         "'" + field + "' is not a finite number");
      }
      table.values.push_back(v);
      ++count;
      start = end + 1;
    }
    if (count != table.columns.size()) {
      std::ostringstream message;
      message << "the row has " << count << " of the header's " << table.columns.size()
              << " fields (is the file cut off?)";
      throw ModelError(file, {line_number, static_cast<int>(line.size()) + 1}, "", message.str());
    }
  }
  if (table.rows() == 0) throw ModelError(file, {2, 1}, "", "no rows after the header");
  return table;
}

Scene read_scene_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ModelError(file, {}, "", "cannot open the file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ModelError(file, {}, "", std::string("not valid JSON: ") + e.what());
  }
  Scene scene;
  scene.file = file;
  std::string field;
  try {
    field = "format";
    if (j.at("format").get<std::string>() != "allmin-scene/1")
      throw ModelError(file, {}, field, "expected 'allmin-scene/1'");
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
    throw ModelError(file, {}, field, std::string("missing or malformed: ") + e.what());
  }
  return scene;
}

ResultsFolder read_results_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw ModelError(dir, {}, "", "no such results folder (write one with 'allmin simulate')");
  ResultsFolder folder;
  folder.dir = dir;
  const fs::path csv = fs::path(dir) / "results.csv";
  const fs::path scene = fs::path(dir) / "scene.json";
  for (const fs::path& f : {csv, scene}) {
    if (!fs::exists(f, ec)) {
      throw ModelError(f.string(), {}, "",
                       "missing: not a complete results folder of 'allmin simulate'");
    }
  }
  folder.table = read_results_csv(csv.string());
  folder.scene = read_scene_json(scene.string());
  return folder;
}

}  // namespace allmin
