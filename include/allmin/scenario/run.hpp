// Runs a scenario and writes its results folder:
//   results.csv   time and named columns: q/<dof>, qd/<dof>, a/<muscle>, gamma/<muscle>,
//                 lce/<muscle>, f/<muscle>, with controllers u/<muscle> (the stimulation
//                 the muscles received), contact/<pair>/fx, fy, fz, fn (world, N),
//                 point/<name>.x, .y, .z (outputs.points; the vehicle frame for a prescribed
//                 root, else the world), for a prescribed root its world pose
//                 root/<body>.x, .y, .z, .qw, .qx, .qy, .qz, energy/kinetic,
//                 energy/potential (J); one row per output time
//   paths.csv     (outputs.paths) time and path/<muscle>/<k>.x, .y, .z, .on: every muscle path
//                 point k (origin first) in the world, .on = 1 where it is on the path (fixed
//                 points always, an ellipse's rim point while it deflects the path)
//   states.sto    the same run as an OpenSim 4 storage file (joint values and speeds, muscle
//                 activations and fibre lengths, named as OpenSim state variables)
//   summary.json  simulated and wall time, real-time factor, steps, right-hand sides, rows,
//                 peak muscle and contact forces, each point's excursion, and whether the run
//                 completed (with its error), and the run diagnostics' warnings
//   scene.json    for viewers: the model file, the root placement and the contact geometry
// On an integration failure the rows written so far are kept, summary.json says
// "complete": false with the message and "stop" (RunStopReason), and the returned summary
// carries the error. A run also stops so on a non-finite or runaway value (the row at that
// time is not written: every row holds checked values), when it has taken
// integrator.max_steps internal steps in all, or past RunLimits::max_wall.
// The run diagnostics (scenario/diagnostics.hpp) check the state and the forces at every
// output time, and the state also at every accepted step when delayed controllers make the
// simulation follow them (a step observer, which a `prepare` of its own replaces); each
// warning is a line on stderr at its first occurrence. A non-finite or runaway state or force
// stops the run as an integration failure does, its error naming the time, the quantity and
// its value.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "allmin/scenario/diagnostics.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/simulation/environment.hpp"
#include "allmin/simulation/simulation.hpp"

namespace allmin {

// A tracked point's excursion: its displacement from the initial position, componentwise
// extremes and the largest distance, over the output times.
struct PointExcursion {
  std::string name;
  Vec3 min_displacement = Vec3::Zero(), max_displacement = Vec3::Zero();
  double max_distance = 0;
  double max_forward_time = 0;  // when the displacement along x was largest [s]
  // The body's pitch from its first orientation, about the frame's y axis (+: its z axis
  // turns towards +x, a head nodding forward) [rad].
  double min_pitch = 0, max_pitch = 0;
  double max_pitch_time = 0;  // [s]
};

struct BeltPeak {
  std::string name;
  double force = 0, time = 0;  // the peak tension [N] and when [s]
};

// Why an incomplete run stopped (summary.json "stop"; RunSummary::error is its sentence).
struct RunStopReason {
  // non_finite, runaway (a state or force beyond its bound, scenario/diagnostics.hpp),
  // integration_failure (the solver's), max_steps (integrator.max_steps for the whole run),
  // max_wall (RunLimits::max_wall).
  std::string reason;
  double time = 0;  // s
  // non_finite and runaway: the results column (a state's by state.hpp's state_name, or
  // f/<muscle>, contact/<pair>/fn, belt/<belt>/force), its value and bound, their unit.
  std::string quantity, unit;
  double value = 0, limit = 0;
};

// Bounds of a run besides the scenario's integrator.max_steps.
struct RunLimits {
  double max_wall = 0;  // s of wall time for the integration (after any settle); 0: none
};

struct RunSummary {
  double simulated_time = 0, wall_time = 0, real_time_factor = 0;
  long steps = 0, rhs_evaluations = 0, rows = 0;
  long friction_switches = 0;  // located stick-slip events (contact/contact.hpp)
  double peak_muscle_force = 0;
  std::string peak_muscle;
  double peak_contact_force = 0;  // largest normal force of any pair [N]
  std::string peak_contact;
  std::vector<PointExcursion> excursions;  // per outputs.points entry
  std::string point_frame;                 // "vehicle" or "world"
  std::vector<BeltPeak> belts;             // per belt
  bool complete = false;
  std::string error;
  RunStopReason stop;  // when not complete
  // Run diagnostics (scenario/diagnostics.hpp): one per kind of implausible value, in order
  // of first occurrence. A non-finite state is not a warning: it stops the run (error).
  std::vector<RunWarning> warnings;
  // initial.settle: the pre-run before t = 0 (simulation/settle.hpp), if there was one.
  bool settled = false;
  SettleResult settle;
  double settle_tolerance = 0;
};

// A run's output table in memory (for Python): column names and row-major values.
struct RunTable {
  std::vector<std::string> columns;
  std::vector<double> values;
  std::vector<std::string> path_columns;  // outputs.paths
  std::vector<double> path_values;
};

// The scenario's environment of `model` (contacts, vehicle motion, loads, controllers,
// integrator, force switches): what a Simulation of it holds immutable beside the model.
Environment scenario_environment(const Model& model, const Scenario& scenario);

// The scenario's time-varying inputs on `sim`: its stimulation as the schedule (which refers
// to `scenario`: keep it alive while `sim` runs) and the knot times of every input as
// breakpoints; run_scenario and Python's Simulation.from_scenario start so.
void configure_scenario_inputs(Simulation& sim, const Scenario& scenario);
// The scenario's initial state on `sim`: the rest state of the initial posture (throws
// std::runtime_error naming a muscle without a static equilibrium there), settled where
// initial.settle says so (ModelError if the pre-run does not converge; `settled`, if given,
// receives its result). run_scenario starts so.
Eigen::VectorXd scenario_initial_state(Simulation& sim, const Model& model,
                                       const Scenario& scenario, SettleResult* settled = nullptr);

// Runs `scenario`. With a non-empty `out_dir`, writes the results folder there; with `table`,
// also keeps every output row in it. `progress`, if given, receives a one-line progress bar
// (carriage returns).
// `prepare`, if given, sees the configured simulation before it starts (e.g. to set a step
// observer for profiling).
RunSummary run_scenario(const Model& model, const Scenario& scenario, const std::string& out_dir,
                        std::ostream* progress = nullptr, RunTable* table = nullptr,
                        const std::function<void(Simulation&)>& prepare = {},
                        const RunLimits& limits = {});

}  // namespace allmin
