// Scenarios (scenario/): allmin.simulate, Simulation.from_scenario, the dotted-key overrides,
// and the contacts dict of Simulation(contacts=...).
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "allmin/math/spatial.hpp"
#include "allmin/scenario/overrides.hpp"
#include "allmin/scenario/results_writer.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/scenario/sections.hpp"
#include "allmin/simulation/simulation.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Model;

namespace allmin::python {

namespace {

// A Python value as a YAML node, so that dict inputs go through the scenario file's own
// section readers: dicts -> maps, lists, tuples and arrays -> sequences, None -> null, the
// rest -> scalars (numbers in the shortest form that reads back to the same double).
YAML::Node yaml_node(const py::handle& value) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [key, item] : value.cast<py::dict>())
      map[py::str(key).cast<std::string>()] = yaml_node(item);
    return map;
  }
  if (py::hasattr(value, "tolist") && !py::isinstance<py::str>(value))
    return yaml_node(value.attr("tolist")());  // numpy arrays and scalars
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node sequence(YAML::NodeType::Sequence);
    for (const auto& item : value) sequence.push_back(yaml_node(item));
    return sequence;
  }
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value.cast<double>()).ptr;
    return YAML::Node(std::string(buffer, end));
  }
  return YAML::Node(py::str(value).cast<std::string>());
}

}  // namespace

// Contacts from Python: the scenario file's contacts section as a dict, read by its reader
// (read_contacts), so that both accept the same keys and report the same errors.
ContactModel contacts_arg(const Model& model, const py::dict& spec) {
  return read_contacts(yaml::Reader("contacts"), yaml_node(spec), model);
}

// The name a scenario given as a dict has in errors; relative paths in it resolve against the
// current directory (the name has no directory).
constexpr const char* kDictScenario = "<scenario dict>";

// overrides={dotted key: value}, the values as YAML nodes, in the dict's order.
std::vector<ScenarioOverride> overrides_arg(const std::optional<py::dict>& overrides) {
  std::vector<ScenarioOverride> out;
  if (!overrides) return out;
  for (const auto& [key, value] : *overrides) {
    if (!py::isinstance<py::str>(key)) {
      throw py::type_error("overrides: keys are dotted paths such as 'controllers.0.kp', got " +
                           py::repr(key).cast<std::string>());
    }
    out.push_back({key.cast<std::string>(), yaml_node(value)});
  }
  return out;
}

// A scenario file (a str or os.PathLike) or a dict of the file's structure, read with its
// overrides by the file's own readers.
LoadedScenario scenario_arg(const py::object& scenario, const std::optional<py::dict>& overrides) {
  if (py::isinstance<py::dict>(scenario))
    return read_scenario(kDictScenario, yaml_node(scenario), overrides_arg(overrides));
  const auto path = py::module_::import("os").attr("fspath")(scenario).cast<std::string>();
  return load_scenario(path, overrides_arg(overrides));
}

}  // namespace allmin::python

namespace {

// allmin.simulate(scenario, out_dir=None, overrides=None): one scenario run, its output
// columns as arrays.
py::dict simulate_scenario(const py::object& scenario, std::optional<std::string> out_dir,
                           const std::optional<py::dict>& overrides,
                           std::optional<double> max_wall) {
  allmin::RunLimits limits;
  if (max_wall) {
    // As `allmin simulate --max-wall`: a positive, finite number of seconds.
    if (!std::isfinite(*max_wall) || *max_wall <= 0)
      throw py::value_error("max_wall must be a positive number of seconds, got " +
                            std::string(py::str(py::float_(*max_wall))));
    limits.max_wall = *max_wall;
  }
  const allmin::LoadedScenario loaded = allmin::python::scenario_arg(scenario, overrides);
  allmin::RunTable table;
  allmin::RunSummary summary;
  {
    py::gil_scoped_release release;  // the run calls no Python
    summary = allmin::run_scenario(loaded.model, loaded.scenario, out_dir.value_or(""), nullptr,
                                   &table, {}, limits);
  }
  const auto columns = [](const std::vector<std::string>& names,
                          const std::vector<double>& values) {
    py::dict out;
    const size_t ncol = names.size(), nrow = ncol ? values.size() / ncol : 0;
    for (size_t c = 0; c < ncol; ++c) {
      py::array_t<double> column(static_cast<py::ssize_t>(nrow));
      auto view = column.mutable_unchecked<1>();
      for (size_t r = 0; r < nrow; ++r) view(static_cast<py::ssize_t>(r)) = values[r * ncol + c];
      out[py::str(names[c])] = column;
    }
    return out;
  };
  py::dict result = columns(table.columns, table.values);
  if (!table.path_columns.empty()) result["paths"] = columns(table.path_columns, table.path_values);
  // summary.json's own serialisation (one place), friction_switches included.
  result["summary"] =
      py::module_::import("json").attr("loads")(allmin::summary_json(loaded.scenario, summary));
  return result;
}

// Simulation.from_scenario: a Simulation with the scenario's environment, stimulation schedule
// and breakpoints, reset to its initial state at t = 0, as run_scenario starts. The model and
// scenario it refers to live in a capsule that the Simulation keeps alive.
py::object simulation_from_scenario(const py::object& scenario,
                                    const std::optional<py::dict>& overrides) {
  auto* loaded = new allmin::LoadedScenario(allmin::python::scenario_arg(scenario, overrides));
  const py::capsule owner(loaded, [](void* p) { delete static_cast<allmin::LoadedScenario*>(p); });
  auto sim = std::make_unique<allmin::Simulation>(
      loaded->model, allmin::scenario_environment(loaded->model, loaded->scenario));
  allmin::configure_scenario_inputs(*sim, loaded->scenario);
  sim->reset(0, allmin::scenario_initial_state(*sim, loaded->model, loaded->scenario));
  py::object result = py::cast(sim.release(), py::return_value_policy::take_ownership);
  py::detail::keep_alive_impl(result, owner);
  return result;
}

}  // namespace

void bind_scenario(py::module_& m) {
  auto simulation = py::reinterpret_borrow<py::class_<allmin::Simulation>>(m.attr("Simulation"));
  simulation.def_static(
      "from_scenario", &simulation_from_scenario, py::arg("scenario"),
      py::arg("overrides") = py::none(),
      "A Simulation of a scenario (a file path, or a dict of the file's structure; in a dict, "
      "relative paths resolve against the current directory) with everything the scenario "
      "holds: model and root (prescribed motion), contacts, loads, controllers, force "
      "switches, integrator settings, the stimulation schedule (with its knot times as "
      "breakpoints), reset to the initial state at t = 0. Step it with advance_to; the "
      "scenario's duration and outputs are not used. overrides as in simulate(); a bad "
      "scenario raises ModelError");
  m.def("simulate", &simulate_scenario, py::arg("scenario"), py::arg("out_dir") = py::none(),
        py::arg("overrides") = py::none(), py::arg("max_wall") = py::none(),
        "Runs a scenario file (allmin-scenario/1, docs/scenario-format.md) as `allmin simulate` "
        "does (or a dict of the file's structure; relative paths in it resolve against the "
        "current directory). overrides: {dotted key: value}, e.g. {'controllers.0.kp': 4, "
        "'root.motion.acceleration': [[0, 0, 0], [-9.81, 0, 0]]}: each replaces (or adds) one "
        "value of the scenario before it is read, checked as if it were in the file (numbers, "
        "text, bools, lists, dicts, numpy arrays). Returns a dict: every results column by name "
        "('time', 'q/<dof>', 'a/<muscle>', "
        "...; numpy arrays, one entry per output time), 'paths' (a dict of the path-point "
        "columns, when the scenario asks for them) and 'summary' (the dict of summary.json: "
        "complete, error, simulated_time, wall_time, real_time_factor, steps, rhs_evaluations, "
        "friction_switches, rows, peak_muscle_force, peak_contact_force, points). With out_dir it "
        "also writes the results folder there. max_wall: seconds of wall time for the "
        "integration, as `allmin simulate --max-wall`. A failed integration, a runaway state "
        "or a limit (integrator.max_steps, max_wall) "
        "is not raised: summary['complete'] is False, summary['error'] says why and "
        "summary['stop'] gives the reason, time, quantity and value; a bad "
        "scenario raises ModelError.");
}
