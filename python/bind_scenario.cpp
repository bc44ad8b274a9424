// Scenarios (scenario/): allmin.simulate, and the contacts dict of Simulation(contacts=...).
#include <pybind11/stl.h>

#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include "allmin/math/spatial.hpp"
#include "allmin/scenario/results_writer.hpp"
#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"
#include "allmin/scenario/sections.hpp"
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

}  // namespace allmin::python

namespace {

// allmin.simulate(scenario, out_dir=None): one scenario run, its output columns as arrays.
py::dict simulate_scenario(const std::string& file, std::optional<std::string> out_dir) {
  const allmin::LoadedScenario loaded = allmin::load_scenario(file);
  allmin::RunTable table;
  allmin::RunSummary summary;
  {
    py::gil_scoped_release release;  // the run calls no Python
    summary =
        allmin::run_scenario(loaded.model, loaded.scenario, out_dir.value_or(""), nullptr, &table);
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

}  // namespace

void bind_scenario(py::module_& m) {
  m.def("simulate", &simulate_scenario, py::arg("scenario"), py::arg("out_dir") = py::none(),
        "Runs a scenario file (allmin-scenario/1, docs/scenario-format.md) as `allmin simulate` "
        "does. Returns a dict: every results column by name ('time', 'q/<dof>', 'a/<muscle>', "
        "...; numpy arrays, one entry per output time), 'paths' (a dict of the path-point "
        "columns, when the scenario asks for them) and 'summary' (the dict of summary.json: "
        "complete, error, simulated_time, wall_time, real_time_factor, steps, rhs_evaluations, "
        "friction_switches, rows, peak_muscle_force, peak_contact_force, points). With out_dir it "
        "also writes the results folder there. A failed integration "
        "is not raised: summary['complete'] is False and summary['error'] says why; a bad "
        "scenario raises ModelError.");
}
