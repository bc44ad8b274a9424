#include "allmin/scenario/scenario.hpp"

#include <cmath>
#include <sstream>

#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/parse_model.hpp"
#include "allmin/model_file/yaml_reader.hpp"
#include "allmin/scenario/overrides.hpp"
#include "allmin/scenario/sections.hpp"
#include "scenario/section_helpers.hpp"

namespace allmin {
namespace {

// The most output rows of a run: 200 s at 1 kHz; 3.7 kB per row of results.csv for the
// bundled model with contacts (output_rate: 2147483648 wrote 915 MB in 8 s).
constexpr double kMaxRows = 2e5;

// The sections in dependency order: the root edits the model before it is compiled, the
// sections that name bodies, DoFs or muscles need the compiled model, and the controllers
// check their delays against the integrator.
LoadedScenario read_sections(const std::string& file, const YAML::Node& root) {
  using scenario_yaml::present;
  const yaml::Reader reader(file);
  yaml::MapReader top(
      reader, root, "",
      {"format", "description", "model", "root", "duration", "output_rate", "integrator", "forces",
       "initial", "stimulation", "contacts", "belts", "loads", "outputs", "controllers"});
  const YAML::Node format = top.required("format");
  if (reader.string(format, "format") != "allmin-scenario/1") {
    reader.fail(format, "format", "expected 'allmin-scenario/1'");
  }
  Scenario s;
  s.file = file;
  s.model_file = read_model_ref(reader, present(top, "model"));
  ModelSpec spec = parse_model_yaml(s.model_file);
  if (const YAML::Node n = present(top, "root"))
    s.root_motion = read_root(reader, n, spec, s.vehicle_motion);
  Model model = compile_model(spec);

  // Durations from 1 us (below it the integrator's first step is round-off: 1e-308 s gave a
  // row of NaN) to 1e4 s (hours of wall time at about real time).
  const YAML::Node duration = top.required("duration");
  s.duration = reader.positive(duration, "duration");
  scenario_yaml::in_range(reader, duration, "duration", {1e-6, 1e4, "s"});
  if (const YAML::Node n = present(top, "output_rate")) {
    // Up to 1 MHz (an output step of 1 us, the shortest duration) and at most kMaxRows rows.
    s.output_rate = reader.positive(n, "output_rate");
    scenario_yaml::in_range(reader, n, "output_rate", {0, 1e6, "Hz"});
    const double rows = std::ceil(s.duration * s.output_rate - 1e-9) + 1;
    if (rows > kMaxRows) {
      std::ostringstream rule;
      rule << "gives " << rows << " rows over duration " << s.duration << " s, more than "
           << kMaxRows << " (about 0.7 GB of results.csv for the bundled model)";
      reader.fail(n, "output_rate", rule.str());
    }
  }
  if (const YAML::Node n = present(top, "integrator")) s.integrator = read_integrator(reader, n);
  if (const YAML::Node n = present(top, "forces")) read_forces(reader, n, s);
  s.initial_q = default_initial_q(model);
  if (const YAML::Node n = present(top, "initial")) read_initial(reader, n, model, s);
  const YAML::Node stimulation = present(top, "stimulation");
  s.stimulation =
      stimulation ? read_stimulation(reader, stimulation, model) : default_stimulation(model);
  if (const YAML::Node n = present(top, "contacts")) {
    s.contacts = read_contacts(reader, n, model);
    // Scenarios with contacts settle unless initial.settle says otherwise.
    if (!s.settle.given && !s.contacts.pairs.empty()) {
      s.settle.enabled = true;
      s.settle.loc = yaml::loc_of(n);
    }
  }
  if (const YAML::Node n = present(top, "belts")) s.belts = read_belts(reader, n, model, s);
  if (const YAML::Node n = present(top, "loads")) s.loads = read_loads(reader, n, model);
  if (const YAML::Node n = present(top, "outputs")) read_outputs(reader, n, model, s);
  if (const YAML::Node n = present(top, "controllers")) {
    s.controllers = read_controllers(reader, n, "controllers", model, s.integrator);
  }
  return {std::move(model), std::move(s)};
}

}  // namespace

LoadedScenario load_scenario(const std::string& file) {
  return read_scenario(file, yaml::load_file(file), {});
}

LoadedScenario load_scenario(const std::string& file,
                             const std::vector<ScenarioOverride>& overrides) {
  return read_scenario(file, yaml::load_file(file), overrides);
}

LoadedScenario read_scenario(const std::string& file, YAML::Node tree,
                             const std::vector<ScenarioOverride>& overrides) {
  if (!tree.IsMap()) {
    yaml::Reader(file).fail(tree, "(top level)", "a scenario file is a YAML mapping");
  }
  if (overrides.empty()) return read_sections(file, tree);
  apply_overrides(file, tree, overrides);
  try {
    return read_sections(file, tree);
  } catch (const ModelError& e) {
    throw attribute_override_error(e, file, overrides);
  }
}

}  // namespace allmin
