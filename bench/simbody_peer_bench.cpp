// Simbody (the engine under OpenSim) on the same tree, as the peer of BM_ForwardDynamics and
// BM_MassMatrix: one forward-dynamics call is setting q and u (invalidating every stage),
// realizing through Dynamics and the O(n) articulated-body solve for udot.
#include <benchmark/benchmark.h>

#include "bench_states.hpp"
#include "simbody_tree.hpp"

namespace allmin::bench {
namespace {

void BM_Simbody_ForwardDynamics(benchmark::State& state) {
  const Model& model = bundled_model();
  const States& s = bundled_states();
  test::SimbodyTree tree(model);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.forward_dynamics_raw(s.q[i], s.qd[i], s.tau[i]));
    i = (i + 1) % s.q.size();
  }
}
BENCHMARK(BM_Simbody_ForwardDynamics);

void BM_Simbody_MassMatrix(benchmark::State& state) {
  const Model& model = bundled_model();
  const States& s = bundled_states();
  test::SimbodyTree tree(model);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.mass_matrix_raw(s.q[i]));
    i = (i + 1) % s.q.size();
  }
}
BENCHMARK(BM_Simbody_MassMatrix);

}  // namespace
}  // namespace allmin::bench
