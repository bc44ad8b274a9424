// A results folder written by `allmin simulate` (scenario/run.hpp), read back for the viewer:
// results.csv as a column table and scene.json (model file, root placement, contact geometry).
// Every problem is one InputError (io/input_error.hpp) naming the file, line and column or field.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/model/model.hpp"

namespace allmin {

struct ResultsTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major, rows() x columns.size()
  long rows() const {
    return columns.empty() ? 0 : static_cast<long>(values.size() / columns.size());
  }
  double at(long row, int column) const { return values[row * columns.size() + column]; }
  int column(std::string_view name) const;  // -1 when absent
};

// Reads results.csv (io/csv.hpp): a header of column names, then rows of numbers, all of the
// header's length. A ragged, empty or non-numeric row (e.g. a file cut off mid-write) is an
// error.
ResultsTable read_results_csv(const std::string& file);

struct Scene {
  std::string file;
  std::string model_file;
  RootMode root_mode = RootMode::fixed;
  std::string root_body;
  Vec3 root_position = Vec3::Zero();
  Mat3 root_rotation = Mat3::Identity();
  std::vector<ContactPlane> planes;
  std::vector<std::string> sphere_bodies;  // body names (resolved against the model later)
  std::vector<ContactSphere> spheres;      // body ids unset
  std::vector<std::string> pairs;
};

Scene read_scene_json(const std::string& file);

// The results folder: checks that it exists and holds results.csv and scene.json.
struct ResultsFolder {
  std::string dir;
  ResultsTable table;
  Scene scene;
};
ResultsFolder read_results_folder(const std::string& dir);

}  // namespace allmin
