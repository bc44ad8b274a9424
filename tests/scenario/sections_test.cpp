// The scenario's section readers (scenario/sections.hpp) read a section from a YAML node of
// any origin (here built in memory, as the Python binding's dicts will be), with the errors of
// a scenario file.
#include "allmin/scenario/sections.hpp"

#include <gtest/gtest.h>

#include "allmin/model_file/load_model.hpp"

namespace allmin {
namespace {

const yaml::Reader kReader("inline.yaml");

std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Sections, Integrator) {
  const IntegratorSettings s =
      read_integrator(kReader, YAML::Load("{kind: cvode_bdf, rtol: 1e-7, max_order: 3}"));
  EXPECT_EQ(s.kind, IntegratorKind::cvode_bdf);
  EXPECT_EQ(s.rtol, 1e-7);
  EXPECT_EQ(s.max_order, 3);
  EXPECT_EQ(s.atol, IntegratorSettings{}.atol);
  EXPECT_EQ(
      error_of([] { read_integrator(kReader, YAML::Load("{kind: arkode_erk, max_order: 3}")); }),
      "inline.yaml:1:31: error: integrator.max_order: only for kind cvode_bdf");
  EXPECT_NE(error_of([] {
              read_integrator(kReader, YAML::Load("{max_steps: 2.5}"));
            }).find("integrator.max_steps: must be a whole number"),
            std::string::npos);
}

TEST(Sections, StimulationAndContactsNeedTheModel) {
  const Model model = load_model(bundled_model_path());
  const std::vector<PiecewiseLinear<double>> u = read_stimulation(
      kReader, YAML::Load("{default: 0.02, EF_r: {ramp: {start: 0, end: 0.2, from: 0, to: 1}}}"),
      model);
  ASSERT_EQ(u.size(), static_cast<size_t>(model.nmuscle()));
  EXPECT_DOUBLE_EQ(u[model.muscle_id("EF_r")].value(0.1), 0.5);
  EXPECT_DOUBLE_EQ(u[model.muscle_id("EE_r")].value(0.1), 0.02);
  EXPECT_EQ(error_of([&] { read_stimulation(kReader, YAML::Load("{EX_r: 0.5}"), model); }),
            "inline.yaml:1:2: error: stimulation.EX_r: no muscle named 'EX_r' (did you mean "
            "'EF_r'?)");

  const std::string foot = model.body_names.back();
  const ContactModel c = read_contacts(
      kReader,
      YAML::Load("{planes: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}], spheres: "
                 "[{name: s, body: " +
                 foot + ", center: [0, 0, 0], radius: 0.03}], pairs: [{sphere: s, plane: floor}]}"),
      model);
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.spheres[0].body, model.body_id(foot));
  EXPECT_NE(error_of([&] {
              read_contacts(kReader,
                            YAML::Load("{planes: [{name: floor, point: [0, 0, 0], normal: [0, 0, "
                                       "1], frame: vehicle}]}"),
                            model);
            }).find("contacts.planes[0].frame: 'vehicle' needs a prescribed root"),
            std::string::npos);
}

// initial.settle: true / false / {tolerance, max_time}; the default follows the contacts.
TEST(Sections, InitialSettle) {
  const Model model = load_model(bundled_model_path());
  const auto read = [&](const std::string& text) {
    Scenario s;
    s.initial_q = default_initial_q(model);
    read_initial(kReader, YAML::Load(text), model, s);
    return s.settle;
  };
  EXPECT_FALSE(read("{gamma: 0.01}").given);
  EXPECT_FALSE(read("{gamma: 0.01}").enabled);
  const SettleSpec off = read("{settle: false}");
  EXPECT_TRUE(off.given);
  EXPECT_FALSE(off.enabled);
  EXPECT_TRUE(read("{settle: true}").enabled);
  const SettleSpec custom = read("{settle: {tolerance: 1e-4, max_time: 2}}");
  EXPECT_TRUE(custom.enabled);
  EXPECT_EQ(custom.settings.tolerance, 1e-4);
  EXPECT_EQ(custom.settings.max_time, 2);
  EXPECT_EQ(custom.settings.damping, SettleSettings{}.damping);
  EXPECT_EQ(custom.loc.line, 1);
  EXPECT_EQ(custom.loc.column, 10);

  EXPECT_EQ(error_of([&] { read("{settle: 3}"); }),
            "inline.yaml:1:10: error: initial.settle: expected true or false");
  EXPECT_NE(
      error_of([&] { read("{settle: [1]}"); }).find("inline.yaml:1:10: error: initial.settle"),
      std::string::npos);
  EXPECT_EQ(error_of([&] { read("{settle: {tolerance: -1e-3}}"); }),
            "inline.yaml:1:22: error: initial.settle.tolerance: must be positive, got -1e-3");
  EXPECT_EQ(error_of([&] { read("{settle: {max_time: 0}}"); }),
            "inline.yaml:1:21: error: initial.settle.max_time: must be positive, got 0");
  EXPECT_NE(error_of([&] { read("{settle: {tolerence: 1}}"); }).find("initial.settle.tolerence"),
            std::string::npos);
}

}  // namespace
}  // namespace allmin
