// The Simulation class's own checks of what a caller gives it.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "allmin/simulation/simulation.hpp"
#include "simulation_cases.hpp"

namespace allmin {
namespace {

// Breakpoints must be finite (a NaN would also break their sort): an error saying so.
TEST(Simulation, NonFiniteBreakpointIsAnError) {
  const test::SimulationCase c = test::arm_flexion_case();
  Simulation sim(c.model);
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    try {
      sim.set_breakpoints({0.1, bad});
      ADD_FAILURE() << "no error for " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("breakpoints must be finite"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace allmin
