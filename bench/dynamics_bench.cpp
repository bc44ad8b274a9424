// Multibody stages on the bundled allmin model (20 DoFs, pelvis fixed).
#include <benchmark/benchmark.h>

#include "allmin/multibody/dynamics.hpp"
#include "bench_states.hpp"

namespace allmin::bench {
namespace {

template <class F>
void run(benchmark::State& state, F&& f) {
  const Model& model = bundled_model();
  const States& s = bundled_states();
  Data data(model);
  size_t i = 0;
  for (auto _ : state) {
    f(model, data, s, i);
    benchmark::ClobberMemory();
    i = (i + 1) % s.q.size();
  }
}

void BM_KinematicsPosition(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    kinematics_position(m, d, s.q[i]);
    benchmark::DoNotOptimize(d.body_pose.back());
  });
}
BENCHMARK(BM_KinematicsPosition);

void BM_KinematicsPositionVelocity(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    kinematics_position(m, d, s.q[i]);
    kinematics_velocity(m, d, s.qd[i]);
    benchmark::DoNotOptimize(d.body_velocity.back());
  });
}
BENCHMARK(BM_KinematicsPositionVelocity);

void BM_MassMatrix(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    benchmark::DoNotOptimize(mass_matrix(m, d, s.q[i]).data());
  });
}
BENCHMARK(BM_MassMatrix);

void BM_BiasForces(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    benchmark::DoNotOptimize(bias_forces(m, d, s.q[i], s.qd[i]).data());
  });
}
BENCHMARK(BM_BiasForces);

void BM_InverseDynamics(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    benchmark::DoNotOptimize(inverse_dynamics(m, d, s.q[i], s.qd[i], s.tau[i]).data());
  });
}
BENCHMARK(BM_InverseDynamics);

void BM_ForwardDynamics(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const States& s, size_t i) {
    benchmark::DoNotOptimize(forward_dynamics(m, d, s.q[i], s.qd[i], s.tau[i]).data());
  });
}
BENCHMARK(BM_ForwardDynamics);

}  // namespace
}  // namespace allmin::bench
