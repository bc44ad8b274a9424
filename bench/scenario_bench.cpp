// The example scenarios end to end (scenarios/*.yaml, no files written) with each integrator,
// and the share of one right-hand side's time per stage on states of the braking run.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/joint_limits/joint_limits.hpp"
#include "allmin/loads/prescribed_loads.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/multibody/root_motion.hpp"
#include "allmin/muscles/muscle_forces.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/simulation/block_schur_solver.hpp"
#include "allmin/simulation/jacobian.hpp"
#include "allmin/simulation/simulation.hpp"
#include "bench_runs.hpp"

namespace allmin::bench {
namespace {

const char* const kScenarios[] = {"arm-flexion",         "braking",
                                  "braking-passive",     "relaxed-sitting",
                                  "forearm-lambda-hold", "standing"};

const LoadedScenario& scenario(int index) {
  static std::vector<LoadedScenario> loaded = [] {
    std::vector<LoadedScenario> out;
    for (const char* name : kScenarios) {
      out.push_back(load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/" + name + ".yaml"));
    }
    return out;
  }();
  return loaded[index];
}

// One whole run per iteration (as `allmin simulate` does it, without writing files). Counters:
// real-time factor, steps and right-hand sides per run. Arguments: scenario, integrator
// (0 = the scenario's own, 1 = arkode_erk at the same tolerances).
void BM_Scenario(benchmark::State& state) {
  const LoadedScenario& loaded = scenario(static_cast<int>(state.range(0)));
  Scenario s = loaded.scenario;
  if (state.range(1) == 1) s.integrator.kind = IntegratorKind::arkode_erk;
  state.SetLabel(std::string(kScenarios[state.range(0)]) + " " +
                 std::string(to_string(s.integrator.kind)));
  time_runs(state, loaded.model, s);
}
BENCHMARK(BM_Scenario)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Braking with the Newton-matrix variants, in one run so that they compare as ratios.
// Args = {jacobian (0 difference quotients, 1 structured), linear solver (0 dense, 1 Schur),
// tolerances (0: the scenario's rtol 1e-6, atol 1e-8; 1: rtol 1e-5, atol 1e-7, BDF order
// <= 2), scenario (2 braking-passive, 1 braking with lambda-controlled spine muscles)}.
void BM_BrakingNewton(benchmark::State& state) {
  const LoadedScenario& loaded = scenario(static_cast<int>(state.range(3)));
  state.SetLabel(kScenarios[state.range(3)]);
  Scenario s = loaded.scenario;
  s.integrator.jacobian = static_cast<JacobianMethod>(state.range(0));
  s.integrator.linear_solver = static_cast<LinearSolverKind>(state.range(1));
  if (state.range(2) == 1) {
    s.integrator.rtol = 1e-5;
    s.integrator.atol = 1e-7;
    s.integrator.max_order = 2;
  }
  time_runs(state, loaded.model, s);
}
BENCHMARK(BM_BrakingNewton)
    ->Args({0, 0, 0, 2})
    ->Args({0, 1, 0, 2})
    ->Args({1, 0, 0, 2})
    ->Args({1, 1, 0, 2})
    ->Args({1, 1, 1, 2})
    ->Args({0, 0, 0, 1})
    ->Args({1, 1, 0, 1})
    ->Args({1, 1, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

Environment braking_environment(const LoadedScenario& loaded) {
  Environment e;
  e.contacts = loaded.scenario.contacts;
  e.root_motion.emplace(loaded.scenario.vehicle_motion, loaded.model.root_rotation,
                        loaded.model.root_position);
  e.integrator = loaded.scenario.integrator;
  return compile_environment(loaded.model, std::move(e));
}

// The passive braking run's states every 10 ms, with its simulation set-up, for the stage timings.
struct BrakingStates {
  const LoadedScenario& loaded = scenario(2);  // braking-passive
  // The right-hand side's environment for these states: the vehicle's motion, the scenario's
  // contacts.
  Environment environment = braking_environment(loaded);
  std::vector<VecX> y;
  std::vector<double> t;
  BrakingStates() {
    Simulation sim(loaded.model, environment);
    sim.excitation().setConstant(0.01);
    sim.reset(0, sim.rest_state(loaded.scenario.initial_q, loaded.scenario.initial_gamma));
    for (int k = 1; k <= 80; ++k) {
      t.push_back(0.01 * k);
      y.push_back(sim.advance_to(0.01 * k));
    }
  }
};

const BrakingStates& braking_states() {
  static const BrakingStates states;
  return states;
}

// Stage by stage: each state's workspace is prepared by one whole right-hand side (untimed,
// before the loop), then the timed stage reruns on it; every stage is repeatable on the same
// inputs, so it does the work it does inside the right-hand side.
enum Stage { kKinematics, kPaths, kMuscles, kLimits, kContact, kDynamics, kWhole };

void BM_BrakingStage(benchmark::State& state) {
  const BrakingStates& b = braking_states();
  const Model& model = b.loaded.model;
  const Environment& environment = b.environment;
  const ContactModel& contacts = environment.contacts;
  const Stage stage = static_cast<Stage>(state.range(0));
  static const char* const kNames[] = {"kinematics (root motion, position, velocity)",
                                       "muscle paths + velocities",
                                       "muscles + activation + generalized forces",
                                       "joint limits",
                                       "contact (10 pairs)",
                                       "forward dynamics",
                                       "whole right-hand side"};
  state.SetLabel(kNames[stage]);
  Workspace workspace(model, environment);
  ContactData& contact_data = workspace.contact;
  const StateLayout layout = state_layout(model, environment);
  VecX ydot(layout.size);
  std::vector<Data> prepared;
  for (size_t i = 0; i < b.y.size(); ++i) {
    prepared.emplace_back(model);
    prepared.back().muscle_excitation.setConstant(0.01);
    evaluate_rhs(model, environment, prepared.back(), workspace, b.t[i], b.y[i].data(),
                 ydot.data());
  }
  size_t i = 0;
  for (auto _ : state) {
    const VecX& y = b.y[i];
    Data& data = prepared[i];
    const Eigen::Map<const VecX> q(y.data() + layout.q, model.nq),
        qd(y.data() + layout.qd, model.nv);
    switch (stage) {
      case kKinematics:
        environment.root_motion->apply(b.t[i], data);
        kinematics_position(model, data, q);
        kinematics_velocity(model, data, qd);
        break;
      case kPaths:
        muscle_paths(model, data);
        muscle_velocities(model, data, qd);
        break;
      case kMuscles:
        muscle_forces(model, data);
        activation_rates(model, data);
        muscle_generalized_forces(model, data);
        break;
      case kLimits:
        joint_limit_forces(model, q, qd, data.joint_limit_force);
        break;
      case kContact:
        data.body_applied_wrench = data.body_external_wrench;
        contact_forces(model, contacts, data, contact_data, y.data() + layout.contact,
                       ydot.data() + layout.contact);
        break;
      case kDynamics:
        forward_dynamics_after_kinematics(model, data, data.generalized_force);
        break;
      case kWhole:
        evaluate_rhs(model, environment, data, workspace, b.t[i], y.data(), ydot.data());
        break;
    }
    benchmark::DoNotOptimize(data.qdd.data());
    benchmark::ClobberMemory();
    i = (i + 1) % b.y.size();
  }
}
BENCHMARK(BM_BrakingStage)->DenseRange(kKinematics, kWhole);

// The implicit integrator's Newton algebra per call, on the braking-passive states: the
// structured Jacobian (its right-hand sides included), the block-Schur factorization of the
// Newton matrix I - gamma J (gamma = 1 ms, a typical BDF step), and one solve with it.
enum NewtonPart { kJacobian, kFactorize, kRefactorize, kSolve };

void BM_BrakingNewtonAlgebra(benchmark::State& state) {
  const BrakingStates& b = braking_states();
  const Model& model = b.loaded.model;
  const Environment& environment = b.environment;
  const NewtonPart part = static_cast<NewtonPart>(state.range(0));
  static const char* const kNames[] = {"structured Jacobian", "Schur factorization of I - gJ",
                                       "Schur refactorization, same J, new g", "Schur solve"};
  state.SetLabel(kNames[part]);
  Workspace workspace(model, environment);
  const StateLayout layout = state_layout(model, environment);
  const int n = layout.size;
  Data data(model);
  StructuredJacobian jacobian(model, environment, workspace);
  BlockSchurSolver solver(n, jacobian.local_blocks(), jacobian.kinematic_pairs());
  const RhsFunction rhs = [&](double t, const double* y, double* ydot) {
    data.muscle_excitation.setConstant(0.01);
    evaluate_rhs(model, environment, data, workspace, t, y, ydot);
  };
  const RhsFunction same_positions_rhs = [&](double t, const double* y, double* ydot) {
    data.muscle_excitation.setConstant(0.01);
    evaluate_rhs_same_positions(model, environment, data, workspace, t, y, ydot);
  };
  const auto open_loop = [](double, VecX& u) { u.setConstant(0.01); };
  // Per state: J, prepared outside the timed loop for the later parts, whose Newton matrix
  // I - g J the solver reads from J (as the integrator has it factor them).
  std::vector<Eigen::MatrixXd> jacobians(b.y.size(), Eigen::MatrixXd(n, n));
  Eigen::MatrixXd J(n, n);
  VecX ydot(n), rhs_vector = VecX::Ones(n), x(n);
  for (size_t i = 0; i < b.y.size(); ++i) {
    rhs(b.t[i], b.y[i].data(), ydot.data());
    jacobian.evaluate(data, rhs, open_loop, b.t[i], b.y[i].data(), jacobians[i].data());
  }
  constexpr double g = 1e-3;
  if (part == kSolve) solver.factorize_newton(jacobians[0].data(), g);
  size_t i = 0;
  long rhs_calls = 0;
  for (auto _ : state) {
    switch (part) {
      case kJacobian:
        rhs_calls += jacobian.evaluate(data, rhs, open_loop, b.t[i], b.y[i].data(), J.data(),
                                       same_positions_rhs);  // as Simulation does
        benchmark::DoNotOptimize(J.data());
        break;
      case kFactorize:  // a new J: its nonzero pattern is found
        benchmark::DoNotOptimize(solver.factorize_newton(jacobians[i].data(), g));
        break;
      case kRefactorize:  // CVODE's refactorizations between Jacobians: the pattern reused
        state.PauseTiming();
        solver.factorize_newton(jacobians[i].data(), g);
        state.ResumeTiming();
        benchmark::DoNotOptimize(solver.factorize_newton(jacobians[i].data(), 1.3 * g, true));
        break;
      case kSolve:  // with the factorization of the first state (pausing costs as much)
        x = rhs_vector;
        solver.solve(x.data());
        benchmark::DoNotOptimize(x.data());
        break;
    }
    benchmark::ClobberMemory();
    i = (i + 1) % b.y.size();
  }
  if (part == kJacobian) {
    state.counters["rhs_per_call"] =
        static_cast<double>(rhs_calls) / static_cast<double>(state.iterations());
  }
}
BENCHMARK(BM_BrakingNewtonAlgebra)->DenseRange(kJacobian, kSolve);

}  // namespace
}  // namespace allmin::bench
