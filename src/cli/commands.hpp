// The `allmin` command's subcommands; each returns the process exit status. Problems in input
// files throw ModelError (one line naming file, line, column); problems in command-line values
// throw std::runtime_error with a message that names the option.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace allmin::cli {

struct InfoOptions {
  std::string model;  // empty: the bundled model
  bool json = false;
};
int run_info(const InfoOptions& options);

// `allmin mtu`: one Haeufle et al. (2014) MTU evaluated on every row of a CSV file.
struct MtuOptions {
  std::string model;   // empty: the bundled model
  std::string muscle;  // MTU name
  std::string in;      // CSV with columns l_CE, l_MTU, dl_MTU, a; "-" for standard input
  std::string out;     // CSV of inputs and outputs; "-" for standard output
};
int run_mtu(const MtuOptions& options);

// `allmin muscles`: MTU lengths, velocities and moment arms in one posture.
struct MusclesOptions {
  std::string model;  // empty: the bundled model
  std::string q;      // "dof=deg,..." or nq comma-separated numbers [deg]; empty: neutral
  std::string qd;     // "dof=deg/s,..." or nv numbers [deg/s]; empty: at rest
  bool json = false;
};
int run_muscles(const MusclesOptions& options);

// `allmin simulate`: runs a scenario file and writes its results folder.
struct SimulateOptions {
  std::string scenario;
  std::string out;      // results folder; empty: results/<scenario name>
  bool strict = false;  // run diagnostics' warnings are errors (exit status 2)
  double max_wall = 0;  // s of wall time for the integration; 0: none (exit status 3 past it)
  // --set KEY=VALUE overrides (scenario/overrides.hpp), in order.
  std::vector<std::string> set;
};
int run_simulate(const SimulateOptions& options);

// `allmin view`: a results folder as one self-contained HTML page (viewer/viewer_page.hpp).
struct ViewOptions {
  std::string results;
  std::string out;    // empty: <results>/view.html
  std::string model;  // empty: the model file scene.json names
  long max_frames = 6000;
};
int run_view(const ViewOptions& options);

// `allmin plot ARGS...`: runs `python3 -m allmin.plot ARGS...` (PNG figures of a results folder
// or of a model's moment arms) with the interpreter and module found at configure time.
int run_plot(const std::vector<std::string>& args);

// `allmin export FORMAT [MODEL] -o FILE`: MuJoCo MJCF or OpenSim .osim (docs/interop.md).
struct ExportOptions {
  std::string format;       // mjcf or osim
  std::string model;        // empty: the bundled model
  std::string out;          // "-" for standard output
  double timestep = 0.001;  // s, MJCF only
};
int run_export(const ExportOptions& options);

// `allmin validate [MODEL] [--json] [-o DIR]`: the model against published human data.
struct ValidateOptions {
  std::string model;  // empty: the bundled model
  bool json = false;
  std::string out;  // figures folder; empty: none
};
int run_validate(const ValidateOptions& options);

// " (did you mean 'X'?)" for a near miss of `name` among `names`, else " (valid names: ...)".
std::string name_hint(std::string_view name, const std::vector<std::string>& names);

}  // namespace allmin::cli
