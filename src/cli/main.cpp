// allmin command line: one program, one subcommand per job.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "model/model_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"allmin - simulator of the allmin musculoskeletal all-body model"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "allmin 0.1.0");

  allmin::cli::InfoOptions info;
  CLI::App* info_cmd =
      app.add_subcommand("info", "Summarise a model file: counts, mass, DoFs, muscles");
  info_cmd->add_option("model", info.model, "Model file (default: the bundled allmin model)");
  info_cmd->add_flag("--json", info.json, "Machine-readable JSON on standard output");

  CLI11_PARSE(app, argc, argv);
  try {
    if (info_cmd->parsed()) return allmin::cli::run_info(info);
  } catch (const allmin::ModelError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "allmin: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
