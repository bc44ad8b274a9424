// Fuzz target `scenario`: the input is a scenario file (allmin-scenario/1 YAML), optionally
// followed by files beside it (fuzz_support.hpp: `==> stim.csv <==` parts, e.g. a stimulation
// CSV or a model file the scenario names). It is loaded as `allmin simulate` loads it (the
// model it names, usually the bundled one, then every section); a scenario that loads is then
// checked as a Simulation would check it (compile_environment) and its results columns named.
// The run itself is not fuzzed: it is bounded by the run helper's limits, not by input size.
#include "allmin/scenario/results_schema.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/simulation/environment.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fuzz = allmin::fuzz;
  const auto dir = fuzz::fresh_scratch_dir();
  const auto file = dir / "scenario.yaml";
  const std::vector<fuzz::Part> parts = fuzz::split_parts(fuzz::as_text(data, size));
  for (size_t i = 1; i < parts.size(); ++i) fuzz::write_file(dir / parts[i].name, parts[i].text);
  fuzz::write_file(file, parts[0].text);
  fuzz::expect_clean_error([&] {
    const allmin::LoadedScenario loaded = allmin::load_scenario(file);
    allmin::compile_environment(loaded.model,
                                allmin::scenario_environment(loaded.model, loaded.scenario));
    allmin::results_schema(loaded.model, loaded.scenario);
  });
  return 0;
}
