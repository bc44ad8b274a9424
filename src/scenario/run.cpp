#include "scenario/run.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <stdexcept>

#include "multibody/dynamics.hpp"
#include "multibody/root_motion.hpp"
#include "muscles/muscle_path.hpp"
#include "simulation/simulation.hpp"

namespace allmin {
namespace {

namespace fs = std::filesystem;

std::string pair_name(const ContactModel& c, int i) {
  const ContactPair& p = c.pairs[i];
  return c.spheres[p.sphere].name + "-" + c.planes[p.plane].name;
}

// OpenSim 4 storage of the states (version=1, inDegrees=no), named as OpenSim 4 state
// variables: /jointset/<joint>/<dof>/value and /speed for every joint DoF (a free root's
// coordinates are left out), /forceset/<muscle>/activation and /fiber_length.
// One row of `precision` significant digits (as printf's %.*g) between `separator`s:
// std::to_chars formats several times faster than an ostream, which was a sixth of a braking
// run's instructions in results.csv and, before it used this too, 6 % in states.sto.
template <class Values>
void write_row(std::ofstream& out, const Values& values, int precision, std::string& line,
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
  out << line;
}

void write_opensim_states(const Model& model, const fs::path& file, const std::vector<double>& rows,
                          long nrows) {
  std::ofstream sto(file);
  if (!sto) throw std::runtime_error(file.string() + ": cannot write");
  const long ncols = 1 + 2 * (model.nv - model.root_nv()) + 2 * model.nmuscle();
  sto << "states\nversion=1\nnRows=" << nrows << "\nnColumns=" << ncols
      << "\ninDegrees=no\nendheader\ntime";
  for (int d = model.root_nv(); d < model.nv; ++d) {
    const std::string base =
        "/jointset/" + model.joint_names[model.dof_joint[d]] + "/" + model.dof_names[d];
    sto << "\t" << base << "/value\t" << base << "/speed";
  }
  for (const auto& name : model.muscle_names) {
    sto << "\t/forceset/" << name << "/activation\t/forceset/" << name << "/fiber_length";
  }
  sto << "\n";
  std::string line;
  for (size_t start = 0; start + ncols <= rows.size(); start += ncols) {
    write_row(sto, std::span<const double>(rows.data() + start, ncols), 12, line, '\t');
  }
}

// The knot times of every piecewise-linear input: stimulation, vehicle motion, loads.
std::vector<double> input_breakpoints(const Scenario& scenario) {
  std::vector<double> times;
  const auto add = [&times](const std::vector<double>& knots) {
    times.insert(times.end(), knots.begin(), knots.end());
  };
  for (const PiecewiseLinear<double>& u : scenario.stimulation) add(u.times());
  if (scenario.root_motion) add(scenario.vehicle_motion.times);
  for (const PrescribedLoad& load : scenario.loads) {
    add(load.force.times());
    add(load.torque.times());
  }
  return times;
}

// The progress bar on a terminal: [#####.....]  45 %  0.225 / 0.500 s.
void show_progress(std::ostream& out, double t, double duration) {
  constexpr int kWidth = 30;
  const double fraction = std::clamp(t / duration, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth + 0.5);
  out << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
      << std::setw(3) << static_cast<int>(fraction * 100 + 0.5) << " %  " << std::fixed
      << std::setprecision(3) << t << " / " << duration << " s" << std::defaultfloat << std::flush;
}

// What a viewer needs besides the rows and the model file: the root placement (a scenario may
// override the model's) and the contact geometry, which lives in the scenario.
void write_scene(const Model& model, const Scenario& scenario, const fs::path& file) {
  const auto vec = [](const Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  const auto mat = [](const Mat3& m) {
    std::vector<double> rows;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rows.push_back(m(r, c));
    return rows;
  };
  nlohmann::json j;
  j["format"] = "allmin-scene/1";
  j["model"] = fs::absolute(scenario.model_file).lexically_normal().string();
  j["model_name"] = model.name;
  j["root"] = {{"mode", std::string(to_string(model.root_mode))},
               {"body", model.body_names[model.root_body]},
               {"position", vec(model.root_position)},
               {"rotation", mat(model.root_rotation)}};
  j["planes"] = nlohmann::json::array();
  for (const ContactPlane& p : scenario.contacts.planes) {
    j["planes"].push_back({{"name", p.name},
                           {"point", vec(p.point)},
                           {"normal", vec(p.normal)},
                           {"frame", p.frame == PlaneFrame::vehicle ? "vehicle" : "world"}});
  }
  j["spheres"] = nlohmann::json::array();
  for (const ContactSphere& s : scenario.contacts.spheres) {
    const Vec3 radii = s.ellipsoid() ? s.radii : Vec3::Constant(s.radius);
    j["spheres"].push_back({{"name", s.name},
                            {"body", model.body_names[s.body]},
                            {"center", vec(s.center)},
                            {"radii", vec(radii)},
                            {"rotation", mat(s.rotation)}});
  }
  j["pairs"] = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(scenario.contacts.pairs.size()); ++i)
    j["pairs"].push_back(pair_name(scenario.contacts, i));
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << j.dump(2) << "\n";
}

}  // namespace

RunSummary run_scenario(const Model& model, const Scenario& scenario, const std::string& out_dir,
                        std::ostream* progress, RunTable* table,
                        const std::function<void(Simulation&)>& prepare) {
  const bool files = !out_dir.empty();
  std::ofstream csv, paths_csv;
  if (files) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) {
      throw std::runtime_error(out_dir + ": cannot create the results folder: " + ec.message());
    }
    csv.open(fs::path(out_dir) / "results.csv");
    if (!csv) throw std::runtime_error(out_dir + "/results.csv: cannot write");
    csv << std::setprecision(12);
    if (scenario.write_paths) {
      paths_csv.open(fs::path(out_dir) / "paths.csv");
      if (!paths_csv) throw std::runtime_error(out_dir + "/paths.csv: cannot write");
      paths_csv << std::setprecision(9);
    }
  }

  Environment environment;
  environment.muscles = scenario.muscles;
  environment.joint_limits = scenario.joint_limits;
  environment.contacts = scenario.contacts;
  if (scenario.root_motion)
    environment.root_motion.emplace(scenario.vehicle_motion, model.root_rotation,
                                    model.root_position);
  environment.loads = scenario.loads;
  environment.controllers = scenario.controllers;
  environment.integrator = scenario.integrator;
  Simulation sim(model, std::move(environment));
  sim.set_stimulation_schedule([&scenario](double t, Eigen::VectorXd& u) {
    for (size_t m = 0; m < scenario.stimulation.size(); ++m)
      u[m] = scenario.stimulation[m].value(t);
  });
  sim.set_breakpoints(input_breakpoints(scenario));
  const bool controlled = !scenario.controllers.empty();
  std::vector<EquilibriumStatus> statuses;
  const Eigen::VectorXd y0 = sim.rest_state(scenario.initial_q, scenario.initial_gamma, &statuses);
  for (int m = 0; m < model.nmuscle(); ++m) {
    if (statuses[m] != EquilibriumStatus::ok) {
      throw std::runtime_error(scenario.file + ": initial: muscle '" + model.muscle_names[m] +
                               "' has no static equilibrium in the initial posture (" +
                               std::string(to_string(statuses[m])) + ")");
    }
  }
  const StateLayout& layout = sim.layout();
  const int npair = static_cast<int>(scenario.contacts.pairs.size());
  const bool vehicle_frame = model.root_mode == RootMode::prescribed;

  // Columns.
  std::vector<std::string> columns{"time"};
  for (int i = 0; i < model.nq; ++i) columns.push_back(state_name(model, layout.q + i));
  for (int d = 0; d < model.nv; ++d) columns.push_back("qd/" + model.dof_names[d]);
  for (const char* prefix : {"a/", "gamma/", "lce/", "f/"})
    for (const auto& name : model.muscle_names) columns.push_back(prefix + name);
  if (controlled)
    for (const auto& name : model.muscle_names) columns.push_back("u/" + name);
  for (int i = 0; i < npair; ++i)
    for (const char* c : {"/fx", "/fy", "/fz", "/fn"})
      columns.push_back("contact/" + pair_name(scenario.contacts, i) + c);
  for (const TrackedPoint& p : scenario.points)
    for (const char* c : {".x", ".y", ".z"}) columns.push_back("point/" + p.name + c);
  // A prescribed root's pose is not in q; the viewer needs it to place the body.
  if (vehicle_frame)
    for (const char* c : {".x", ".y", ".z", ".qw", ".qx", ".qy", ".qz"})
      columns.push_back("root/" + model.body_names[model.root_body] + c);
  columns.push_back("energy/kinetic");
  columns.push_back("energy/potential");
  std::vector<std::string> path_columns;
  if (scenario.write_paths) {
    path_columns.push_back("time");
    for (int m = 0; m < model.nmuscle(); ++m)
      for (int k = 0; k < model.muscle_pathnum[m]; ++k)
        for (const char* c : {".x", ".y", ".z", ".on"}) {
          std::ostringstream name;
          name << "path/" << model.muscle_names[m] << "/" << k << c;
          path_columns.push_back(name.str());
        }
  }
  const auto write_header = [](std::ofstream& out, const std::vector<std::string>& names) {
    for (size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
    out << "\n";
  };
  if (files) {
    write_header(csv, columns);
    if (scenario.write_paths) write_header(paths_csv, path_columns);
  }
  if (table) {
    table->columns = columns;
    table->path_columns = path_columns;
    table->values.clear();
    table->path_values.clear();
  }

  Data output_data(model);  // energies and path points, apart from the simulation's workspace
  RunSummary summary;
  summary.point_frame = vehicle_frame ? "vehicle" : "world";
  for (const TrackedPoint& p : scenario.points) summary.excursions.push_back({p.name});
  std::vector<Vec3> initial_points;
  std::vector<double> row(columns.size()), path_row(path_columns.size());
  std::string line;  // one formatted CSV row, reused
  // The OpenSim states (written after the run, when the row count is known).
  std::vector<double> sto_rows;
  const auto record = [&](double t) {
    const Eigen::VectorXd& y = sim.state();
    const Data& d = sim.data();
    size_t c = 0;
    row[c++] = t;
    for (int i = 0; i < model.nq + model.nv; ++i) row[c++] = y[i];
    for (int m = 0; m < model.nmuscle(); ++m) row[c++] = d.muscle_activity[m];
    for (int m = 0; m < model.nmuscle(); ++m) row[c++] = y[layout.gamma + m];
    for (int m = 0; m < model.nmuscle(); ++m) row[c++] = y[layout.lce + m];
    for (int m = 0; m < model.nmuscle(); ++m) {
      row[c++] = d.muscle_force[m];
      if (d.muscle_force[m] > summary.peak_muscle_force) {
        summary.peak_muscle_force = d.muscle_force[m];
        summary.peak_muscle = model.muscle_names[m];
      }
    }
    if (controlled)
      for (int m = 0; m < model.nmuscle(); ++m) row[c++] = d.muscle_excitation[m];
    const ContactData& contact = sim.contact_data();
    for (int i = 0; i < npair; ++i) {
      for (int k = 0; k < 3; ++k) row[c++] = contact.force[i][k];
      row[c++] = contact.normal_force[i];
      if (contact.normal_force[i] > summary.peak_contact_force) {
        summary.peak_contact_force = contact.normal_force[i];
        summary.peak_contact = pair_name(scenario.contacts, i);
      }
    }
    for (size_t i = 0; i < scenario.points.size(); ++i) {
      const TrackedPoint& p = scenario.points[i];
      Vec3 x = d.body_pose[p.body].apply(p.point);
      if (vehicle_frame) {
        const Transform v = vehicle_pose(model, d);
        x = v.R.transpose() * (x - v.p);
      }
      if (initial_points.size() <= i) initial_points.push_back(x);
      PointExcursion& e = summary.excursions[i];
      const Vec3 dx = x - initial_points[i];
      e.min_displacement = e.min_displacement.cwiseMin(dx);
      e.max_displacement = e.max_displacement.cwiseMax(dx);
      e.max_distance = std::max(e.max_distance, dx.norm());
      for (int k = 0; k < 3; ++k) row[c++] = x[k];
    }
    if (vehicle_frame) {
      const Eigen::Quaterniond rotation(d.root_pose.R);
      for (int k = 0; k < 3; ++k) row[c++] = d.root_pose.p[k];
      for (const double v : {rotation.w(), rotation.x(), rotation.y(), rotation.z()}) row[c++] = v;
    }
    output_data.root_pose = d.root_pose;
    output_data.root_velocity = d.root_velocity;
    const Energy e = energy(model, output_data, y.head(model.nq), y.segment(layout.qd, model.nv));
    row[c++] = e.kinetic;
    row[c++] = e.potential;
    if (files) {
      write_row(csv, row, 12, line);
    }
    if (table) table->values.insert(table->values.end(), row.begin(), row.end());
    if (scenario.write_paths) {
      muscle_path_points(model, sim.data());
      size_t k = 0;
      path_row[k++] = t;
      for (int m = 0; m < model.nmuscle(); ++m)
        for (int j = 0; j < model.muscle_pathnum[m]; ++j) {
          const int point = model.muscle_pathadr[m] + j;
          for (int a = 0; a < 3; ++a) path_row[k++] = d.path_point_world[point][a];
          path_row[k++] = d.path_point_active[point] ? 1 : 0;
        }
      if (files) {
        write_row(paths_csv, path_row, 9, line);
      }
      if (table) {
        table->path_values.insert(table->path_values.end(), path_row.begin(), path_row.end());
      }
    }
    ++summary.rows;
    sto_rows.push_back(t);
    for (int dof = model.root_nv(); dof < model.nv; ++dof) {
      sto_rows.push_back(y[model.nq - model.nv + dof]);
      sto_rows.push_back(y[layout.qd + dof]);
    }
    for (int m = 0; m < model.nmuscle(); ++m) {
      sto_rows.push_back(d.muscle_activity[m]);
      sto_rows.push_back(y[layout.lce + m]);
    }
  };

  if (prepare) prepare(sim);
  const auto start = std::chrono::steady_clock::now();
  sim.reset(0, y0);
  // Rows at k / rate and always one at the end, also when the duration is not a multiple of
  // the output interval (or shorter than it); the 1e-9 absorbs round-off in duration * rate.
  const long intervals =
      std::max(1L, static_cast<long>(std::ceil(scenario.duration * scenario.output_rate - 1e-9)));
  record(0);
  try {
    for (long k = 1; k <= intervals; ++k) {
      const double t = std::min(scenario.duration, static_cast<double>(k) / scenario.output_rate);
      sim.advance_to(t);
      record(t);
      if (progress && (k % 5 == 0 || k == intervals))
        show_progress(*progress, t, scenario.duration);
    }
    summary.complete = true;
  } catch (const IntegrationError& e) {
    summary.error = e.what();
  }
  if (progress) *progress << "\n";
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.simulated_time = sim.time();
  summary.real_time_factor = summary.wall_time > 0 ? summary.simulated_time / summary.wall_time : 0;
  const IntegratorStats stats = sim.stats();
  summary.steps = stats.steps;
  summary.rhs_evaluations = stats.rhs_evaluations;
  summary.friction_switches = stats.events;
  if (!files) return summary;
  csv.close();
  if (scenario.write_paths) paths_csv.close();

  write_opensim_states(model, fs::path(out_dir) / "states.sto", sto_rows, summary.rows);

  nlohmann::json j;
  j["scenario"] = scenario.file;
  j["model"] = scenario.model_file;
  j["integrator"] = std::string(to_string(scenario.integrator.kind));
  j["complete"] = summary.complete;
  if (!summary.complete) j["error"] = summary.error;
  j["simulated_time"] = summary.simulated_time;
  j["wall_time"] = summary.wall_time;
  j["real_time_factor"] = summary.real_time_factor;
  j["steps"] = summary.steps;
  j["rhs_evaluations"] = summary.rhs_evaluations;
  if (npair > 0) j["friction_switches"] = summary.friction_switches;
  j["rows"] = summary.rows;
  j["peak_muscle_force"] = {{"muscle", summary.peak_muscle}, {"force", summary.peak_muscle_force}};
  if (npair > 0) {
    j["peak_contact_force"] = {{"pair", summary.peak_contact},
                               {"normal_force", summary.peak_contact_force}};
  }
  for (const PointExcursion& e : summary.excursions) {
    const auto vec = [](const Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
    j["points"][e.name] = {{"frame", summary.point_frame},
                           {"min_displacement", vec(e.min_displacement)},
                           {"max_displacement", vec(e.max_displacement)},
                           {"max_distance", e.max_distance}};
  }
  std::ofstream(fs::path(out_dir) / "summary.json") << j.dump(2) << "\n";
  write_scene(model, scenario, fs::path(out_dir) / "scene.json");
  return summary;
}

}  // namespace allmin
