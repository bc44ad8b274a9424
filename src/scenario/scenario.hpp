// Scenario files (allmin-scenario/1, YAML): what to simulate with a model. Validated like model
// files: every problem is one ModelError naming file, line, column and field.
//
//   format: allmin-scenario/1
//   model: bundled                 # or a model file, relative to the scenario file
//   duration: 0.5                  # s
//   output_rate: 100               # Hz
//   integrator: {kind: cvode_bdf, rtol: 1e-6, atol: 1e-8}   # or arkode_erk, fixed_step (step:)
//   forces: {muscles: true, joint_limits: true}
//   initial:
//     posture: {elbow_r_flex_ext: -10}   # deg (DoFs not named: 0)
//     gamma: 0.01                        # calcium level; muscles start in static equilibrium
//   stimulation: {default: 0.01, EF_r: 1.0,    # u per muscle: a constant, or piecewise linear
//                 EE_r: {times: [0, 0.1, 0.2], values: [0, 1, 0]}}   # (held outside the knots)
//   contacts:
//     planes: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]
//     spheres: [{name: heel_r, body: foot_r, center: [0, 0, -0.04], radius: 0.03}]
//     pairs: [{sphere: heel_r, plane: floor, mu_static: 0.9, mu_kinetic: 0.8}]
//   controllers:                       # muscle-level controllers (controllers_section.hpp)
//     - {kind: lambda, muscles: [EF_r, EE_r], kp: 3, kd: 1, delay: 0.0, lambda: initial}
//     - {kind: reflex, muscles: [FF_r], threshold: 0.05, delay: 0.025}
//
// Root motion and prescribed loads come with later
// parts of the simulation issue.
#pragma once

#include <string>

#include "contact/contact.hpp"
#include "controllers/controller_spec.hpp"
#include "math/piecewise_linear.hpp"
#include "model/model.hpp"
#include "simulation/integrator.hpp"
#include "simulation/rhs.hpp"

namespace allmin {

struct Scenario {
  std::string file;
  std::string model_file;  // resolved
  double duration = 0, output_rate = 100;
  IntegratorSettings integrator;
  bool muscles = true, joint_limits = true;
  Eigen::VectorXd initial_q;  // nq, rad
  double initial_gamma = 0.01;
  std::vector<PiecewiseLinear<double>> stimulation;  // u(t) per muscle
  ContactModel contacts;
  std::vector<ControllerSpec> controllers;
};

struct LoadedScenario {
  Model model;
  Scenario scenario;
};

// Reads the scenario and its model. Throws ModelError.
LoadedScenario load_scenario(const std::string& file);

}  // namespace allmin
