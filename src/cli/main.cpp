// allmin command line: one program, one subcommand per job.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

#include "allmin/model_file/model_error.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {
namespace {

// A subcommand and the job it runs once parsed; its options live as long as the job.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command add_info(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  InfoOptions& o = *options;
  CLI::App* command =
      app.add_subcommand("info", "Summarise a model file: counts, mass, DoFs, muscles");
  command->add_option("model", o.model, "Model file (default: the bundled allmin model)");
  command->add_flag("--json", o.json, "Machine-readable JSON on standard output");
  return {command, [options] { return run_info(*options); }};
}

Command add_mtu(CLI::App& app) {
  auto options = std::make_shared<MtuOptions>();
  MtuOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "mtu", "Evaluate one muscle-tendon unit (Haeufle et al. 2014) on every row of a CSV file");
  command->add_option("--model", o.model, "Model file (default: the bundled allmin model)");
  command->add_option("--muscle", o.muscle, "Name of the MTU, e.g. EF_r")->required();
  command
      ->add_option("--in", o.in,
                   "Input CSV: a header naming the columns l_CE [m], l_MTU [m], dl_MTU [m/s], a "
                   "(any order), then one state per row; '-' reads standard input")
      ->required();
  command
      ->add_option("--out", o.out,
                   "Output CSV: l_CE,l_MTU,dl_MTU,a,F_MTU,dl_CE,F_SEE,F_PEE,F_isom,F_CE,F_SDE,"
                   "branch (forces in N, dl_CE in m/s); '-' writes standard output")
      ->required();
  return {command, [options] { return run_mtu(*options); }};
}

Command add_muscles(CLI::App& app) {
  auto options = std::make_shared<MusclesOptions>();
  MusclesOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "muscles", "MTU lengths, velocities, rest lengths and moment arms in one posture");
  command->add_option("--model", o.model, "Model file (default: the bundled allmin model)");
  command->add_option(
      "--q", o.q,
      "Posture in degrees: \"dof=deg,dof=deg,...\" (DoFs not named are 0) or nq comma-separated "
      "numbers in model order; default: neutral (a free root stays at its model pose)");
  command->add_option(
      "--qd", o.qd,
      "Joint velocities in deg/s: \"dof=deg/s,...\" or nv comma-separated numbers; default: 0");
  command->add_flag("--json", o.json, "Machine-readable JSON on standard output");
  return {command, [options] { return run_muscles(*options); }};
}

Command add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  SimulateOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "simulate", "Run a scenario file and write its results folder (results.csv, summary.json)");
  command->add_option("SCENARIO", o.scenario, "Scenario file (allmin-scenario/1)")->required();
  command->add_option("-o,--out", o.out, "Results folder (default: results/<scenario file name>)");
  command->add_flag("--strict", o.strict,
                    "Treat the run diagnostics' warnings (implausible joint angles, fibre "
                    "lengths, forces) as errors: exit status 2 after writing the results");
  command
      ->add_option("--max-wall", o.max_wall,
                   "SECONDS of wall time for the integration; past them the run stops with its "
                   "results so far, summary.json \"complete\": false, exit status 3")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--set", o.set,
                   "KEY=VALUE: replaces or adds one value of the scenario, KEY a dotted path "
                   "(controllers.0.kp, root.motion.acceleration), VALUE YAML; repeatable")
      ->allow_extra_args(false);
  return {command, [options] { return run_simulate(*options); }};
}

Command add_view(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  ViewOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "view", "Write a results folder as one self-contained HTML viewer (opens offline)");
  command->add_option("RESULTS", o.results, "Results folder of 'allmin simulate'")->required();
  command->add_option("-o,--out", o.out, "HTML file (default: RESULTS/o.html)");
  command->add_option("--model", o.model,
                      "Model file (default: the one the run used, named in RESULTS/scene.json)");
  command
      ->add_option("--max-frames", o.max_frames,
                   "Longer results keep every k-th row so that at most this many frames remain")
      ->check(CLI::Range(2L, 1000000L))
      ->capture_default_str();
  return {command, [options] { return run_view(*options); }};
}

Command add_plot(CLI::App& app) {
  // Every argument after `plot`, --help included, goes to the Python module allmin.plot.
  CLI::App* command = app.add_subcommand(
      "plot", "PNG figures of a results folder or of a model's moment arms ('allmin plot --help')");
  command->set_help_flag();
  command->prefix_command();
  return {command, [command] { return run_plot(command->remaining()); }};
}

Command add_export(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  ExportOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "export", "Write the model as MuJoCo MJCF (mjcf) or an OpenSim 4 model (osim)");
  command->add_option("FORMAT", o.format, "mjcf or osim")->required();
  command->add_option("MODEL", o.model, "Model file (default: the bundled allmin model)");
  command->add_option("-o,--out", o.out, "Output file; '-' writes standard output")->required();
  command->add_option("--timestep", o.timestep, "MJCF <option timestep> in s (default 0.001)");
  return {command, [options] { return run_export(*options); }};
}

Command add_validate(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  ValidateOptions& o = *options;
  CLI::App* command = app.add_subcommand(
      "validate",
      "Compare the model with published human data (strength, passive moments, fibre operating "
      "range); exit status 1 when a check fails");
  command->add_option("MODEL", o.model, "Model file (default: the bundled allmin model)");
  command->add_flag("--json", o.json, "Machine-readable JSON on standard output");
  command->add_option("-o,--out", o.out,
                      "Folder for validation.json and the figures (one PNG per joint)");
  return {command, [options] { return run_validate(*options); }};
}

// The exit status `status`, or 1 when standard output could not be written (a full disk, a
// closed pipe): std::cout's errors are otherwise silent.
int checked_stdout(int status) {
  std::cout.flush();
  if (std::cout) return status;
  std::cerr << "allmin: error: cannot write standard output: " << std::strerror(errno) << '\n';
  return 1;
}

}  // namespace
}  // namespace allmin::cli

int main(int argc, char** argv) {
  using namespace allmin::cli;
  CLI::App app{"allmin - simulator of the allmin musculoskeletal all-body model"};
  // At most one; none is handled below (the usage), not as CLI11's RequiredError (status 106).
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "allmin 0.1.0");
  const std::vector<Command> commands{add_info(app),     add_mtu(app),     add_muscles(app),
                                      add_simulate(app), add_view(app),    add_plot(app),
                                      add_export(app),   add_validate(app)};
  // After the subcommands, which would otherwise inherit it.
  app.footer(
      "Examples:\n"
      "  allmin info --json\n"
      "  allmin mtu --muscle EF_r --in states.csv --out forces.csv\n"
      "  allmin muscles --q \"elbow_r_flex_ext=-90,shoulder_r_flex_ext=-30\" --json\n"
      "  allmin simulate scenarios/arm-flexion.yaml -o results/arm-flexion\n"
      "  allmin view results/arm-flexion\n"
      "  allmin plot results/arm-flexion --what q,a\n"
      "  allmin export mjcf -o allmin.xml\n"
      "  allmin validate -o validation\n"
      "Run 'allmin SUBCOMMAND --help' for the options of each subcommand.");

  // Every usage error exits with status 1, as every other error of allmin (CLI11's own codes
  // run from 100 to 114); --help and --version with 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help() << "error: give a subcommand\n";
    return 1;
  }
  try {
    for (const Command& command : commands)
      if (command.app->parsed()) return checked_stdout(command.run());
  } catch (const allmin::ModelError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    // One line whatever the message echoes (a value with control characters).
    std::cerr << "allmin: error: " << allmin::escape_control(e.what()) << '\n';
    return 1;
  }
  return 0;
}
