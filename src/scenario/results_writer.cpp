#include "allmin/scenario/results_writer.hpp"

#include "io/geometry_json.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numbers>
#include <span>
#include <stdexcept>

namespace allmin {
namespace {

namespace fs = std::filesystem;

// One row of `precision` significant digits (as printf's %.*g) between `separator`s:
// std::to_chars formats several times faster than an ostream, which was a sixth of a braking
// run's instructions in results.csv and, before it used this too, 6 % in states.sto.
template <class Values>
void write_row(OutputFile& out, const Values& values, int precision, std::string& line,
               char separator = ',') {
  line.clear();
  char buffer[32];
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line += separator;
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, values[i],
                                   std::chars_format::general, precision)
                         .ptr;
    line.append(buffer, end);
  }
  line += '\n';
  out.write(line);
}

void write_header(OutputFile& out, const std::vector<std::string>& names) {
  std::string line;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) line += ',';
    line += names[i];
  }
  line += '\n';
  out.write(line);
}

// OpenSim 4 storage of the states (version=1, inDegrees=no), named as OpenSim 4 state
// variables: /jointset/<joint>/<dof>/value and /speed for every joint DoF (a free root's
// coordinates are left out), /forceset/<muscle>/activation and /fiber_length.
void write_opensim_states(const Model& model, const fs::path& file, const std::vector<double>& rows,
                          long nrows) {
  OutputFile sto(file.string());
  const long ncols = 1 + 2 * (model.nv - model.root_nv()) + 2 * model.nmuscle();
  // Appends, not operator+ chains (GCC 12 warns falsely, -Wrestrict, on some).
  std::string header = "states\nversion=1\nnRows=";
  header.append(std::to_string(nrows)).append("\nnColumns=").append(std::to_string(ncols));
  header.append("\ninDegrees=no\nendheader\ntime");
  for (int d = model.root_nv(); d < model.nv; ++d) {
    std::string base = "/jointset/";
    base.append(model.joint_names[model.dof_joint[d]]).append("/").append(model.dof_names[d]);
    header.append("\t").append(base).append("/value\t").append(base).append("/speed");
  }
  for (const auto& name : model.muscle_names) {
    header.append("\t/forceset/").append(name).append("/activation\t/forceset/");
    header.append(name).append("/fiber_length");
  }
  header += '\n';
  sto.write(header);
  std::string line;
  for (size_t start = 0; start + ncols <= rows.size(); start += ncols) {
    write_row(sto, std::span<const double>(rows.data() + start, ncols), 12, line, '\t');
  }
  sto.commit();
}

// The results columns of the OpenSim states, in their order: time, each joint DoF's value and
// speed, each muscle's activation and fibre length.
std::vector<int> opensim_state_columns(const Model& model, const ResultsSchema& schema) {
  const int q = schema.group("q")->first, qd = schema.group("qd")->first;
  std::vector<int> columns{0};
  for (int dof = model.root_nv(); dof < model.nv; ++dof) {
    columns.push_back(q + model.nq - model.nv + dof);
    columns.push_back(qd + dof);
  }
  if (model.nmuscle() > 0) {
    const int a = schema.group("a")->first, lce = schema.group("lce")->first;
    for (int m = 0; m < model.nmuscle(); ++m) {
      columns.push_back(a + m);
      columns.push_back(lce + m);
    }
  }
  return columns;
}

// What a viewer needs besides the rows and the model file: the root placement (a scenario may
// override the model's) and the contact geometry, which lives in the scenario.
void write_scene(const Model& model, const Scenario& scenario, const fs::path& file) {
  nlohmann::json j;
  j["format"] = "allmin-scene/1";
  j["model"] = fs::absolute(scenario.model_file).lexically_normal().string();
  j["model_name"] = model.name;
  j["root"] = {{"mode", std::string(to_string(model.root_mode))},
               {"body", model.body_names[model.root_body]},
               {"position", json_vec(model.root_position)},
               {"rotation", json_mat(model.root_rotation)}};
  j["planes"] = nlohmann::json::array();
  for (const ContactPlane& p : scenario.contacts.planes) j["planes"].push_back(plane_json(p));
  j["spheres"] = nlohmann::json::array();
  for (const ContactSphere& s : scenario.contacts.spheres) {
    const Vec3 radii = s.ellipsoid() ? s.radii : Vec3::Constant(s.radius);
    j["spheres"].push_back(sphere_json(s, model.body_names[s.body], radii));
  }
  j["pairs"] = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(scenario.contacts.pairs.size()); ++i)
    j["pairs"].push_back(contact_pair_name(scenario.contacts, i));
  write_file(file.string(), j.dump(2) + "\n");
}

// The run diagnostics' warnings (scenario/diagnostics.hpp), in order of first occurrence.
nlohmann::json warnings_json(const std::vector<RunWarning>& warnings) {
  nlohmann::json list = nlohmann::json::array();
  for (const RunWarning& w : warnings) {
    list.push_back({{"time", w.time},
                    {"quantity", w.quantity},
                    {"value", w.value},
                    {"limit", w.limit},
                    {"unit", w.unit},
                    {"hint", w.hint}});
  }
  return list;
}

// The pre-run of initial.settle (simulation/settle.hpp), with the units of its residual.
nlohmann::json settle_json(const RunSummary& summary) {
  const SettleResult& r = summary.settle;
  return {{"converged", r.converged},
          {"time", r.time},
          {"wall_time", r.wall_time},
          {"steps", r.steps},
          {"rhs_evaluations", r.rhs_evaluations},
          {"tolerance", summary.settle_tolerance},
          {"residual",
           {{"max_qd", r.max_qd},
            {"max_qdd", r.max_qdd},
            {"max_dlce_rel", r.max_dlce},
            {"max_dgamma", r.max_dgamma},
            {"units",
             {{"max_qd", "rad/s (m/s for a free root's translation)"},
              {"max_qdd", "rad/s^2 (m/s^2)"},
              {"max_dlce_rel", "1/s (|dl_CE| / l_CEopt)"},
              {"max_dgamma", "1/s"}}}}}};
}

}  // namespace

std::string summary_json(const Scenario& scenario, const RunSummary& summary) {
  const bool contacts = !scenario.contacts.pairs.empty();
  nlohmann::json j;
  j["scenario"] = scenario.file;
  j["model"] = scenario.model_file;
  j["integrator"] = std::string(to_string(scenario.integrator.kind));
  j["complete"] = summary.complete;
  if (!summary.complete) {
    j["error"] = summary.error;
    const RunStopReason& stop = summary.stop;
    nlohmann::json reason = {{"reason", stop.reason}, {"time", stop.time}};
    if (!stop.quantity.empty()) {
      reason["quantity"] = stop.quantity;
      reason["value"] = stop.value;  // NaN and infinities become null
      reason["limit"] = stop.limit;
      reason["unit"] = stop.unit;
    }
    j["stop"] = reason;
  }
  j["simulated_time"] = summary.simulated_time;
  j["wall_time"] = summary.wall_time;
  j["real_time_factor"] = summary.real_time_factor;
  j["steps"] = summary.steps;
  j["rhs_evaluations"] = summary.rhs_evaluations;
  if (contacts) j["friction_switches"] = summary.friction_switches;
  j["rows"] = summary.rows;
  if (summary.settled) j["settle"] = settle_json(summary);
  j["peak_muscle_force"] = {{"muscle", summary.peak_muscle}, {"force", summary.peak_muscle_force}};
  if (contacts) {
    j["peak_contact_force"] = {{"pair", summary.peak_contact},
                               {"normal_force", summary.peak_contact_force}};
  }
  for (const PointExcursion& e : summary.excursions) {
    j["points"][e.name] = {{"frame", summary.point_frame},
                           {"min_displacement", json_vec(e.min_displacement)},
                           {"max_displacement", json_vec(e.max_displacement)},
                           {"max_distance", e.max_distance},
                           {"max_forward_time", e.max_forward_time},
                           {"pitch_deg",
                            {{"min", e.min_pitch * 180 / std::numbers::pi},
                             {"max", e.max_pitch * 180 / std::numbers::pi},
                             {"max_time", e.max_pitch_time}}}};
  }
  for (const BeltPeak& b : summary.belts)
    j["belts"][b.name] = {{"peak_force", b.force}, {"peak_time", b.time}};
  j["warnings"] = warnings_json(summary.warnings);
  return j.dump(2) + "\n";
}

ResultsWriter::ResultsWriter(const std::string& out_dir, bool paths)
    : dir_(out_dir), files_(!out_dir.empty()), paths_(paths) {
  if (!files_) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the results folder: " + ec.message());
  // An earlier run's files go first, summary.json before the others: until this run ends the
  // folder has no summary.json, so a run that is killed leaves none (docs/simulation.md).
  for (const char* name :
       {"summary.json", "results.csv", "paths.csv", "states.sto", "scene.json"}) {
    const fs::path file = dir_ / name;
    if (std::remove(file.c_str()) != 0 && errno != ENOENT)
      throw OutputError(file.string(), std::string("cannot replace: ") + std::strerror(errno));
  }
  csv_.emplace((dir_ / "results.csv").string());
  if (paths_) paths_csv_.emplace((dir_ / "paths.csv").string());
}

void ResultsWriter::begin(const Model& model, const ResultsSchema& schema, RunTable* table,
                          long rows) {
  table_ = table;
  if (files_) {
    write_header(*csv_, schema.columns);
    if (paths_) write_header(*paths_csv_, schema.path_columns);
    sto_columns_ = opensim_state_columns(model, schema);
    sto_rows_.reserve(static_cast<size_t>(rows) * sto_columns_.size());
  }
  if (table_) {
    table_->columns = schema.columns;
    table_->path_columns = schema.path_columns;
    table_->values.clear();
    table_->path_values.clear();
    table_->values.reserve(static_cast<size_t>(rows) * schema.columns.size());
    table_->path_values.reserve(static_cast<size_t>(rows) * schema.path_columns.size());
  }
}

void ResultsWriter::write(const Recorder& recorder) {
  const std::vector<double>& row = recorder.row();
  if (files_) {
    write_row(*csv_, row, 12, line_);
    if (paths_) write_row(*paths_csv_, recorder.path_row(), 9, line_);
    for (const int c : sto_columns_) sto_rows_.push_back(row[c]);
  }
  if (table_) {
    table_->values.insert(table_->values.end(), row.begin(), row.end());
    if (paths_) {
      const std::vector<double>& path = recorder.path_row();
      table_->path_values.insert(table_->path_values.end(), path.begin(), path.end());
    }
  }
}

void ResultsWriter::finish(const Model& model, const Scenario& scenario,
                           const RunSummary& summary) {
  if (!files_) return;
  csv_->commit();
  if (paths_) paths_csv_->commit();
  write_opensim_states(model, dir_ / "states.sto", sto_rows_, summary.rows);
  write_scene(model, scenario, dir_ / "scene.json");
  // Last: a folder with a summary.json holds the whole of the run it describes.
  write_file((dir_ / "summary.json").string(), summary_json(scenario, summary));
}

}  // namespace allmin
