// Shared by the benchmark files: a state with every muscle at its static equilibrium, and the
// timing loop of whole scenario runs.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "allmin/model/data.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/simulation/rest_state.hpp"

namespace allmin::bench {

// y = [q | qd | l_CE | gamma], every muscle at calcium level `gamma` and its static-equilibrium
// CE length in posture q (no contact states).
inline Eigen::VectorXd equilibrium_state(const Model& model, Data& data, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, double gamma) {
  Eigen::VectorXd y = rest_state(model, data, q, gamma);
  y.segment(StateLayout(model).qd, model.nv) = qd;
  return y;
}

// Runs `s` once per iteration; counters: real-time factor, steps and right-hand sides per run,
// and the wall time of one integrator step on average.
inline void time_runs(benchmark::State& state, const Model& model, const Scenario& s) {
  RunSummary summary;
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    summary = run_scenario(model, s, "");
    if (!summary.complete) {
      state.SkipWithError(summary.error.c_str());
      break;
    }
    simulated += summary.simulated_time;
    wall += summary.wall_time;
  }
  state.counters["real_time_factor"] = wall > 0 ? simulated / wall : 0;
  state.counters["steps"] = static_cast<double>(summary.steps);
  state.counters["rhs"] = static_cast<double>(summary.rhs_evaluations);
  state.counters["us_per_step"] = summary.steps > 0 && state.iterations() > 0
                                      ? 1e6 * wall / static_cast<double>(state.iterations()) /
                                            static_cast<double>(summary.steps)
                                      : 0;
}

}  // namespace allmin::bench
