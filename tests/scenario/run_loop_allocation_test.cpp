// The output loop of run_scenario allocates nothing per row: a Recorder, a SummaryAccumulator,
// a ResultsWriter (files and the in-memory table) and the run diagnostics' checks record rows
// with operator new counted (this binary replaces the global operator new).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <new>

#include "allmin/scenario/diagnostics.hpp"
#include "allmin/scenario/recorder.hpp"
#include "allmin/scenario/results_writer.hpp"
#include "counting_new.hpp"

namespace allmin {
namespace {

TEST(RunLoopAllocation, NonePerRow) {
  // relaxed-sitting has contacts, tracked points and path output: every part of a row.
  const LoadedScenario loaded =
      load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/relaxed-sitting.yaml");
  const Model& model = loaded.model;
  const Scenario& s = loaded.scenario;
  ASSERT_TRUE(s.write_paths);
  ASSERT_FALSE(s.points.empty());
  ASSERT_FALSE(s.contacts.pairs.empty());
  Simulation sim(model, scenario_environment(model, s));
  sim.reset(0, sim.rest_state(s.initial_q, s.initial_gamma));
  const ResultsSchema schema = results_schema(model, s);
  ResultsWriter writer(testing::TempDir() + "/allocation_run", true);
  RunTable table;
  constexpr long kRows = 40;
  writer.begin(model, schema, &table, kRows);
  Recorder recorder(model, s, schema);
  SummaryAccumulator accumulator(model, s);
  RunDiagnostics diagnostics(model, s);  // the run diagnostics' checks of every row, too
  const auto record = [&](double t) {
    recorder.record(t, sim);
    accumulator.add(t, sim.data(), sim.contact_data(), sim.workspace().belt, recorder.points());
    writer.write(recorder);
    EXPECT_EQ(diagnostics.check_state(t, sim.state().data()), -1);
    diagnostics.check_forces(t, sim.data(), sim.contact_data());
  };
  record(0);  // the first row sizes the reused line buffer
  record(0.001);
  counting = true;
  for (long k = 2; k < kRows; ++k) record(0.001 * static_cast<double>(k));
  counting = false;
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(table.values.size(), static_cast<size_t>(kRows) * schema.columns.size());
  EXPECT_EQ(accumulator.summary().rows, kRows);
}

// The run limits (Simulation::set_limits: the step budget set before each advance, the clock
// read in the right-hand side) add no allocation to the stepping: the same count as without.
TEST(RunLoopAllocation, RunLimitsAddNone) {
  const LoadedScenario loaded =
      load_scenario(std::string(ALLMIN_SCENARIO_DIR) + "/relaxed-sitting.yaml");
  const Model& model = loaded.model;
  const Scenario& s = loaded.scenario;
  const auto count = [&](bool limits) {
    Simulation sim(model, scenario_environment(model, s));
    if (limits) sim.set_limits(1000000, Simulation::Clock::now() + std::chrono::hours(1));
    sim.reset(0, sim.rest_state(s.initial_q, s.initial_gamma));
    sim.advance_to(0.01);
    allocations = 0;
    counting = true;
    for (int k = 2; k <= 20; ++k) sim.advance_to(0.01 * k);
    counting = false;
    return allocations;
  };
  EXPECT_EQ(count(true), count(false));
}

}  // namespace
}  // namespace allmin
