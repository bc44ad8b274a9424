// The whole-model right-hand side and a short integration on the bundled model.
#include <benchmark/benchmark.h>

#include "bench_states.hpp"
#include "multibody/kinematics.hpp"
#include "muscles/equilibrium.hpp"
#include "muscles/muscle_path.hpp"
#include "simulation/integrator.hpp"
#include "simulation/rhs.hpp"
#include "simulation/simulation.hpp"
#include "simulation_cases.hpp"

namespace allmin::bench {
namespace {

// y at the benchmark states, muscles at their static equilibrium for gamma = 0.2.
std::vector<VecX> rhs_states() {
  const Model& model = bundled_model();
  const StateLayout layout(model);
  Data data(model);
  std::vector<VecX> out;
  for (size_t i = 0; i < bundled_states().q.size(); ++i) {
    VecX y(layout.size);
    y.head(model.nq) = bundled_states().q[i];
    y.segment(layout.qd, model.nv) = bundled_states().qd[i];
    kinematics_position(model, data, bundled_states().q[i]);
    muscle_paths(model, data);
    for (int m = 0; m < model.nmuscle(); ++m) {
      y[layout.lce + m] = equilibrium_lce_for_calcium(model.muscle_constants[m], model.activation,
                                                      data.muscle_length[m], 0.2)
                              .l_CE;
      y[layout.gamma + m] = 0.2;
    }
    out.push_back(y);
  }
  return out;
}

void BM_FullRhs(benchmark::State& state) {
  const Model& model = bundled_model();
  static const std::vector<VecX> ys = rhs_states();
  Data data(model);
  data.muscle_excitation.setConstant(0.3);
  VecX ydot(StateLayout(model).size);
  size_t i = 0;
  for (auto _ : state) {
    evaluate_rhs(model, data, {}, ys[i].data(), ydot.data());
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
  VecX y0 = VecX::Zero(layout.size);
  kinematics_position(model, data, y0.head(model.nq));
  muscle_paths(model, data);
  for (int m = 0; m < model.nmuscle(); ++m) {
    y0[layout.gamma + m] = 0.01;
    y0[layout.lce + m] = equilibrium_lce_for_calcium(model.muscle_constants[m], model.activation,
                                                     data.muscle_length[m], 0.01)
                             .l_CE;
    data.muscle_excitation[m] = 0.01;
  }
  data.muscle_excitation[model.muscle_id("EF_r")] = 1.0;
  IntegratorSettings s;
  s.kind = kind;
  s.rtol = s.atol = tol;
  Integrator integrator(
      layout.size,
      [&](double, const double* y, double* ydot) { evaluate_rhs(model, data, {}, y, ydot); }, s);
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

// The Newton-matrix variants through Simulation, in one run so that they can be compared as
// ratios: Args = {case, jacobian, linear solver, -log10 rtol, -log10 atol, max BDF
// order, qd atol factor (0: atol for every state, k: per type, velocities 10^k x atol)}.
//   case 0: arm flexion (0.2 s, as BM_ArmFlexion); case 1: the seated occupant under a 1 g
//   deceleration (0.5 s, ten contacts, free pelvis; seated_occupant.hpp).
// Counters per run: real-time factor, right-hand sides (the Jacobian's included), Jacobians,
// Newton-matrix factorizations, steps.
const test::SimulationCase& bench_case(int which) {
  static const test::SimulationCase cases[2] = {test::arm_flexion_case(),
                                                test::seated_occupant_case()};
  return cases[which];
}

void BM_NewtonMatrix(benchmark::State& state) {
  const test::SimulationCase& c = bench_case(static_cast<int>(state.range(0)));
  IntegratorSettings s;
  s.jacobian = static_cast<JacobianMethod>(state.range(1));
  s.linear_solver = static_cast<LinearSolverKind>(state.range(2));
  s.rtol = std::pow(10.0, -static_cast<double>(state.range(3)));
  s.atol = std::pow(10.0, -static_cast<double>(state.range(4)));
  s.max_order = static_cast<int>(state.range(5));
  if (state.range(6) > 0) {
    // Per state type, atol on q; velocities 10^range(6) x looser (StateTolerances' ratios).
    StateTolerances t;
    t.q = t.gamma = t.anchor = s.atol;
    t.lce = 0.1 * s.atol;
    t.qd = s.atol * std::pow(10.0, static_cast<double>(state.range(6)));
    s.atol_per_state = absolute_tolerances(StateLayout(c.model, c.contacts.nstate()), t);
  }
  Simulation sim(c.model, s, {}, c.contacts);
  sim.excitation() = c.excitation;
  IntegratorStats stats;
  for (auto _ : state) {
    sim.reset(0, c.y0);
    for (int k = 1; k <= static_cast<int>(std::lround(c.duration / 0.01)); ++k)
      sim.advance_to(0.01 * k);
    stats = sim.stats();
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      c.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["setups"] = static_cast<double>(stats.linear_setups);
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["newton"] = static_cast<double>(stats.nonlinear_iterations);
  state.counters["newton_fail"] = static_cast<double>(stats.nonlinear_failures);
  state.counters["err_fail"] = static_cast<double>(stats.error_test_failures);
}
void newton_matrix_args(benchmark::internal::Benchmark* b) {
  constexpr int dq = static_cast<int>(JacobianMethod::difference_quotient);
  constexpr int structured = static_cast<int>(JacobianMethod::structured);
  constexpr int dense = static_cast<int>(LinearSolverKind::dense);
  constexpr int schur = static_cast<int>(LinearSolverKind::schur);
  b->Args({0, dq, dense, 11, 11, 0, 0});
  b->Args({0, dq, schur, 11, 11, 0, 0});
  b->Args({0, structured, dense, 11, 11, 0, 0});
  b->Args({0, structured, schur, 11, 11, 0, 0});
  for (int which : {0, 1}) {
    for (const auto& [jacobian, solver] :
         {std::pair{dq, dense}, std::pair{dq, schur}, std::pair{structured, dense},
          std::pair{structured, schur}}) {
      b->Args({which, jacobian, solver, 6, 8, 0, 0});
    }
    for (int order : {0, 2}) {
      for (int qd_factor : {0, 2}) {
        b->Args({which, structured, schur, 4, 6, order, qd_factor});
        b->Args({which, structured, schur, 4, 5, order, qd_factor});
        b->Args({which, structured, schur, 3, 5, order, qd_factor});
      }
    }
  }
}
void BM_Diag(benchmark::State& state) {
  const test::SimulationCase& c = bench_case(static_cast<int>(state.range(0)));
  IntegratorSettings s;
  s.rtol = 1e-6;
  s.max_order = 2;
  StateTolerances t;
  t.q = 1e-8;
  t.qd = 1e-1;
  t.lce = 1e-9;
  t.gamma = 1e-8;
  t.anchor = 1e-8;
  s.atol_per_state = absolute_tolerances(StateLayout(c.model, c.contacts.nstate()), t);
  Simulation sim(c.model, s, {}, c.contacts);
  sim.excitation() = c.excitation;
  for (auto _ : state) {
    sim.reset(0, c.y0);
    VecX total = VecX::Zero(c.y0.size());
    for (int k = 1; k <= static_cast<int>(std::lround(c.duration / 0.001)); ++k) {
      sim.advance_to(0.001 * k);
      total += sim.integrator().weighted_local_errors().cwiseAbs2();
      if (k % 50 == 0) {
        const IntegratorStats st = sim.stats();
        int sliding = 0, touching = 0;
        for (size_t i = 0; i < sim.contact_data().sliding.size(); ++i) {
          sliding += sim.contact_data().sliding[i];
          touching += sim.contact_data().normal_force[i] > 0;
        }
        std::printf("t %.3f steps %ld rhs %ld jac %ld touching %d sliding %d\n", sim.time(),
                    st.steps, st.rhs_evaluations, st.jacobian_evaluations, touching, sliding);
      }
    }
    std::vector<int> order(total.size());
    for (int i = 0; i < total.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return total[a] > total[b]; });
    for (int i = 0; i < 12; ++i)
      std::printf("%s %.3g\n", state_name(c.model, order[i]).c_str(), total[order[i]]);
  }
}
BENCHMARK(BM_Diag)->Arg(0)->Arg(1)->Iterations(1);
BENCHMARK(BM_NewtonMatrix)->Apply(newton_matrix_args)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace allmin::bench
