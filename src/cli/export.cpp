// `allmin export FORMAT [MODEL] -o FILE`: the model as MuJoCo MJCF or an OpenSim 4 document.
#include <iostream>
#include <stdexcept>

#include "allmin/export/mjcf_export.hpp"
#include "allmin/export/osim_export.hpp"
#include "allmin/io/output_file.hpp"
#include "allmin/model_file/load_model.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {

int run_export(const ExportOptions& options) {
  const std::vector<std::string> formats = {"mjcf", "osim"};
  if (options.format != "mjcf" && options.format != "osim") {
    throw std::runtime_error("export: unknown format '" + options.format + "'" +
                             name_hint(options.format, formats));
  }
  if (!(options.timestep > 0)) {
    throw std::runtime_error("export: --timestep must be positive");
  }
  const std::string file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(file);
  MjcfOptions mjcf;
  mjcf.timestep = options.timestep;
  const std::string text = options.format == "mjcf" ? to_mjcf(model, mjcf) : to_osim(model);
  if (options.out == "-") {
    std::cout << text;
    return 0;
  }
  try {
    write_file(options.out, text);  // io/output_file.hpp: all at once, every write checked
  } catch (const OutputError& e) {
    // "export: cannot write 'FILE' (-o): REASON", as before the shared writer.
    const std::string& message = e.message();
    const std::string prefix = "cannot write";
    const std::string reason =
        message.starts_with(prefix) ? message.substr(prefix.size()) : ": " + message;
    throw std::runtime_error("export: cannot write '" + options.out + "' (-o)" + reason);
  }
  std::cout << "wrote " << options.out << " (" << options.format << ", model " << file << ")\n";
  return 0;
}

}  // namespace allmin::cli
