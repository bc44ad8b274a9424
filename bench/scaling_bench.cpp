// How the cost grows (issue 8, part 5), built as build/bench/allmin_scaling_bench:
// - with the number of muscles: the bundled model with every MTU duplicated into k copies
//   (k = 1, 2, 4: 36, 72, 144 MTUs), each copy with F_max / k, so that the summed muscle forces,
//   and with them the motion, are those of the bundled model (CE, PEE, SEE and the serial
//   damping all scale with F_max): the full right-hand side, and the arm-flexion scenario end to
//   end (its stimulation copied to every duplicate);
// - with the number of DoFs: random unbranched chains and random trees of revolute joints
//   (tests/support/random_models.hpp, no muscles): the full right-hand side, and 0.2 s of
//   passive swing under gravity with the default integrator;
// - a batch of N independent arm-flexion runs over T threads (std::thread; each thread takes
//   the next run of the batch): throughput in simulated seconds per wall second, T = 1 and
//   T = 2 (both cores) at each N.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/parse_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/equilibrium.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/simulation/rhs.hpp"
#include "allmin/simulation/simulation.hpp"
#include "bench_runs.hpp"
#include "random_models.hpp"

namespace allmin::bench {
namespace {

// The bundled model with `copies` copies of every MTU (the originals first, then copy 1 of
// every muscle, ...), each with F_max / copies; the root as in `like` (a scenario's model).
Model muscles_times(int copies, const Model& like) {
  ModelSpec spec = parse_model_yaml(bundled_model_path());
  spec.root_mode = like.root_mode;
  spec.root_position = like.root_position;
  spec.root_rotation = like.root_rotation;
  const std::vector<MuscleSpec> original = spec.muscles;
  spec.muscles.clear();
  for (int c = 0; c < copies; ++c) {
    for (MuscleSpec m : original) {
      if (c > 0) m.name.value += "_copy" + std::to_string(c);
      m.specific.at("F_max").value /= copies;
      spec.muscles.push_back(m);
    }
  }
  return compile_model(spec);
}

const char* const kRunScenarios[] = {"arm-flexion", "braking"};

const LoadedScenario& scenario(int index) {
  static const std::vector<LoadedScenario> loaded = [] {
    std::vector<LoadedScenario> out;
    for (const char* name : kRunScenarios) {
      out.push_back(load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/" + name + ".yaml"));
    }
    return out;
  }();
  return loaded[index];
}

// The model of scenario `index` (its root) with `copies` copies of every MTU.
const Model& scaled_model(int copies, int index) {
  static std::unique_ptr<Model> models[2][5];
  if (!models[index][copies]) {
    models[index][copies] = std::make_unique<Model>(muscles_times(copies, scenario(index).model));
  }
  return *models[index][copies];
}

// The scenario for the model with `copies` copies: stimulation and controllers copied to
// every duplicate.
Scenario scaled_scenario(const Scenario& s, int nmuscle, int copies) {
  Scenario out = s;
  out.stimulation.clear();
  for (int c = 0; c < copies; ++c) {
    out.stimulation.insert(out.stimulation.end(), s.stimulation.begin(), s.stimulation.end());
  }
  for (ControllerSpec& spec : out.controllers) {
    const ControllerSpec one = spec;
    for (int c = 1; c < copies; ++c) {
      for (int m : one.muscles) spec.muscles.push_back(m + c * nmuscle);
      spec.lambda.insert(spec.lambda.end(), one.lambda.begin(), one.lambda.end());
      spec.reflex.insert(spec.reflex.end(), one.reflex.begin(), one.reflex.end());
    }
  }
  return out;
}

// States for the right-hand side: random postures and speeds within the ranges, every muscle
// at its static equilibrium for gamma = 0.2 (as BM_FullRhs).
std::vector<VecX> rhs_states(const Model& model) {
  Data data(model);
  std::mt19937 rng(42);
  std::vector<VecX> out;
  for (int i = 0; i < 64; ++i) {
    VecX q, qd;
    test::random_state(model, rng, q, qd);
    out.push_back(equilibrium_state(model, data, q, qd, 0.2));
  }
  return out;
}

void time_rhs(benchmark::State& state, const Model& model) {
  const std::vector<VecX> ys = rhs_states(model);
  Data data(model);
  const Environment environment;
  Workspace workspace(model, environment);
  data.muscle_excitation.setConstant(0.3);
  VecX ydot(StateLayout(model).size);
  size_t i = 0;
  for (auto _ : state) {
    evaluate_rhs(model, environment, data, workspace, 0, ys[i].data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
    i = (i + 1) % ys.size();
  }
  state.counters["muscles"] = model.nmuscle();
  state.counters["dofs"] = model.nv;
  state.counters["states"] = static_cast<double>(ydot.size());
}

// The full right-hand side with k copies of every MTU (Arg: k).
void BM_RhsMuscles(benchmark::State& state) {
  time_rhs(state, scaled_model(static_cast<int>(state.range(0)), 0));
}
BENCHMARK(BM_RhsMuscles)->Arg(1)->Arg(2)->Arg(4);

// A scenario (its own integrator) with k copies of every MTU. Args = {k, scenario (0
// arm-flexion 0.5 s, 1 braking 0.8 s)}. Counter max_angle_difference: the largest joint-angle
// difference [rad] from the bundled model's run, which shows that the runs simulate the same
// motion (to within the integrator's tolerance).
void BM_RunMuscles(benchmark::State& state) {
  const int copies = static_cast<int>(state.range(0));
  const Model& model = scaled_model(copies, static_cast<int>(state.range(1)));
  const LoadedScenario& loaded = scenario(static_cast<int>(state.range(1)));
  state.SetLabel(kRunScenarios[state.range(1)]);
  const Scenario s = scaled_scenario(loaded.scenario, loaded.model.nmuscle(), copies);
  RunTable one, scaled;
  run_scenario(loaded.model, loaded.scenario, "", nullptr, &one);
  run_scenario(model, s, "", nullptr, &scaled);
  double difference = 0;
  for (size_t c = 0; c < one.columns.size(); ++c) {
    if (one.columns[c].rfind("q/", 0) != 0) continue;
    const auto it = std::find(scaled.columns.begin(), scaled.columns.end(), one.columns[c]);
    const size_t sc = static_cast<size_t>(it - scaled.columns.begin());
    for (size_t row = 0; (row + 1) * one.columns.size() <= one.values.size(); ++row) {
      difference = std::max(difference, std::abs(one.values[row * one.columns.size() + c] -
                                                 scaled.values[row * scaled.columns.size() + sc]));
    }
  }
  time_runs(state, model, s);
  state.counters["muscles"] = model.nmuscle();
  state.counters["dofs"] = model.nv;
  state.counters["max_angle_difference"] = difference;
}
BENCHMARK(BM_RunMuscles)
    ->ArgsProduct({{1, 2, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// A random model of `dofs` revolute joints on a fixed root (bodies: dofs + 1): an unbranched
// chain (`chain`; the tree depth is the DoF count, the worst case of the tree-sparse mass
// matrix factorization) or a tree with each body's parent drawn at random from the bodies
// before it (depth ~ log n, nearer the bundled model, whose hands are four joints below the
// pelvis).
const Model& random_model(int dofs, bool chain) {
  static std::vector<std::pair<int, std::unique_ptr<Model>>> models;
  const int key = 2 * dofs + (chain ? 1 : 0);
  for (auto& [k, m] : models) {
    if (k == key) return *m;
  }
  std::mt19937 rng(static_cast<unsigned>(1000 + dofs));
  test::RandomTreeOptions options;
  options.bodies = dofs + 1;
  options.allow_fixed = false;
  options.chain = chain;
  options.revolute_only = true;
  const std::string file =
      (std::filesystem::temp_directory_path() /
       ("allmin_scaling_" + std::to_string(key) + "_" + std::to_string(getpid()) + ".yaml"))
          .string();
  std::ofstream(file) << test::random_tree_yaml(rng, options);
  models.emplace_back(key, std::make_unique<Model>(load_model(file)));
  std::filesystem::remove(file);
  return *models.back().second;
}

// The full right-hand side of a random model (no muscles). Args = {DoFs, 1 chain / 0 tree}.
void BM_RhsDofs(benchmark::State& state) {
  state.SetLabel(state.range(1) ? "chain" : "tree");
  time_rhs(state, random_model(static_cast<int>(state.range(0)), state.range(1) != 0));
}
BENCHMARK(BM_RhsDofs)->ArgsProduct({{5, 10, 20, 40, 80}, {1, 0}});

// 0.2 s of the chain's passive swing under gravity from q = 0 at rest (joint limits on, the
// default integrator: CVODE BDF, structured Jacobian, Schur solver, rtol 1e-6, atol 1e-8).
// Counters per run: steps, right-hand sides, Jacobians and the wall time per step [us].
// Args = {DoFs, 1 chain / 0 tree}.
void BM_RunDofs(benchmark::State& state) {
  state.SetLabel(state.range(1) ? "chain" : "tree");
  const Model& model = random_model(static_cast<int>(state.range(0)), state.range(1) != 0);
  Simulation sim(model);
  const VecX y0 = VecX::Zero(sim.layout().size);
  IntegratorStats stats;
  double wall = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    sim.reset(0, y0);
    for (int k = 1; k <= 20; ++k) sim.advance_to(0.01 * k);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats = sim.stats();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = 0.2 * runs / wall;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["dofs"] = model.nv;
  state.counters["us_per_step"] = 1e6 * wall / (runs * static_cast<double>(stats.steps));
}
BENCHMARK(BM_RunDofs)
    ->ArgsProduct({{5, 10, 20, 40, 80}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A batch of N independent arm-flexion runs (0.5 s each, the scenario's own integrator) over
// T threads. Args = {N, T}. Counter sim_s_per_wall_s: simulated seconds of the whole batch per
// wall second (the throughput); per iteration, T threads start, take runs of the batch until
// none is left, and are joined (thread start-up is inside the timing).
void BM_Batch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), nthreads = static_cast<int>(state.range(1));
  const LoadedScenario& loaded = scenario(0);
  std::atomic<bool> failed{false};
  for (auto _ : state) {
    std::atomic<int> next{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < nthreads; ++t) {
      threads.emplace_back([&] {
        while (next++ < n) {
          if (!run_scenario(loaded.model, loaded.scenario, "").complete) failed = true;
        }
      });
    }
    for (std::thread& t : threads) t.join();
  }
  if (failed) state.SkipWithError("a run failed");
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(loaded.scenario.duration * n * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["runs"] = n;
  state.counters["threads"] = nthreads;
}
BENCHMARK(BM_Batch)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({4, 1})
    ->Args({4, 2})
    ->Args({8, 1})
    ->Args({8, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace allmin::bench
