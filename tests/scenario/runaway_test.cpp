// Runaway bounds (scenario/diagnostics.hpp RunawayLimits) and run limits (issue 21, item 3): a
// state or force beyond its bound stops the run, named; integrator.max_steps bounds the whole
// run, a wall-time limit ends it; neither changes a run that stays within them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "allmin/scenario/diagnostics.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/simulation/state.hpp"

namespace allmin {
namespace {

LoadedScenario scenario_of(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << "format: allmin-scenario/1\nmodel: bundled\n" << text;
  return load_scenario(path);
}

// Each bound on a state set by hand: inside it nothing stops, beyond it the state is named.
TEST(Runaway, StatesBeyondTheirBoundsStopNamed) {
  const LoadedScenario l = scenario_of("bounds", "duration: 0.01\n");
  const Model& model = l.model;
  const StateLayout layout(model);
  const Eigen::VectorXd rest = Simulation(model).rest_state(l.scenario.initial_q, 0.01);
  const int root_nq = model.nq - model.njoint_coordinates();
  const int elbow = model.dof_id("elbow_r_flex_ext") - model.root_nv();
  const int ef = model.muscle_id("EF_r");
  const double l_opt = model.muscle_params.l_CEopt[ef];
  struct Case {
    int index;
    double inside, beyond;  // values on either side of the documented bound
    std::string quantity;
  };
  const Case cases[] = {
      {layout.q + root_nq + elbow, -12.5, -12.6, "q/elbow_r_flex_ext"},         // 4 pi = 12.566 rad
      {layout.qd + model.root_nv() + elbow, 999, 1001, "qd/elbow_r_flex_ext"},  // 1000 rad/s
      {layout.lce + ef, 4.9 * l_opt, 5.1 * l_opt, "lce/EF_r"},                  // 5 l_CEopt
      {layout.lce + ef, 1e-6 * l_opt, -1e-6 * l_opt, "lce/EF_r"},               // > 0
  };
  for (const Case& c : cases) {
    RunDiagnostics diagnostics(model, l.scenario);
    Eigen::VectorXd y = rest;
    y[c.index] = c.inside;
    EXPECT_EQ(diagnostics.check_state(0.1, y.data()), -1) << c.quantity;
    EXPECT_FALSE(diagnostics.stopped());
    y[c.index] = c.beyond;
    EXPECT_EQ(diagnostics.check_state(0.2, y.data()), c.index) << c.quantity;
    ASSERT_TRUE(diagnostics.stopped());
    EXPECT_EQ(diagnostics.stop_quantity(), c.quantity);
    EXPECT_EQ(diagnostics.stop().value, c.beyond);
    const std::string reason = diagnostics.stop_reason();
    EXPECT_NE(reason.find("at t = 0.2 s: state '" + c.quantity + "'"), std::string::npos) << reason;
  }
}

// A muscle force beyond 100 F_max stops (a warning alone at 2 F_max).
TEST(Runaway, MuscleForceBeyondItsBoundStops) {
  const LoadedScenario l = scenario_of("force", "duration: 0.01\n");
  const Model& model = l.model;
  RunDiagnostics diagnostics(model, l.scenario);
  Data data(model);
  ContactData contact(l.scenario.contacts);
  const int ef = model.muscle_id("EF_r");
  const double F_max = model.muscle_params.F_max[ef];
  data.muscle_force.setZero();
  data.muscle_force[ef] = 99 * F_max;
  diagnostics.check_forces(0.1, data, contact);
  EXPECT_FALSE(diagnostics.stopped());
  data.muscle_force[ef] = 101 * F_max;
  diagnostics.check_forces(0.2, data, contact);
  ASSERT_TRUE(diagnostics.stopped());
  EXPECT_EQ(diagnostics.stop_quantity(), "f/EF_r");
  EXPECT_EQ(diagnostics.stop_unit(), "N");
  EXPECT_EQ(diagnostics.stop().limit, 100 * F_max);
}

// A torque of 5 kN m on the free hand (no muscles, no joint limits) spins it past the bounds:
// the run stops there, every row written is within them, the summary names the state.
TEST(Runaway, DivergingRunStopsIncompleteWithTheReason) {
  const LoadedScenario l =
      scenario_of("spin",
                  "duration: 0.5\nforces: {muscles: false, joint_limits: false}\n"
                  "loads: [{name: spin, body: hand_r, torque: [0, 5000, 0], frame: world}]\n");
  RunTable table;
  const RunSummary s = run_scenario(l.model, l.scenario, "", nullptr, &table);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.stop.reason, "runaway");
  EXPECT_TRUE(s.stop.quantity.starts_with("q/") || s.stop.quantity.starts_with("qd/"))
      << s.stop.quantity;
  EXPECT_GT(std::abs(s.stop.value), s.stop.limit);
  EXPECT_LT(s.stop.time, 0.5);
  EXPECT_NE(s.error.find("beyond its runaway bound"), std::string::npos) << s.error;
  const size_t ncols = table.columns.size();
  EXPECT_EQ(table.values.size(), static_cast<size_t>(s.rows) * ncols);
  for (const double v : table.values) EXPECT_TRUE(std::isfinite(v));
}

// integrator.max_steps bounds the whole run (it was per output interval: arm-flexion takes
// hundreds of steps, fewer than 100 in every interval).
TEST(RunLimits, MaxStepsBoundsTheWholeRun) {
  LoadedScenario l = load_scenario(ALLMIN_SCENARIO_DIR "/arm-flexion.yaml");
  const RunSummary full = run_scenario(l.model, l.scenario, "");
  ASSERT_TRUE(full.complete);
  ASSERT_GT(full.steps, 200);
  l.scenario.integrator.max_steps = 100;
  const RunSummary s = run_scenario(l.model, l.scenario, "");
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.stop.reason, "max_steps");
  EXPECT_LE(s.steps, 100);
  EXPECT_NE(s.error.find("integrator.max_steps"), std::string::npos) << s.error;
  EXPECT_GT(s.rows, 0);  // the rows before the limit are kept
}

// A wall-time limit ends the run with its rows so far; a generous one changes nothing.
TEST(RunLimits, WallTimeLimitEndsTheRun) {
  const LoadedScenario l = load_scenario(ALLMIN_SCENARIO_DIR "/braking.yaml");
  RunLimits limits;
  limits.max_wall = 1e-3;
  const RunSummary s = run_scenario(l.model, l.scenario, "", nullptr, nullptr, {}, limits);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.stop.reason, "max_wall");
  EXPECT_LT(s.simulated_time, l.scenario.duration);
  RunTable plain, limited;
  run_scenario(l.model, l.scenario, "", nullptr, &plain);
  limits.max_wall = 1e4;
  const RunSummary t = run_scenario(l.model, l.scenario, "", nullptr, &limited, {}, limits);
  EXPECT_TRUE(t.complete);
  EXPECT_EQ(plain.values, limited.values);  // bit for bit
}

}  // namespace
}  // namespace allmin
