#include "scenario/run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "multibody/dynamics.hpp"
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
  sto << "\n" << std::setprecision(12);
  for (size_t i = 0; i < rows.size(); ++i) {
    sto << rows[i] << ((i + 1) % static_cast<size_t>(ncols) == 0 ? "\n" : "\t");
  }
}

}  // namespace

RunSummary run_scenario(const Model& model, const Scenario& scenario, const std::string& out_dir,
                        std::ostream* progress) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the results folder: " + ec.message());
  std::ofstream csv(fs::path(out_dir) / "results.csv");
  if (!csv) throw std::runtime_error(out_dir + "/results.csv: cannot write");
  csv << std::setprecision(12);

  RhsOptions options;
  options.muscles = scenario.muscles;
  options.joint_limits = scenario.joint_limits;
  Simulation sim(model, scenario.integrator, options, scenario.contacts);
  sim.set_stimulation_schedule([&scenario](double t, Eigen::VectorXd& u) {
    for (size_t m = 0; m < scenario.stimulation.size(); ++m)
      u[m] = scenario.stimulation[m].value(t);
  });
  for (const ControllerSpec& spec : scenario.controllers) sim.add_controller(make_controller(spec));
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

  // Header.
  csv << "time";
  for (int i = 0; i < model.nq; ++i) csv << "," << state_name(model, layout.q + i);
  for (int d = 0; d < model.nv; ++d) csv << ",qd/" << model.dof_names[d];
  for (const char* prefix : {"a/", "gamma/", "lce/", "f/"})
    for (const auto& name : model.muscle_names) csv << "," << prefix << name;
  if (controlled)
    for (const auto& name : model.muscle_names) csv << ",u/" << name;
  for (int i = 0; i < npair; ++i)
    for (const char* c : {"fx", "fy", "fz", "fn"})
      csv << ",contact/" << pair_name(scenario.contacts, i) << "/" << c;
  csv << ",energy/kinetic,energy/potential\n";

  Data energy_data(model);
  RunSummary summary;
  // The OpenSim states (written after the run, when the row count is known).
  std::vector<double> sto_rows;
  const auto write_row = [&](double t) {
    const Eigen::VectorXd& y = sim.state();
    const Data& d = sim.data();
    csv << t;
    for (int i = 0; i < model.nq + model.nv; ++i) csv << "," << y[i];
    for (int m = 0; m < model.nmuscle(); ++m) csv << "," << d.muscle_activity[m];
    for (int m = 0; m < model.nmuscle(); ++m) csv << "," << y[layout.gamma + m];
    for (int m = 0; m < model.nmuscle(); ++m) csv << "," << y[layout.lce + m];
    for (int m = 0; m < model.nmuscle(); ++m) {
      csv << "," << d.muscle_force[m];
      if (d.muscle_force[m] > summary.peak_muscle_force) {
        summary.peak_muscle_force = d.muscle_force[m];
        summary.peak_muscle = model.muscle_names[m];
      }
    }
    if (controlled)
      for (int m = 0; m < model.nmuscle(); ++m) csv << "," << d.muscle_excitation[m];
    const ContactData& c = sim.contact_data();
    for (int i = 0; i < npair; ++i) {
      csv << "," << c.force[i].x() << "," << c.force[i].y() << "," << c.force[i].z() << ","
          << c.normal_force[i];
    }
    const Energy e = energy(model, energy_data, y.head(model.nq), y.segment(layout.qd, model.nv));
    csv << "," << e.kinetic << "," << e.potential << "\n";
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

  const auto start = std::chrono::steady_clock::now();
  sim.reset(0, y0);
  const long intervals = std::lround(scenario.duration * scenario.output_rate);
  write_row(0);
  try {
    for (long k = 1; k <= intervals; ++k) {
      const double t = std::min(scenario.duration, static_cast<double>(k) / scenario.output_rate);
      sim.advance_to(t);
      write_row(t);
      if (progress && (k % 10 == 0 || k == intervals)) {
        *progress << "\rsimulating " << std::fixed << std::setprecision(3) << t << " / "
                  << scenario.duration << " s" << std::flush;
      }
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
  csv.close();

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
  j["rows"] = summary.rows;
  j["peak_muscle_force"] = {{"muscle", summary.peak_muscle}, {"force", summary.peak_muscle_force}};
  std::ofstream(fs::path(out_dir) / "summary.json") << j.dump(2) << "\n";
  return summary;
}

}  // namespace allmin
