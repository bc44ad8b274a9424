// Simbody (the engine under OpenSim) on the same tree, as the peer of BM_ForwardDynamics and
// BM_MassMatrix: one forward-dynamics call is setting q and u (invalidating every stage),
// realizing through Dynamics and the O(n) articulated-body solve for udot.
//
// And 1 s of the passive motion of passive_motion.hpp (gravity only) through Simbody's
// RungeKuttaMersonIntegrator (BM_Peer_Simbody_Passive) at the accuracy that matches ours at a
// stated tolerance (BM_Peer_Ours_Passive, ARKODE ERK at rtol = atol = 1e-k): the loosest
// Simbody accuracy 10^(-j/8) whose joint-angle error against the reference is <= ours. Both
// report their errors (computed once, not timed); bench/README.md, "Peers".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench_states.hpp"
#include "passive_motion.hpp"
#include "simbody_tree.hpp"

namespace allmin::bench {
namespace {

// The fastest repetition, besides Google Benchmark's mean, median, stddev and cv: on a shared
// machine, other jobs only ever add time (bench/peer_ratios.py --statistic min).
double fastest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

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
BENCHMARK(BM_Simbody_ForwardDynamics)->ComputeStatistics("min", fastest);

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

// Simbody's RungeKuttaMerson on the passive motion at `accuracy`; q at the samples.
class SimbodyPassive {
 public:
  explicit SimbodyPassive(double accuracy) : tree_(bundled_model()), integrator_(tree_.system()) {
    integrator_.setAccuracy(accuracy);
    samples_.assign(kPassiveSamples, Eigen::VectorXd(bundled_model().nv));
  }
  const std::vector<Eigen::VectorXd>& run() {
    const PassiveMotion& motion = passive_motion();
    integrator_.resetAllStatistics();
    integrator_.initialize(tree_.state_at(motion.q0, motion.qd0));
    for (int k = 0; k < kPassiveSamples; ++k) {
      // The first stepTo after initialize() returns at t = 0 (StartOfContinuousInterval).
      const double t = kPassiveSample * (k + 1);
      while (integrator_.getTime() < t) integrator_.stepTo(t);
      tree_.get_q(integrator_.getState(), samples_[k]);
    }
    return samples_;
  }
  int steps() const { return integrator_.getNumStepsTaken(); }
  int realizations() const { return integrator_.getNumRealizations(); }

 private:
  test::SimbodyTree tree_;
  SimTK::RungeKuttaMersonIntegrator integrator_;
  std::vector<Eigen::VectorXd> samples_;
};

// The loosest Simbody accuracy 10^(-j/8), j = 8..96, whose error is <= ours at ERK
// rtol = atol = 10^-k; {accuracy, its error, ours}, computed once per k.
struct SimbodyMatch {
  double accuracy = 0, error = 0, ours = 0;
  bool found = false;
};
const SimbodyMatch& simbody_match(int k) {
  static std::map<int, SimbodyMatch> cache;
  const auto [it, inserted] = cache.try_emplace(k);
  if (inserted) {
    SimbodyMatch& m = it->second;
    m.ours = ours_error(erk_settings(std::pow(10.0, -k)));
    for (int j = 8; j <= 96 && !m.found; ++j) {
      m.accuracy = std::pow(10.0, -j / 8.0);
      SimbodyPassive simbody(m.accuracy);
      m.error = max_q_error(simbody.run());
      m.found = m.error <= m.ours;
    }
    std::fprintf(stderr, "Simbody RKM accuracy %.2g: error %.2e rad, ours ERK 1e-%d: %.2e rad\n",
                 m.accuracy, m.error, k, m.ours);
  }
  return it->second;
}

// Arg: k of our tolerance 1e-k.
void BM_Peer_Simbody_Passive(benchmark::State& state) {
  const SimbodyMatch& match = simbody_match(static_cast<int>(state.range(0)));
  if (!match.found) {
    state.SkipWithError("no Simbody accuracy matches ours");
    for (auto _ : state) {
    }
    return;
  }
  SimbodyPassive simbody(match.accuracy);
  for (auto _ : state) benchmark::DoNotOptimize(simbody.run().data());
  state.counters["real_time_factor"] =
      benchmark::Counter(kPassiveDuration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["accuracy"] = match.accuracy;
  state.counters["err_rad"] = match.error;
  state.counters["ours_err_rad"] = match.ours;
  state.counters["steps"] = simbody.steps();  // of the last run
  state.counters["realizations"] = simbody.realizations();
}
BENCHMARK(BM_Peer_Simbody_Passive)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

// Ours on the same motion, ERK at rtol = atol = 1e-k. Arg: k.
void BM_Peer_Ours_Passive(benchmark::State& state) {
  const IntegratorSettings settings = erk_settings(std::pow(10.0, -state.range(0)));
  const double error = ours_error(settings);
  OursPassive ours(settings);
  for (auto _ : state) benchmark::DoNotOptimize(ours.run().data());
  const IntegratorStats stats = ours.stats();
  state.counters["real_time_factor"] =
      benchmark::Counter(kPassiveDuration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["err_rad"] = error;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.SetLabel(describe(settings));
}
BENCHMARK(BM_Peer_Ours_Passive)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace allmin::bench
