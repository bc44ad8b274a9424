// Dotted-key overrides (scenario/overrides.hpp) on a shipped scenario: each replaces or adds a
// value that the section readers then check as in the file; errors in an override name it.
#include "allmin/scenario/overrides.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>

#include "allmin/scenario/scenario.hpp"

namespace allmin {
namespace {

const std::string kBraking = std::string(ALLMIN_SCENARIO_DIR) + "/braking.yaml";

std::vector<ScenarioOverride> set(std::initializer_list<std::string> assignments) {
  std::vector<ScenarioOverride> out;
  for (const std::string& a : assignments) out.push_back(parse_override(a));
  return out;
}

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string load_error(std::initializer_list<std::string> assignments) {
  return error_of([&] { load_scenario(kBraking, set(assignments)); });
}

TEST(Overrides, FieldNames) {
  EXPECT_EQ(override_field("controllers.0.kp"), "controllers[0].kp");
  EXPECT_EQ(override_field("root.motion.acceleration"), "root.motion.acceleration");
  EXPECT_EQ(override_field("duration"), "duration");
}

TEST(Overrides, ParseAssignment) {
  const ScenarioOverride o = parse_override("root.position=[0, 0, 0.6]");
  EXPECT_EQ(o.key, "root.position");
  ASSERT_TRUE(o.value.IsSequence());
  EXPECT_EQ(o.value.size(), 3u);
  EXPECT_EQ(parse_override("description=a=b").value.Scalar(), "a=b");  // the first '=' splits
  EXPECT_THROW(parse_override("duration"), std::invalid_argument);
  EXPECT_THROW(parse_override("=1"), std::invalid_argument);
  EXPECT_THROW(parse_override("duration=[1"), std::invalid_argument);
  EXPECT_TRUE(parse_override("duration=").value.IsNull());  // YAML's null: the reader says more
}

// A --set value is YAML text and gets the files' checks (yaml_reader.hpp): a tag or a second
// document is refused, not silently dropped or ignored.
TEST(Overrides, ValueWithATagOrASecondDocumentIsRefused) {
  const auto message = [](const std::string& assignment) {
    try {
      parse_override(assignment);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("duration=!foo 3").find("YAML tag '!foo' is not supported"), std::string::npos)
      << message("duration=!foo 3");
  EXPECT_NE(message("duration=!!str 3").find("YAML tag '!!str'"), std::string::npos);
  EXPECT_NE(message("duration=1\n---\n2").find("second YAML document"), std::string::npos)
      << message("duration=1\n---\n2");
}

TEST(Overrides, ReplaceValuesListEntriesAndAddMapKeys) {
  const LoadedScenario plain = load_scenario(kBraking);
  const LoadedScenario o = load_scenario(
      kBraking, set({"controllers.0.kp=4", "duration=0.3",
                     "root.motion.acceleration=[[0,0,0],[0,0,0],[-5,0,0],[-5,0,0],[0,0,0]]",
                     "initial.posture.hip_r_flex_ext=-70", "initial.posture.lumbar_flex_ext=5",
                     "integrator.max_order=3"}));
  EXPECT_EQ(o.scenario.duration, 0.3);
  ASSERT_EQ(o.scenario.controllers.size(), 1u);
  for (const LambdaParameters& p : o.scenario.controllers[0].lambda) EXPECT_EQ(p.kp, 4);
  EXPECT_EQ(plain.scenario.controllers[0].lambda[0].kp, 3);
  const auto& a = o.scenario.vehicle_motion.linear_acceleration;
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[2].x(), -5);
  EXPECT_EQ(o.scenario.integrator.max_order, 3);
  const Model& m = o.model;
  const auto q_of = [&](const LoadedScenario& s, const char* dof) {
    return s.scenario.initial_q[m.nq - m.nv + m.dof_id(dof)];
  };
  constexpr double kDeg = std::numbers::pi / 180;
  EXPECT_DOUBLE_EQ(q_of(o, "hip_r_flex_ext"), -70 * kDeg);
  EXPECT_DOUBLE_EQ(q_of(o, "lumbar_flex_ext"), 5 * kDeg);  // not in the file: added
  EXPECT_EQ(q_of(plain, "lumbar_flex_ext"), 0);
  EXPECT_DOUBLE_EQ(q_of(o, "hip_l_flex_ext"), -80 * kDeg);  // the file's, untouched
}

TEST(Overrides, UnknownKeysAreTheReadersErrorsNamingTheOverride) {
  EXPECT_EQ(load_error({"controllers.0.kq=4"}),
            kBraking +
                ": error: override 'controllers.0.kq': unknown key 'kq' (did you mean "
                "'kp'?)");
  EXPECT_EQ(load_error({"initial.posture.hip_x_flex_ext=3"}),
            kBraking +
                ": error: override 'initial.posture.hip_x_flex_ext': no joint DoF named "
                "'hip_x_flex_ext' in the model");
  EXPECT_EQ(load_error({"durration=1"}),
            kBraking +
                ": error: override 'durration': unknown key 'durration' (did you mean "
                "'duration'?)");
}

TEST(Overrides, BadValuesNameTheOverrideAndTheFieldBelowIt) {
  EXPECT_EQ(load_error({"controllers.0.kp=fast"}),
            kBraking +
                ": error: override 'controllers.0.kp': expected a number, got 'fast' "
                "(units are set once, in `units`)");
  EXPECT_EQ(load_error({"root.motion.acceleration=[[0, 0, 0], [-9.81, 0, 0]]"}),
            kBraking +
                ": error: override 'root.motion.acceleration': needs 5 entries (one per "
                "time)");
  EXPECT_EQ(load_error({"root.motion={times: [0, 1], acceleration: [[0, 0], [0, 0, 0]]}"}),
            kBraking +
                ": error: override 'root.motion': root.motion.acceleration[0]: expected "
                "a list of 3 numbers, got a list");
}

TEST(Overrides, PathsThatDoNotExist) {
  EXPECT_EQ(load_error({"controllers.1.kp=4"}),
            kBraking +
                ": error: override 'controllers.1.kp': index 1 is out of range: "
                "'controllers' has 1 entry");
  EXPECT_EQ(load_error({"controllers.first.kp=4"}),
            kBraking +
                ": error: override 'controllers.first.kp': 'controllers' is a list: "
                "'first' is not an index");
  EXPECT_EQ(load_error({"duration.value=4"}),
            kBraking +
                ": error: override 'duration.value': 'duration' is a value ('0.8'), not "
                "a mapping or a list");
  EXPECT_EQ(load_error({"root..mode=fixed"}),
            kBraking +
                ": error: override 'root..mode': empty key part (keys are names joined "
                "by '.')");
}

// An error in the file itself keeps its line, also with overrides elsewhere.
TEST(Overrides, FileErrorsKeepTheirLine) {
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "overrides_file_error.yaml";
  std::ofstream(file) << "format: allmin-scenario/1\nduration: 0.1\ncontrollers:\n"
                         "  - {kind: lambda, muscles: [EF_r], kq: 3}\n";
  const std::string error = error_of([&] {
    load_scenario(file.string(), set({"controllers.0.kd=2", "duration=0.2"}));
  });
  EXPECT_EQ(error, file.string() +
                       ":4:37: error: controllers[0].kq: unknown key 'kq' (did you "
                       "mean 'kp'?)");
}

}  // namespace
}  // namespace allmin
