#include "allmin/scenario/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "allmin/scenario/diagnostics.hpp"
#include "allmin/scenario/recorder.hpp"
#include "allmin/scenario/results_schema.hpp"
#include "allmin/scenario/results_writer.hpp"
#include "allmin/simulation/simulation.hpp"

namespace allmin {
namespace {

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

}  // namespace

void configure_scenario_inputs(Simulation& sim, const Scenario& scenario) {
  sim.set_stimulation_schedule([&scenario](double t, Eigen::VectorXd& u) {
    for (size_t m = 0; m < scenario.stimulation.size(); ++m)
      u[m] = scenario.stimulation[m].value(t);
  });
  sim.set_breakpoints(input_breakpoints(scenario));
}

namespace {

// The rest state of the initial posture; every muscle must have a static equilibrium there.
Eigen::VectorXd initial_state(Simulation& sim, const Model& model, const Scenario& scenario) {
  std::vector<EquilibriumStatus> statuses;
  Eigen::VectorXd y0 = sim.rest_state(scenario.initial_q, scenario.initial_gamma, &statuses);
  for (int m = 0; m < model.nmuscle(); ++m) {
    if (statuses[m] != EquilibriumStatus::ok) {
      throw std::runtime_error(scenario.file + ": initial: muscle '" + model.muscle_names[m] +
                               "' has no static equilibrium in the initial posture (" +
                               std::string(to_string(statuses[m])) + ")");
    }
  }
  return y0;
}

// The run diagnostics on the simulation's accepted steps, where it already follows them (for
// delayed controllers): a step observer would otherwise switch the integrator to single steps,
// which changes the results at a located stick-slip switch (standing: by 4e-4 relative) and
// costs an interpolation per step; then the output times alone are checked. A `prepare` that
// sets its own observer replaces this one. A non-finite state stops the run as an integration
// failure.
void watch_steps(Simulation& sim, RunDiagnostics& diagnostics) {
  if (!sim.controllers().needs_accepted_steps()) return;
  sim.set_step_observer([&diagnostics](double t, const double* y) {
    if (diagnostics.check_state(t, y) >= 0) throw IntegrationError(t, diagnostics.stop_reason());
  });
}

// The warnings' lines of the last output interval to stderr, on a line of their own below
// the progress bar if there is one.
void flush_warnings(std::ostringstream& pending, std::ostream* progress) {
  if (pending.tellp() <= 0) return;
  if (progress) *progress << "\r" << std::string(60, ' ') << "\r";
  std::cerr << pending.str() << std::flush;
  pending.str({});
}

// initial.settle: y0 settled before t = 0 with the stimulation at t = 0 held, or the error
// naming the key (with the residual) when the pre-run does not converge.
Eigen::VectorXd settled_state(const Simulation& sim, const Model& model, const Scenario& scenario,
                              const Eigen::VectorXd& y0, SettleResult& out) {
  Eigen::VectorXd u0(model.nmuscle());
  for (int m = 0; m < model.nmuscle(); ++m) u0[m] = scenario.stimulation[m].value(0);
  const SettleSettings& settings = scenario.settle.settings;
  out = settle(model, sim.environment(), y0, u0, settings);
  if (!out.converged) {
    std::ostringstream text;
    text << std::setprecision(3) << "did not converge within max_time = " << settings.max_time
         << " s: max |qd| = " << out.max_qd << " rad/s, max |qdd| = " << out.max_qdd
         << " rad/s^2, max |dl_CE|/l_CEopt = " << out.max_dlce
         << " 1/s, max |dgamma| = " << out.max_dgamma << " 1/s (tolerance " << settings.tolerance
         << " 1/s; qdd: " << settings.damping * settings.tolerance << " rad/s^2)";
    throw ModelError(scenario.file, scenario.settle.loc, "initial.settle", text.str());
  }
  return out.y;
}

}  // namespace

Environment scenario_environment(const Model& model, const Scenario& scenario) {
  Environment environment;
  environment.muscles = scenario.muscles;
  environment.joint_limits = scenario.joint_limits;
  environment.contacts = scenario.contacts;
  environment.belts = scenario.belts;
  if (scenario.root_motion) {
    environment.root_motion.emplace(scenario.vehicle_motion, model.root_rotation,
                                    model.root_position);
  }
  environment.loads = scenario.loads;
  environment.controllers = scenario.controllers;
  environment.integrator = scenario.integrator;
  return environment;
}

namespace {

// What stopped an incomplete run: a value (the diagnostics), a limit, or the solver.
RunStopReason stop_reason(const RunDiagnostics& diagnostics, const Simulation& sim, double time) {
  RunStopReason stop;
  stop.time = time;
  if (diagnostics.stopped()) {
    const RunStop& s = diagnostics.stop();
    stop.reason = s.non_finite ? "non_finite" : "runaway";
    stop.time = s.time;
    stop.quantity = diagnostics.stop_quantity();
    stop.unit = diagnostics.stop_unit();
    stop.value = s.value;
    stop.limit = s.limit;
  } else if (sim.limit_reached() == Simulation::Limit::max_steps) {
    stop.reason = "max_steps";
  } else if (sim.limit_reached() == Simulation::Limit::deadline) {
    stop.reason = "max_wall";
  } else {
    stop.reason = "integration_failure";
  }
  return stop;
}

}  // namespace

RunSummary run_scenario(const Model& model, const Scenario& scenario, const std::string& out_dir,
                        std::ostream* progress, RunTable* table,
                        const std::function<void(Simulation&)>& prepare, const RunLimits& limits) {
  ResultsWriter writer(out_dir, scenario.write_paths);
  Simulation sim(model, scenario_environment(model, scenario));
  configure_scenario_inputs(sim, scenario);
  SettleResult settled;
  const Eigen::VectorXd y0 = scenario_initial_state(sim, model, scenario, &settled);

  // Rows at k / rate and always one at the end, also when the duration is not a multiple of
  // the output interval (or shorter than it); the 1e-9 absorbs round-off in duration * rate.
  const long intervals =
      std::max(1L, static_cast<long>(std::ceil(scenario.duration * scenario.output_rate - 1e-9)));
  const ResultsSchema schema = results_schema(model, scenario);
  writer.begin(model, schema, table, intervals + 1);
  Recorder recorder(model, scenario, schema);
  SummaryAccumulator accumulator(model, scenario);
  std::ostringstream pending_warnings;
  RunDiagnostics diagnostics(model, scenario, &pending_warnings);
  // The checks first: a row with a non-finite or runaway value is not written (false).
  const auto record = [&](double t) {
    diagnostics.check_state(t, sim.state().data());
    diagnostics.check_forces(t, sim.data(), sim.contact_data());
    for (size_t b = 0; b < scenario.belts.belts.size(); ++b)
      diagnostics.check_belt_force(t, scenario.belts.belts[b].name,
                                   sim.workspace().belt.tension[b]);
    flush_warnings(pending_warnings, progress);
    if (diagnostics.stopped()) return false;
    recorder.record(t, sim);
    accumulator.add(t, sim.data(), sim.contact_data(), sim.workspace().belt, recorder.points());
    writer.write(recorder);
    return true;
  };

  watch_steps(sim, diagnostics);
  if (prepare) prepare(sim);
  const auto start = std::chrono::steady_clock::now();
  // integrator.max_steps bounds the whole run, RunLimits::max_wall its wall time.
  sim.set_limits(scenario.integrator.max_steps,
                 limits.max_wall > 0
                     ? start + std::chrono::duration_cast<Simulation::Clock::duration>(
                                   std::chrono::duration<double>(limits.max_wall))
                     : Simulation::Clock::time_point::max());
  sim.reset(0, y0);
  bool complete = false;
  std::string error;
  double stop_time = 0;
  try {
    bool ok = record(0);
    for (long k = 1; ok && k <= intervals; ++k) {
      const double t = std::min(scenario.duration, static_cast<double>(k) / scenario.output_rate);
      sim.advance_to(t);
      ok = record(t);
      if (progress && (k % 5 == 0 || k == intervals))
        show_progress(*progress, t, scenario.duration);
    }
    complete = ok;
    if (!ok) error = diagnostics.stop_reason();
  } catch (const IntegrationError& e) {
    error = e.what();
    stop_time = e.time();
  }
  flush_warnings(pending_warnings, progress);
  if (progress) *progress << "\n";
  RunSummary summary = accumulator.summary();
  summary.complete = complete;
  summary.error = error;
  if (!complete) summary.stop = stop_reason(diagnostics, sim, error.empty() ? 0 : stop_time);
  summary.warnings = diagnostics.warnings();
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.simulated_time = sim.time();
  summary.real_time_factor = summary.wall_time > 0 ? summary.simulated_time / summary.wall_time : 0;
  const IntegratorStats stats = sim.stats();
  summary.steps = stats.steps;
  summary.rhs_evaluations = stats.rhs_evaluations;
  summary.friction_switches = stats.events;
  summary.settled = scenario.settle.enabled;
  summary.settle = std::move(settled);
  summary.settle_tolerance = scenario.settle.settings.tolerance;
  writer.finish(model, scenario, summary);
  return summary;
}

Eigen::VectorXd scenario_initial_state(Simulation& sim, const Model& model,
                                       const Scenario& scenario, SettleResult* settled) {
  const Eigen::VectorXd y0 = initial_state(sim, model, scenario);
  if (!scenario.settle.enabled) return y0;
  SettleResult result;
  Eigen::VectorXd y = settled_state(sim, model, scenario, y0, result);
  if (settled) *settled = std::move(result);
  return y;
}

}  // namespace allmin
