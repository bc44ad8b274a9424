// The whole-model right-hand side and a short integration on the bundled model.
#include <benchmark/benchmark.h>

#include "allmin/simulation/integrator.hpp"
#include "allmin/simulation/rhs.hpp"
#include "allmin/simulation/simulation.hpp"
#include "bench_runs.hpp"
#include "bench_states.hpp"
#include "simulation_cases.hpp"

namespace allmin::bench {
namespace {

// y at the benchmark states, muscles at their static equilibrium for gamma = 0.2.
std::vector<VecX> rhs_states() {
  const Model& model = bundled_model();
  Data data(model);
  std::vector<VecX> out;
  for (size_t i = 0; i < bundled_states().q.size(); ++i)
    out.push_back(
        equilibrium_state(model, data, bundled_states().q[i], bundled_states().qd[i], 0.2));
  return out;
}

void BM_FullRhs(benchmark::State& state) {
  const Model& model = bundled_model();
  static const std::vector<VecX> ys = rhs_states();
  Data data(model);
  const Environment environment;
  Workspace workspace(model, environment);
  data.muscle_excitation.setConstant(0.3);
  VecX ydot(StateLayout(model).size);
  size_t i = 0;
  for (auto _ : state) {
    evaluate_rhs(model, environment, data, workspace, 0, ys[i].data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    i = (i + 1) % ys.size();
  }
}
BENCHMARK(BM_FullRhs);

// 0.2 s of the arm-flexion test (EF_r stimulated from rest) per iteration; the counter is the
// real-time factor (simulated time / wall time).
void BM_ArmFlexion(benchmark::State& state) {
  const Model& model = bundled_model();
  const StateLayout layout(model);
  const IntegratorKind kind = static_cast<IntegratorKind>(state.range(0));
  const double tol = state.range(1) == 6 ? 1e-6 : 1e-4;
  Data data(model);
  const VecX y0 = rest_state(model, data, VecX::Zero(model.nq), 0.01);
  data.muscle_excitation.setConstant(0.01);
  data.muscle_excitation[model.muscle_id("EF_r")] = 1.0;
  const Environment environment;
  Workspace workspace(model, environment);
  IntegratorSettings s;
  s.kind = kind;
  s.rtol = s.atol = tol;
  Integrator integrator(
      layout.size,
      [&](double t, const double* y, double* ydot) {
        evaluate_rhs(model, environment, data, workspace, t, y, ydot);
      },
      s);
  VecX y(layout.size);
  long rhs = 0;
  for (auto _ : state) {
    integrator.reset(0, y0);
    for (int k = 1; k <= 20; ++k) integrator.advance_to(0.01 * k, y);
    rhs += integrator.stats().rhs_evaluations;
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      0.2 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rhs_per_run"] =
      static_cast<double>(rhs) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ArmFlexion)
    ->Args({static_cast<int>(IntegratorKind::cvode_bdf), 6})
    ->Args({static_cast<int>(IntegratorKind::cvode_bdf), 4})
    ->Args({static_cast<int>(IntegratorKind::arkode_erk), 6})
    ->Unit(benchmark::kMillisecond);

// Arm flexion (0.2 s, as BM_ArmFlexion) through Simulation with the Newton-matrix variants, in
// one run so that they compare as ratios (bench/scenario_bench.cpp: BM_BrakingNewton for the
// braking scenario). Args = {jacobian (0 difference quotients, 1 structured), linear solver
// (0 dense, 1 Schur), -log10 rtol, -log10 atol, max BDF order (0: CVODE's 5)}. Counters per
// run: real-time factor, right-hand sides (the Jacobians' included), Jacobians, Newton-matrix
// factorizations, steps, Newton iterations.
void BM_NewtonMatrix(benchmark::State& state) {
  static const test::SimulationCase c = test::arm_flexion_case();
  IntegratorSettings s;
  s.jacobian = static_cast<JacobianMethod>(state.range(0));
  s.linear_solver = static_cast<LinearSolverKind>(state.range(1));
  s.rtol = std::pow(10.0, -static_cast<double>(state.range(2)));
  s.atol = std::pow(10.0, -static_cast<double>(state.range(3)));
  s.max_order = static_cast<int>(state.range(4));
  Simulation sim(c.model, test::environment(s, c.contacts));
  sim.excitation() = c.excitation;
  IntegratorStats stats;
  for (auto _ : state) {
    sim.reset(0, c.y0);
    for (int k = 1; k <= 20; ++k) sim.advance_to(0.01 * k);
    stats = sim.stats();
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      c.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["setups"] = static_cast<double>(stats.linear_setups);
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["newton"] = static_cast<double>(stats.nonlinear_iterations);
}
BENCHMARK(BM_NewtonMatrix)
    ->Args({0, 0, 6, 8, 0})  // the old default: CVODE's difference quotients, dense LU
    ->Args({0, 1, 6, 8, 0})
    ->Args({1, 0, 6, 8, 0})
    ->Args({1, 1, 6, 8, 0})  // the new default
    ->Args({1, 1, 5, 7, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace allmin::bench
