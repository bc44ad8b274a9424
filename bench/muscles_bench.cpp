// The muscle stage on the bundled model (36 MTUs): paths and moment arms, velocities, the
// Haeufle MTUs with activity, activation rates, generalized forces; each alone and all together.
// Kinematics are computed once per state outside the timed region where a stage needs them.
#include <benchmark/benchmark.h>

#include <random>

#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/muscles/muscle_forces.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "bench_states.hpp"

namespace allmin::bench {
namespace {

// One Data per state with kinematics done and a plausible muscle state (l_CE near its
// equilibrium, mixed activation), so each timed call sees a realistic branch mix.
struct MuscleFixture {
  std::vector<Data> data;
  MuscleFixture() {
    const Model& model = bundled_model();
    const States& s = bundled_states();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u01(0, 1), jitter(0.97, 1.03);
    for (size_t i = 0; i < s.q.size(); ++i) {
      Data d(model);
      kinematics_position(model, d, s.q[i]);
      kinematics_velocity(model, d, s.qd[i]);
      muscle_paths(model, d);
      muscle_velocities(model, d, s.qd[i]);
      for (int m = 0; m < model.nmuscle(); ++m) {
        d.muscle_gamma[m] = u01(rng);
        d.muscle_excitation[m] = u01(rng);
        const double lce = equilibrium_lce(model.muscle_constants[m], d.muscle_length[m], 0.3).l_CE;
        d.muscle_lce[m] = lce * jitter(rng);
      }
      data.push_back(std::move(d));
    }
  }
};

MuscleFixture& fixture() {
  static MuscleFixture f;
  return f;
}

template <class F>
void run(benchmark::State& state, F&& f) {
  const Model& model = bundled_model();
  const States& s = bundled_states();
  auto& data = fixture().data;
  size_t i = 0;
  for (auto _ : state) {
    f(model, data[i], s.qd[i]);
    benchmark::ClobberMemory();
    i = (i + 1) % data.size();
  }
  state.counters["muscles"] = model.nmuscle();
}

void BM_MusclePaths(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX&) {
    muscle_paths(m, d);
    benchmark::DoNotOptimize(d.muscle_length.data());
  });
}
BENCHMARK(BM_MusclePaths);

void BM_MuscleVelocities(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX& qd) {
    muscle_velocities(m, d, qd);
    benchmark::DoNotOptimize(d.muscle_velocity.data());
  });
}
BENCHMARK(BM_MuscleVelocities);

void BM_MuscleForces(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX&) {
    muscle_forces(m, d);
    benchmark::DoNotOptimize(d.muscle_force.data());
  });
}
BENCHMARK(BM_MuscleForces);

void BM_ActivationRates(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX&) {
    activation_rates(m, d);
    benchmark::DoNotOptimize(d.muscle_dgamma.data());
  });
}
BENCHMARK(BM_ActivationRates);

void BM_MuscleGeneralizedForces(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX&) {
    muscle_generalized_forces(m, d);
    benchmark::DoNotOptimize(d.muscle_generalized_force.data());
  });
}
BENCHMARK(BM_MuscleGeneralizedForces);

// Everything the muscles cost in one right-hand side, given the body poses and velocities.
void BM_MuscleStageAll(benchmark::State& state) {
  run(state, [](const Model& m, Data& d, const VecX& qd) {
    muscle_paths(m, d);
    muscle_velocities(m, d, qd);
    muscle_forces(m, d);
    activation_rates(m, d);
    muscle_generalized_forces(m, d);
    benchmark::DoNotOptimize(d.muscle_generalized_force.data());
  });
}
BENCHMARK(BM_MuscleStageAll);

}  // namespace
}  // namespace allmin::bench
