// Runs a scenario and writes its results folder:
//   results.csv   time and named columns: q/<dof>, qd/<dof>, a/<muscle>, gamma/<muscle>,
//                 lce/<muscle>, f/<muscle>, with controllers u/<muscle> (the stimulation
//                 the muscles received), contact/<pair>/fx, fy, fz, fn (world, N),
//                 energy/kinetic, energy/potential (J); one row per output time
//   states.sto    the same run as an OpenSim 4 storage file (joint values and speeds, muscle
//                 activations and fibre lengths, named as OpenSim state variables)
//   summary.json  simulated and wall time, real-time factor, steps, right-hand sides,
//                 rows, peak muscle force, and whether the run completed (with its error)
// On an integration failure the rows written so far are kept, summary.json says
// "complete": false with the message, and the returned summary carries the error.
#pragma once

#include <ostream>
#include <string>

#include "scenario/scenario.hpp"

namespace allmin {

struct RunSummary {
  double simulated_time = 0, wall_time = 0, real_time_factor = 0;
  long steps = 0, rhs_evaluations = 0, rows = 0;
  double peak_muscle_force = 0;
  std::string peak_muscle;
  bool complete = false;
  std::string error;
};

// `progress`, if given, receives a one-line progress display (carriage returns).
RunSummary run_scenario(const Model& model, const Scenario& scenario, const std::string& out_dir,
                        std::ostream* progress = nullptr);

}  // namespace allmin
