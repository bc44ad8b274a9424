// MuJoCo 2.2 (Debian's libmujoco-dev) as a peer, on the MJCF export of the bundled model
// (to_mjcf, in process; loaded from memory through MuJoCo's virtual file system). What is
// simulated (bench/README.md, "Peers"):
// - BM_Peer_MuJoCo_Passive: the passive motion of passive_motion.hpp (gravity only: limits,
//   passive forces, actuation and contact disabled), the dynamics MuJoCo shares with us to
//   ~1e-12, at its default 2 ms step and at 1 ms, with its semi-implicit Euler and its RK4.
//   Per iteration 1 simulated second; counters: time per mj_step, real-time factor, and the
//   run's joint-angle error against the reference (computed once, not timed);
// - BM_Peer_Ours_MatchMuJoCo: ours on the same motion at the cheapest setting that is at least
//   as accurate as each MuJoCo configuration (match_erk, match_fixed_step);
// - BM_Peer_MuJoCo_Muscles (cost only): MuJoCo's whole exported model from the same state,
//   its 36 rigid-tendon muscles at control 0.2, joint limits and springs on. Different
//   dynamics from ours: compare its cost per step only;
// - BM_Peer_Ours_MusclesOn (context): our whole model (36 Haeufle MTUs with Hatze activation,
//   joint limits) from the same posture and velocities, through Simulation.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "allmin/export/mjcf_export.hpp"
#include "allmin/simulation/simulation.hpp"
#include "bench_states.hpp"
#include "passive_motion.hpp"

namespace allmin::bench {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Removes <tag>...</tag> from an MJCF document.
std::string without_section(std::string xml, const std::string& tag) {
  const size_t begin = xml.find("<" + tag + ">");
  const std::string close = "</" + tag + ">";
  const size_t end = xml.find(close, begin);
  if (begin == std::string::npos || end == std::string::npos) {
    throw std::runtime_error("MJCF export without <" + tag + ">");
  }
  return xml.erase(begin, end + close.size() - begin);
}

mjModel* load_from_memory(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "allmin.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make a VFS file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return m;
}

// The export loaded once; every run copies it (mj_copyModel) to set its own options. Without
// paths: the same document less its 36 spatial tendons and muscle actuators (the skeleton
// alone, as our passive right-hand side; MuJoCo computes every tendon's length and Jacobian
// in each step even when actuation is disabled).
const mjModel* exported_model(bool with_paths) {
  static const std::unique_ptr<mjModel, ModelDeleter> full(
      load_from_memory(to_mjcf(bundled_model())));
  static const std::unique_ptr<mjModel, ModelDeleter> skeleton(load_from_memory(
      without_section(without_section(to_mjcf(bundled_model()), "actuator"), "tendon")));
  return with_paths ? full.get() : skeleton.get();
}

int warning_count(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

const char* integrator_name(int integrator) {
  return integrator == mjINT_RK4 ? "RK4" : "Euler";
}

// One MuJoCo configuration: integrator (mjINT_EULER, mjINT_RK4), step h, and either the
// passive skeleton (with or without the tendons) or the whole model with every muscle at
// control `ctrl`.
class MujocoRun {
 public:
  MujocoRun(int integrator, double h, bool passive, bool with_paths = true, double ctrl = 0)
      : m_(mj_copyModel(nullptr, exported_model(with_paths))), ctrl_(ctrl) {
    m_->opt.integrator = integrator;
    m_->opt.timestep = h;
    if (passive) {
      m_->opt.disableflags |= mjDSBL_LIMIT | mjDSBL_PASSIVE | mjDSBL_ACTUATION | mjDSBL_CONTACT;
    }
    d_.reset(mj_makeData(m_.get()));
    steps_ = std::lround(kPassiveDuration / h);
    steps_per_sample_ = std::lround(kPassiveSample / h);
    const Model& model = bundled_model();
    for (int dof = 0; dof < model.nv; ++dof) {
      const int j = mj_name2id(m_.get(), mjOBJ_JOINT, model.dof_names[dof].c_str());
      if (j < 0) throw std::runtime_error("MuJoCo: no joint " + model.dof_names[dof]);
      qpos_of_.push_back(m_->jnt_qposadr[j]);
      dof_of_.push_back(m_->jnt_dofadr[j]);
    }
    samples_.assign(kPassiveSamples, Eigen::VectorXd(model.nv));
  }

  // 1 s from the passive motion's initial state; returns q at the samples.
  const std::vector<Eigen::VectorXd>& run() {
    mjModel* m = m_.get();
    mjData* d = d_.get();
    mj_resetData(m, d);
    const PassiveMotion& motion = passive_motion();
    const int nv = static_cast<int>(qpos_of_.size());
    for (int dof = 0; dof < nv; ++dof) {
      d->qpos[qpos_of_[dof]] = motion.q0[dof];
      d->qvel[dof_of_[dof]] = motion.qd0[dof];
    }
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = ctrl_;
    for (long s = 1; s <= steps_; ++s) {
      mj_step(m, d);
      if (s % steps_per_sample_ == 0) {
        Eigen::VectorXd& q = samples_[s / steps_per_sample_ - 1];
        for (int dof = 0; dof < nv; ++dof) q[dof] = d->qpos[qpos_of_[dof]];
      }
    }
    return samples_;
  }
  long steps() const { return steps_; }
  int warnings() const { return warning_count(d_.get()); }

 private:
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
  double ctrl_;
  long steps_ = 0, steps_per_sample_ = 0;
  std::vector<int> qpos_of_, dof_of_;
  std::vector<Eigen::VectorXd> samples_;
};

// MuJoCo's passive-motion error (rad) for (integrator, step in µs), computed once (with the
// tendons; without them the motion is the same, which this checks).
double mujoco_error(int integrator, long step_us) {
  static std::map<std::pair<int, long>, double> cache;
  const auto [it, inserted] = cache.try_emplace({integrator, step_us}, 0.0);
  if (inserted) {
    const double h = 1e-6 * static_cast<double>(step_us);
    MujocoRun run(integrator, h, true, true), skeleton(integrator, h, true, false);
    it->second = max_q_error(run.run());
    const std::vector<Eigen::VectorXd>& a = run.run();
    const std::vector<Eigen::VectorXd>& b = skeleton.run();
    double difference = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      difference = std::max(difference, (a[k] - b[k]).cwiseAbs().maxCoeff());
    }
    std::fprintf(stderr,
                 "MuJoCo %d %s h = %ld us: passive-motion error %.2e rad (without tendons: "
                 "differs by %.1e rad)\n",
                 mj_version(), integrator_name(integrator), step_us, it->second, difference);
  }
  return it->second;
}

// The fastest repetition, besides Google Benchmark's mean, median, stddev and cv: on a shared
// machine, other jobs only ever add time (bench/peer_ratios.py --statistic min).
double fastest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

void time_per_step_counters(benchmark::State& state, long steps) {
  state.counters["s_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.counters["real_time_factor"] =
      benchmark::Counter(kPassiveDuration, benchmark::Counter::kIsIterationInvariantRate);
}

// Args: {integrator (0 Euler, 1 RK4), step in µs, 1 with the tendons / 0 skeleton only}.
void BM_Peer_MuJoCo_Passive(benchmark::State& state) {
  const int integrator = static_cast<int>(state.range(0));
  const long step_us = static_cast<long>(state.range(1));
  const bool with_paths = state.range(2) == 1;
  const double error = mujoco_error(integrator, step_us);
  MujocoRun run(integrator, 1e-6 * static_cast<double>(step_us), true, with_paths);
  for (auto _ : state) benchmark::DoNotOptimize(run.run().data());
  if (run.warnings() > 0) state.SkipWithError("MuJoCo warned (unstable?)");
  time_per_step_counters(state, run.steps());
  state.counters["err_rad"] = error;
  state.SetLabel(std::string("passive, ") + integrator_name(integrator) +
                 (with_paths ? ", 36 tendons computed" : ", skeleton only"));
}
BENCHMARK(BM_Peer_MuJoCo_Passive)
    ->ArgsProduct({{mjINT_EULER, mjINT_RK4}, {2000, 1000}, {1, 0}})
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

// Args: {MuJoCo integrator, MuJoCo step in µs, ours (0 ERK, 1 fixed-step RK4)}.
void BM_Peer_Ours_MatchMuJoCo(benchmark::State& state) {
  const int integrator = static_cast<int>(state.range(0));
  const long step_us = static_cast<long>(state.range(1));
  const double peer_error = mujoco_error(integrator, step_us);
  const Match match = state.range(2) == 0 ? match_erk(peer_error) : match_fixed_step(peer_error);
  if (!match.found) {
    state.SkipWithError("no setting of ours is as accurate");
    for (auto _ : state) {
    }
    return;
  }
  OursPassive ours(match.settings);
  for (auto _ : state) benchmark::DoNotOptimize(ours.run().data());
  const IntegratorStats stats = ours.stats();
  state.counters["real_time_factor"] =
      benchmark::Counter(kPassiveDuration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["err_rad"] = match.error;
  state.counters["peer_err_rad"] = peer_error;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  char label[120];
  std::snprintf(label, sizeof label, "%s, matches MuJoCo %s %.0f ms",
                describe(match.settings).c_str(), integrator_name(integrator),
                1e-3 * static_cast<double>(step_us));
  state.SetLabel(label);
}
BENCHMARK(BM_Peer_Ours_MatchMuJoCo)
    ->ArgsProduct({{mjINT_EULER, mjINT_RK4}, {2000, 1000}, {0, 1}})
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

// Cost only (different muscle model). Args: {integrator, step in µs}.
void BM_Peer_MuJoCo_Muscles(benchmark::State& state) {
  const int integrator = static_cast<int>(state.range(0));
  MujocoRun run(integrator, 1e-6 * static_cast<double>(state.range(1)), false, true, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(run.run().data());
  if (run.warnings() > 0) state.SkipWithError("MuJoCo warned (unstable?)");
  time_per_step_counters(state, run.steps());
  state.SetLabel(std::string("cost only: rigid-tendon muscles at ctrl 0.2, limits on, ") +
                 integrator_name(integrator));
}
BENCHMARK(BM_Peer_MuJoCo_Muscles)
    ->Args({mjINT_EULER, 2000})
    ->Args({mjINT_EULER, 1000})
    ->Args({mjINT_RK4, 2000})
    ->Args({mjINT_RK4, 1000})
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

// Context: our whole model from the same posture and velocities, muscles at their static
// equilibrium for calcium 0.01 and stimulated at 0.01. Args: {0 CVODE BDF (structured
// Jacobian, Schur; rtol 1e-6, atol 1e-8: the defaults), 1 ARKODE ERK (same tolerances)}.
void BM_Peer_Ours_MusclesOn(benchmark::State& state) {
  const Model& model = bundled_model();
  const PassiveMotion& motion = passive_motion();
  IntegratorSettings settings;
  if (state.range(0) == 1) settings.kind = IntegratorKind::arkode_erk;
  Environment environment;
  environment.integrator = settings;
  Simulation sim(model, environment);
  Eigen::VectorXd y0 = sim.rest_state(motion.q0, 0.01);
  y0.segment(sim.layout().qd, model.nv) = motion.qd0;
  sim.excitation().setConstant(0.01);
  for (auto _ : state) {
    sim.reset(0, y0);
    for (int k = 1; k <= kPassiveSamples; ++k) sim.advance_to(kPassiveSample * k);
  }
  const IntegratorStats stats = sim.stats();
  state.counters["real_time_factor"] =
      benchmark::Counter(kPassiveDuration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.SetLabel(std::string("muscles + limits on, ") + (state.range(0) == 1 ? "ERK" : "BDF") +
                 " rtol 1e-6 atol 1e-8");
}
BENCHMARK(BM_Peer_Ours_MusclesOn)
    ->Arg(0)
    ->Arg(1)
    ->ComputeStatistics("min", fastest)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace allmin::bench
