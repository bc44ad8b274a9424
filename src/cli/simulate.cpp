// `allmin simulate SCENARIO [-o DIR] [--strict] [--max-wall SECONDS] [--set KEY=VALUE ...]`.
// Exit status: 0 complete; 1 an input or output error; 2 the run stopped on a solver failure
// or a non-finite or runaway value (or --strict warnings); 3 a limit ended it early
// (integrator.max_steps, --max-wall). Results up to the stop are kept, summary.json says why.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "allmin/scenario/overrides.hpp"
#include "allmin/scenario/run.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {

int run_simulate(const SimulateOptions& options) {
  std::vector<ScenarioOverride> overrides;
  for (const std::string& assignment : options.set) overrides.push_back(parse_override(assignment));
  const LoadedScenario loaded = load_scenario(options.scenario, overrides);
  const std::string out =
      options.out.empty()
          ? (std::filesystem::path("results") / std::filesystem::path(options.scenario).stem())
                .string()
          : options.out;
  // Progress only on a terminal; pipes and files get the summary alone.
  std::ostream* progress = isatty(fileno(stderr)) ? &std::cerr : nullptr;
  RunLimits limits;
  limits.max_wall = options.max_wall;
  const RunSummary s =
      run_scenario(loaded.model, loaded.scenario, out, progress, nullptr, {}, limits);
  std::cout << std::setprecision(4) << "scenario " << options.scenario << " (model "
            << loaded.scenario.model_file << ")\n"
            << "  simulated " << s.simulated_time << " s in " << s.wall_time
            << " s wall: " << s.real_time_factor << "x real time; " << s.steps << " steps, "
            << s.rhs_evaluations << " right-hand sides";
  if (s.friction_switches > 0) std::cout << "; " << s.friction_switches << " stick-slip switches";
  std::cout << "\n"
            << "  peak muscle force " << s.peak_muscle_force << " N (" << s.peak_muscle << ")\n";
  if (!s.peak_contact.empty()) {
    std::cout << "  peak contact force " << s.peak_contact_force << " N (" << s.peak_contact
              << ")\n";
  }
  for (const PointExcursion& e : s.excursions) {
    std::cout << "  point " << e.name << " (" << s.point_frame << " frame): displacement x "
              << e.min_displacement.x() << " .. " << e.max_displacement.x() << " m, z "
              << e.min_displacement.z() << " .. " << e.max_displacement.z()
              << " m; largest distance " << e.max_distance << " m\n";
  }
  std::cout << "  results: " << out << "/results.csv (" << s.rows << " rows), " << out
            << "/summary.json\n";
  if (!s.warnings.empty()) {
    std::cout << "  " << s.warnings.size() << " warning" << (s.warnings.size() > 1 ? "s" : "")
              << " (summary.json \"warnings\"): ";
    for (size_t i = 0; i < s.warnings.size(); ++i)
      std::cout << (i ? ", " : "") << s.warnings[i].quantity
                << (s.warnings[i].value > s.warnings[i].limit ? " > " : " < ")
                << s.warnings[i].limit << " " << s.warnings[i].unit;
    std::cout << "\n";
  }
  if (!s.complete) {
    // 3: a limit ended a sound run early (integrator.max_steps, --max-wall); 2: the run failed
    // or diverged (a solver failure, a non-finite or runaway value).
    const bool limit = s.stop.reason == "max_steps" || s.stop.reason == "max_wall";
    std::cerr << "allmin: error: " << options.scenario << ": the simulation stopped " << s.error
              << (s.stop.reason == "max_wall" ? " (--max-wall)" : "")
              << "; the results up to then are kept and marked incomplete\n";
    return limit ? 3 : 2;
  }
  if (options.strict && !s.warnings.empty()) {
    std::cerr << "allmin: error: " << options.scenario << ": " << s.warnings.size()
              << " run diagnostics warning" << (s.warnings.size() > 1 ? "s" : "")
              << " (--strict); the results are kept\n";
    return 2;
  }
  return 0;
}

}  // namespace allmin::cli
