// The common workload of the peer benchmarks (bench/README.md, "Peers"): the bundled model's
// skeleton (pelvis fixed) moving passively under gravity for 1 s from one fixed random posture
// and velocity, with no muscle forces, joint limits, springs or contact, the dynamics that
// MuJoCo and Simbody share with us to ~1e-12 (docs/interop.md). Its joint angles are sampled
// every 10 ms; an engine's error is the largest |q - q_ref| over those samples and all 20
// DoFs (rad), against our forward dynamics integrated by ARKODE's Dormand-Prince at
// rtol = atol = 1e-12.
//
// Declarations only (the definitions are C++20, this header is also read by the C++17 Simbody
// benchmark).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "allmin/model/model.hpp"
#include "allmin/simulation/integrator.hpp"

namespace allmin::bench {

constexpr double kPassiveDuration = 1.0;  // s
constexpr double kPassiveSample = 0.01;   // s between samples
constexpr int kPassiveSamples = 100;      // samples at 10 ms, 20 ms, ..., 1 s

struct PassiveMotion {
  Eigen::VectorXd q0, qd0;                 // initial state (fixed root: nq = nv = 20)
  std::vector<Eigen::VectorXd> reference;  // q at the samples
  // Largest |q| difference between the reference and the same run at rtol = atol = 1e-13:
  // an estimate of the reference's own error.
  double reference_error = 0;
};

// Computed once (on first use, not inside any timed loop).
const PassiveMotion& passive_motion();

// Largest |q[k] - reference[k]| over the samples and DoFs (rad).
double max_q_error(const std::vector<Eigen::VectorXd>& q);

// Our model on the passive motion: the bare integrator over forward_dynamics (no muscles).
class OursPassive {
 public:
  explicit OursPassive(const IntegratorSettings& settings);
  ~OursPassive();
  OursPassive(const OursPassive&) = delete;
  OursPassive& operator=(const OursPassive&) = delete;
  // Integrates the 1 s from the initial state; returns q at the samples.
  const std::vector<Eigen::VectorXd>& run();
  IntegratorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Our settings: ARKODE ERK at rtol = atol = tol, or the fixed-step RK4 at `step`.
IntegratorSettings erk_settings(double tol);
IntegratorSettings fixed_step_settings(double step);

// Error of our run at these settings (memoised).
double ours_error(const IntegratorSettings& settings);

// Our cheapest setting at least as accurate as `target_error` (rad): ERK, the loosest
// tolerance on the grid 10^(-k/8), k = 8..96, whose error is <= target; fixed step, the
// longest step 10 ms / n (n = 1..400) whose error is <= target. `error` is the chosen
// setting's error; found = false if even the finest setting is less accurate.
struct Match {
  IntegratorSettings settings;
  double error = 0;
  bool found = false;
};
Match match_erk(double target_error);
Match match_fixed_step(double target_error);

// Short description of a setting ("ERK rtol=atol=1.8e-06", "fixed RK4 h=2.00 ms").
std::string describe(const IntegratorSettings& settings);

}  // namespace allmin::bench
