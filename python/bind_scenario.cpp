// Scenarios (scenario/): allmin.simulate, and the contacts dict of Simulation(contacts=...).
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "binding.hpp"
#include "math/spatial.hpp"
#include "scenario/results_writer.hpp"
#include "scenario/run.hpp"
#include "scenario/scenario.hpp"

namespace py = pybind11;
using allmin::Model;

namespace allmin::python {

namespace {

// A 3-vector from any sequence of three numbers.
Vec3 vec3_arg(const py::handle& value, const std::string& where) {
  const auto a = py::cast<Array>(value);
  if (a.ndim() != 1 || a.shape(0) != 3) throw py::value_error(where + " must have 3 entries");
  return Vec3(a.at(0), a.at(1), a.at(2));
}

}  // namespace

// Contacts from Python: {"planes": [{"name", "point", "normal"}], "spheres": [{"name",
// "body", "center", "radius" or "radii" (+ "rpy", deg)}], "pairs": [{"sphere", "plane", law
// fields...}]} with names resolved here; values are checked by validate_contacts.
ContactModel contacts_arg(const Model& model, const py::dict& spec) {
  static const std::set<std::string> top = {"planes", "spheres", "pairs"};
  static const std::set<std::string> plane_keys = {"name", "point", "normal"};
  static const std::set<std::string> sphere_keys = {"name",   "body",  "center",
                                                    "radius", "radii", "rpy"};
  static const std::set<std::string> pair_keys = {"sphere",
                                                  "plane",
                                                  "stiffness",
                                                  "exponent",
                                                  "dissipation",
                                                  "mu_static",
                                                  "mu_kinetic",
                                                  "tangential_stiffness",
                                                  "tangential_damping"};
  const auto check_keys = [](const py::dict& d, const std::set<std::string>& allowed,
                             const std::string& where) {
    for (const auto& item : d) {
      const std::string key = py::cast<std::string>(item.first);
      if (!allowed.count(key)) throw py::value_error(where + ": unknown key '" + key + "'");
    }
  };
  const auto required = [](const py::dict& d, const char* key, const std::string& where) {
    if (!d.contains(key)) throw py::value_error(where + ": missing '" + key + "'");
    return d[key];
  };
  check_keys(spec, top, "contacts");
  ContactModel c;
  std::map<std::string, int> planes, spheres;
  const auto list = [&](const char* key) {
    return spec.contains(key) ? py::cast<py::list>(spec[key]) : py::list();
  };
  for (const auto& item : list("planes")) {
    const std::string where = "contacts.planes[" + std::to_string(c.planes.size()) + "]";
    const auto d = py::cast<py::dict>(item);
    check_keys(d, plane_keys, where);
    ContactPlane p;
    p.name = py::cast<std::string>(required(d, "name", where));
    p.point = vec3_arg(required(d, "point", where), where + ".point");
    p.normal = vec3_arg(required(d, "normal", where), where + ".normal");
    if (!planes.emplace(p.name, static_cast<int>(c.planes.size())).second)
      throw py::value_error(where + ": duplicate plane name '" + p.name + "'");
    c.planes.push_back(p);
  }
  for (const auto& item : list("spheres")) {
    const std::string where = "contacts.spheres[" + std::to_string(c.spheres.size()) + "]";
    const auto d = py::cast<py::dict>(item);
    check_keys(d, sphere_keys, where);
    ContactSphere sp;
    sp.name = py::cast<std::string>(required(d, "name", where));
    const std::string body = py::cast<std::string>(required(d, "body", where));
    sp.body = model.body_id(body);
    if (sp.body < 0) throw py::value_error(where + ".body: no body named '" + body + "'");
    sp.center = vec3_arg(required(d, "center", where), where + ".center");
    if (d.contains("radii")) {  // an ellipsoid: semi-axes, axes rotated by rpy [deg]
      if (d.contains("radius")) throw py::value_error(where + ": give either radius or radii");
      sp.radii = vec3_arg(d["radii"], where + ".radii");
      if (d.contains("rpy")) {
        const Vec3 rpy = vec3_arg(d["rpy"], where + ".rpy") * (M_PI / 180);
        sp.rotation = rotation_from_rpy(rpy);
      }
    } else {
      if (d.contains("rpy")) throw py::value_error(where + ".rpy: only for an ellipsoid (radii)");
      sp.radius = py::cast<double>(required(d, "radius", where));
    }
    if (!spheres.emplace(sp.name, static_cast<int>(c.spheres.size())).second)
      throw py::value_error(where + ": duplicate sphere name '" + sp.name + "'");
    c.spheres.push_back(sp);
  }
  for (const auto& item : list("pairs")) {
    const std::string where = "contacts.pairs[" + std::to_string(c.pairs.size()) + "]";
    const auto d = py::cast<py::dict>(item);
    check_keys(d, pair_keys, where);
    ContactPair pair;
    const std::string sphere = py::cast<std::string>(required(d, "sphere", where));
    const std::string plane = py::cast<std::string>(required(d, "plane", where));
    if (!spheres.count(sphere))
      throw py::value_error(where + ".sphere: no sphere named '" + sphere + "'");
    if (!planes.count(plane))
      throw py::value_error(where + ".plane: no plane named '" + plane + "'");
    pair.sphere = spheres[sphere];
    pair.plane = planes[plane];
    ContactLaw& law = pair.law;
    const std::pair<const char*, double*> fields[] = {
        {"stiffness", &law.stiffness},
        {"exponent", &law.exponent},
        {"dissipation", &law.dissipation},
        {"mu_static", &law.mu_static},
        {"mu_kinetic", &law.mu_kinetic},
        {"tangential_stiffness", &law.tangential_stiffness},
        {"tangential_damping", &law.tangential_damping}};
    for (const auto& [key, target] : fields)
      if (d.contains(key)) *target = py::cast<double>(d[key]);
    c.pairs.push_back(pair);
  }
  try {
    validate_contacts(model, c);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("contacts.") + e.what());
  }
  return c;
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
