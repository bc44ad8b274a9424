// Python bindings (pybind11). Names mirror the C++ Model and the model file: a body, joint, DoF
// or muscle is called the same everywhere, and lists come in model order.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "controllers/lambda_controller.hpp"
#include "controllers/reflex_controller.hpp"
#include "joint_limits/joint_limits.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"
#include "muscles/activation.hpp"
#include "muscles/equilibrium.hpp"
#include "muscles/mtu.hpp"
#include "muscles/muscle_path.hpp"
#include "scenario/run.hpp"
#include "scenario/scenario.hpp"
#include "simulation/simulation.hpp"
#include "validation/report_json.hpp"

namespace py = pybind11;
using allmin::Model;

namespace {

py::array_t<double> vec3_rows(const std::vector<allmin::Vec3>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) view(i, k) = rows[i][k];
  return out;
}

py::array_t<double> mat3_stack(const std::vector<allmin::Mat3>& mats) {
  py::array_t<double> out({static_cast<py::ssize_t>(mats.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto view = out.mutable_unchecked<3>();
  for (size_t i = 0; i < mats.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) view(i, r, c) = mats[i](r, c);
  return out;
}

int muscle_index(const Model& m, const std::string& name) {
  const int id = m.muscle_id(name);
  if (id < 0) throw py::key_error("no muscle named '" + name + "'");
  return id;
}

py::dict muscle_parameters(const Model& m, const std::string& name) {
  const allmin::MuscleParameters& p = m.muscle_params[muscle_index(m, name)];
  py::dict d;
  d["F_max"] = p.F_max;
  d["l_CEopt"] = p.l_CEopt;
  d["dW_asc"] = p.dW_asc;
  d["l_SEE0"] = p.l_SEE0;
  d["dW_des"] = p.dW_des;
  d["nu_des"] = p.nu_des;
  d["nu_asc"] = p.nu_asc;
  d["A_rel0"] = p.A_rel0;
  d["B_rel0"] = p.B_rel0;
  d["S_e"] = p.S_e;
  d["F_e"] = p.F_e;
  d["L_PEE0"] = p.L_PEE0;
  d["nu_PEE"] = p.nu_PEE;
  d["F_PEE"] = p.F_PEE;
  d["dU_SEEnll"] = p.dU_SEEnll;
  d["dU_SEEl"] = p.dU_SEEl;
  d["dF_SEE0"] = p.dF_SEE0;
  d["D_SE"] = p.D_SE;
  d["R_SE"] = p.R_SE;
  return d;
}

// A 1-D float array of the given length with finite entries, or a ValueError naming it.
Eigen::VectorXd vector_arg(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                           const char* name, int size, const char* size_name) {
  if (a.ndim() != 1 || a.shape(0) != size) {
    throw py::value_error(std::string(name) + " must be a 1-D array of " + std::to_string(size) +
                          " entries (" + size_name + "), got shape (" +
                          (a.ndim() == 0 ? std::string() : std::to_string(a.shape(0))) +
                          (a.ndim() > 1 ? ", ...)" : ")"));
  }
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(a.data(), size);
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(v[i])) {
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return v;
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  return out;
}

std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// An argument that is a scalar (broadcast) or a 1-D array.
struct Broadcast {
  const char* name;
  const Array& array;
  double operator[](py::ssize_t i) const {
    return array.ndim() == 0 ? array.data()[0] : array.data()[i];
  }
};

// The common length n of arguments that are scalars or 1-D arrays: every 1-D argument must have
// n entries (`required` entries, named `size_name`, if required >= 0; else the same length as the
// other 1-D arguments, 1 if all are scalars). Every entry must be finite. ValueError otherwise.
py::ssize_t broadcast_length(std::initializer_list<Broadcast> args, py::ssize_t required = -1,
                             const char* size_name = nullptr) {
  py::ssize_t n = required;
  const char* first = nullptr;  // the 1-D argument that set n (when required < 0)
  for (const Broadcast& b : args) {
    const bool bad_rank = b.array.ndim() > 1;
    const bool bad_size = b.array.ndim() == 1 && required >= 0 && b.array.shape(0) != required;
    if (bad_rank || bad_size) {
      throw py::value_error(
          std::string(b.name) + " must be a scalar or a 1-D array" +
          (required >= 0 ? " of " + std::to_string(required) + " entries (" + size_name + ")"
                         : std::string()) +
          ", got shape " + shape_string(b.array));
    }
    if (b.array.ndim() == 1 && required < 0) {
      if (!first) {
        n = b.array.shape(0);
        first = b.name;
      } else if (b.array.shape(0) != n) {
        throw py::value_error(std::string(b.name) + " has shape " + shape_string(b.array) +
                              " but " + first + " has shape (" + std::to_string(n) +
                              ",): array arguments must have the same length (or be scalars)");
      }
    }
  }
  if (n < 0) n = 1;
  for (const Broadcast& b : args) {
    if (b.array.ndim() == 0) {
      if (!std::isfinite(b[0])) throw py::value_error(std::string(b.name) + " is not finite");
      continue;
    }
    for (py::ssize_t i = 0; i < b.array.shape(0); ++i) {
      if (!std::isfinite(b[i])) {
        throw py::value_error(std::string(b.name) + "[" + std::to_string(i) + "] is not finite");
      }
    }
  }
  return n;
}

// Activities must lie in [0, 1] (the range of eq. 4).
void check_activity(const Broadcast& a, py::ssize_t n) {
  for (py::ssize_t i = 0; i < (a.array.ndim() == 0 ? 1 : n); ++i) {
    if (a[i] < 0 || a[i] > 1) {
      throw py::value_error(std::string(a.name) +
                            (a.array.ndim() == 0 ? std::string() : "[" + std::to_string(i) + "]") +
                            " = " + std::to_string(a[i]) + " is outside [0, 1]");
    }
  }
}

std::string_view to_string(allmin::MtuBranch branch) {
  switch (branch) {
    case allmin::MtuBranch::concentric:
      return "concentric";
    case allmin::MtuBranch::eccentric:
      return "eccentric";
    case allmin::MtuBranch::no_real_root:
      return "no_real_root";
  }
  return "?";
}

// Haeufle et al. 2014 MTU of the named muscle, elementwise over broadcast arguments.
py::dict mtu_eval(const Model& s, const std::string& name, const Array& l_ce, const Array& l_mtu,
                  const Array& dl_mtu, const Array& a) {
  const allmin::MtuConstants& c = s.muscle_constants[muscle_index(s, name)];
  const Broadcast b_lce{"l_ce", l_ce}, b_lmtu{"l_mtu", l_mtu}, b_dlmtu{"dl_mtu", dl_mtu},
      b_a{"a", a};
  const py::ssize_t n = broadcast_length({b_lce, b_lmtu, b_dlmtu, b_a});
  check_activity(b_a, n);
  py::array_t<double> F_MTU(n), dl_CE(n), F_SEE(n), F_PEE(n), F_isom(n), F_CE(n), F_SDE(n);
  double *o_MTU = F_MTU.mutable_data(), *o_dlCE = dl_CE.mutable_data(),
         *o_SEE = F_SEE.mutable_data(), *o_PEE = F_PEE.mutable_data(),
         *o_isom = F_isom.mutable_data(), *o_CE = F_CE.mutable_data(),
         *o_SDE = F_SDE.mutable_data();
  std::vector<std::string> branch;
  branch.reserve(static_cast<size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    const allmin::MtuForces f = allmin::evaluate_mtu(c, b_lce[i], b_lmtu[i], b_dlmtu[i], b_a[i]);
    o_MTU[i] = f.F_MTU;
    o_dlCE[i] = f.dl_CE;
    o_SEE[i] = f.F_SEE;
    o_PEE[i] = f.F_PEE;
    o_isom[i] = f.F_isom;
    o_CE[i] = f.F_CE;
    o_SDE[i] = f.F_SDE;
    branch.emplace_back(to_string(f.branch));
  }
  py::dict d;
  d["F_MTU"] = F_MTU;
  d["dl_CE"] = dl_CE;
  d["F_SEE"] = F_SEE;
  d["F_PEE"] = F_PEE;
  d["F_isom"] = F_isom;
  d["F_CE"] = F_CE;
  d["F_SDE"] = F_SDE;
  d["branch"] = branch;
  return d;
}

// Kinematics and the path stage at posture q: world path points, L and dL/dq in d.
void compute_paths(const Model& s, allmin::Data& d, const Array& q) {
  allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
  allmin::muscle_paths(s, d);
}

// Contacts from Python: {"planes": [{"name", "point", "normal"}], "spheres": [{"name",
// "body", "center", "radius" or "radii" (+ "rpy", deg)}], "pairs": [{"sphere", "plane", law
// fields...}]} with names resolved here; values are checked by validate_contacts.
allmin::Vec3 vec3_arg(const py::handle& value, const std::string& where) {
  const auto a = py::cast<Array>(value);
  if (a.ndim() != 1 || a.shape(0) != 3) throw py::value_error(where + " must have 3 entries");
  return allmin::Vec3(a.at(0), a.at(1), a.at(2));
}

allmin::ContactModel contacts_arg(const Model& model, const py::dict& spec) {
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
  allmin::ContactModel c;
  std::map<std::string, int> planes, spheres;
  const auto list = [&](const char* key) {
    return spec.contains(key) ? py::cast<py::list>(spec[key]) : py::list();
  };
  for (const auto& item : list("planes")) {
    const std::string where = "contacts.planes[" + std::to_string(c.planes.size()) + "]";
    const auto d = py::cast<py::dict>(item);
    check_keys(d, plane_keys, where);
    allmin::ContactPlane p;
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
    allmin::ContactSphere sp;
    sp.name = py::cast<std::string>(required(d, "name", where));
    const std::string body = py::cast<std::string>(required(d, "body", where));
    sp.body = model.body_id(body);
    if (sp.body < 0) throw py::value_error(where + ".body: no body named '" + body + "'");
    sp.center = vec3_arg(required(d, "center", where), where + ".center");
    if (d.contains("radii")) {  // an ellipsoid: semi-axes, axes rotated by rpy [deg]
      if (d.contains("radius")) throw py::value_error(where + ": give either radius or radii");
      sp.radii = vec3_arg(d["radii"], where + ".radii");
      if (d.contains("rpy")) {
        const allmin::Vec3 rpy = vec3_arg(d["rpy"], where + ".rpy") * (M_PI / 180);
        sp.rotation = allmin::rotation_from_rpy(rpy);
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
    allmin::ContactPair pair;
    const std::string sphere = py::cast<std::string>(required(d, "sphere", where));
    const std::string plane = py::cast<std::string>(required(d, "plane", where));
    if (!spheres.count(sphere))
      throw py::value_error(where + ".sphere: no sphere named '" + sphere + "'");
    if (!planes.count(plane))
      throw py::value_error(where + ".plane: no plane named '" + plane + "'");
    pair.sphere = spheres[sphere];
    pair.plane = planes[plane];
    allmin::ContactLaw& law = pair.law;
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
    allmin::validate_contacts(model, c);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("contacts.") + e.what());
  }
  return c;
}

// ---- Controllers ------------------------------------------------------------------------------

// The model indices of `muscles` (None: all muscles), or a KeyError naming a bad one.
std::vector<int> muscle_indices(const Model& m,
                                const std::optional<std::vector<std::string>>& muscles) {
  std::vector<int> out;
  if (!muscles) {
    for (int i = 0; i < m.nmuscle(); ++i) out.push_back(i);
    return out;
  }
  for (const auto& name : *muscles) out.push_back(muscle_index(m, name));
  if (out.empty()) throw py::value_error("muscles: lists no muscle");
  return out;
}

// A per-muscle value: None (keep `fallback`), a number for all, a sequence (one per listed
// muscle) or a dict {muscle name: value} (the others keep `fallback`).
std::vector<double> per_muscle_values(const Model& m, const std::vector<int>& muscles,
                                      const py::object& value, double fallback, const char* name) {
  std::vector<double> out(muscles.size(), fallback);
  if (value.is_none()) return out;
  if (py::isinstance<py::dict>(value)) {
    for (const auto& [key, v] : value.cast<py::dict>()) {
      const int id = muscle_index(m, key.cast<std::string>());
      const auto at = std::find(muscles.begin(), muscles.end(), id);
      if (at == muscles.end()) {
        throw py::value_error(std::string(name) + ": muscle '" + key.cast<std::string>() +
                              "' is not among the controller's muscles");
      }
      out[at - muscles.begin()] = v.cast<double>();
    }
    return out;
  }
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    out.assign(muscles.size(), value.cast<double>());
    return out;
  }
  const auto list = value.cast<std::vector<double>>();
  if (list.size() != muscles.size()) {
    throw py::value_error(std::string(name) + " has " + std::to_string(list.size()) +
                          " entries for " + std::to_string(muscles.size()) + " muscles");
  }
  return list;
}

// A controller in Python: callback(t, lce, dlce, u_open) -> u, arrays over its muscles (in the
// order given), lce and dlce delayed by `delay`. Called in every right-hand side, with the GIL
// held (the simulation is stepped from Python): each call builds four small arrays and runs
// Python code, tens of microseconds against a few for the whole built-in right-hand side.
class PythonController : public allmin::Controller {
 public:
  PythonController(std::vector<int> muscles, double delay, py::function callback)
      : Controller(std::move(muscles), delay), callback_(std::move(callback)) {}
  std::string kind() const override { return "callback"; }

  void command(const Model&, const allmin::ControllerInput& in, Eigen::VectorXd& u) override {
    const std::vector<int>& ids = muscles();
    const auto n = static_cast<py::ssize_t>(ids.size());
    py::array_t<double> lce(n), dlce(n), open(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      lce.mutable_at(i) = in.lce[ids[i]];
      dlce.mutable_at(i) = in.dlce[ids[i]];
      open.mutable_at(i) = u[ids[i]];
    }
    const Array out = Array::ensure(callback_(in.t, lce, dlce, open));
    if (!out || out.ndim() != 1 || out.shape(0) != n) {
      throw std::runtime_error("the controller callback must return " + std::to_string(n) +
                               " values (one per controlled muscle)");
    }
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!std::isfinite(out.at(i))) {
        throw std::runtime_error("the controller callback returned a non-finite u");
      }
      u[ids[i]] = out.at(i);
    }
  }

 private:
  py::function callback_;
};

py::dict controller_dict(const Model& m, const allmin::Controller& c) {
  py::dict d;
  d["kind"] = c.kind();
  std::vector<std::string> names;
  for (const int i : c.muscles()) names.push_back(m.muscle_names[i]);
  d["muscles"] = names;
  d["delay"] = c.delay();
  if (const auto* l = dynamic_cast<const allmin::LambdaController*>(&c)) {
    std::vector<double> kp, kd, lambda, dlambda;
    for (const auto& p : l->parameters()) {
      kp.push_back(p.kp), kd.push_back(p.kd), lambda.push_back(p.lambda);
      dlambda.push_back(p.dlambda);
    }
    d["kp"] = kp, d["kd"] = kd, d["lambda"] = lambda, d["dlambda"] = dlambda;
  } else if (const auto* r = dynamic_cast<const allmin::ReflexController*>(&c)) {
    std::vector<double> threshold, reference;
    for (const auto& p : r->parameters()) {
      threshold.push_back(p.threshold), reference.push_back(p.reference);
    }
    d["threshold"] = threshold, d["reference"] = reference;
    d["latched"] = std::vector<bool>(r->latched().begin(), r->latched().end());
  }
  return d;
}

// Adds a controller, turning the C++ argument errors into ValueError.
void add_controller(allmin::Simulation& sim, std::shared_ptr<allmin::Controller> controller) {
  try {
    sim.add_controller(std::move(controller));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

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
  py::dict s;
  s["complete"] = summary.complete;
  s["error"] = summary.error;
  s["simulated_time"] = summary.simulated_time;
  s["wall_time"] = summary.wall_time;
  s["real_time_factor"] = summary.real_time_factor;
  s["steps"] = summary.steps;
  s["rhs_evaluations"] = summary.rhs_evaluations;
  s["rows"] = summary.rows;
  s["peak_muscle_force"] = py::make_tuple(summary.peak_muscle, summary.peak_muscle_force);
  s["peak_contact_force"] = py::make_tuple(summary.peak_contact, summary.peak_contact_force);
  py::dict points;
  for (const allmin::PointExcursion& e : summary.excursions) {
    py::dict p;
    p["frame"] = summary.point_frame;
    p["min_displacement"] =
        std::vector<double>(e.min_displacement.data(), e.min_displacement.data() + 3);
    p["max_displacement"] =
        std::vector<double>(e.max_displacement.data(), e.max_displacement.data() + 3);
    p["max_distance"] = e.max_distance;
    points[py::str(e.name)] = p;
  }
  s["points"] = points;
  result["summary"] = s;
  return result;
}

PYBIND11_MODULE(_allmin, m) {
  m.doc() = "allmin: the allmin musculoskeletal model (C++ core)";
  m.attr("__version__") = "0.1.0";

  // ModelError carries the file, line, column and field of the problem as attributes.
  static py::exception<allmin::ModelError> model_error(m, "ModelError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const allmin::ModelError& e) {
      py::object error = py::reinterpret_borrow<py::object>(model_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("field") = e.field();
      PyErr_SetObject(model_error.ptr(), error.ptr());
    }
  });

  m.def("bundled_model_path", &allmin::bundled_model_path,
        "Path of the bundled allmin model file (models/allmin.yaml).");

  m.def(
      "validate",
      [](const Model& model, bool curves) {
        const allmin::validation::Report report = allmin::validation::validate(model, curves);
        return py::module_::import("json").attr("loads")(
            allmin::validation::report_json(report, model.source_file, curves).dump());
      },
      py::arg("model"), py::arg("curves") = false,
      "The model against published human data, as `allmin validate --json` reports it: a dict "
      "with 'passed' and 'checks' (each with name, value, unit, reference, band, source, pass, "
      "detail, ...), and 'curves' (the figures' data) when curves=True (docs/validation.md).");

  m.def("simulate", &simulate_scenario, py::arg("scenario"), py::arg("out_dir") = py::none(),
        "Runs a scenario file (allmin-scenario/1, docs/scenario-format.md) as `allmin simulate` "
        "does. Returns a dict: every results column by name ('time', 'q/<dof>', 'a/<muscle>', "
        "...; numpy arrays, one entry per output time), 'paths' (a dict of the path-point "
        "columns, when the scenario asks for them) and 'summary' (complete, error, "
        "simulated_time, wall_time, real_time_factor, steps, rhs_evaluations, rows, peaks, "
        "points). With out_dir it also writes the results folder there. A failed integration "
        "is not raised: summary['complete'] is False and summary['error'] says why; a bad "
        "scenario raises ModelError.");

  // A failed integration (non-finite state, solver error); its message names time and state.
  static py::exception<allmin::IntegrationError> integration_error(m, "IntegrationError",
                                                                   PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const allmin::IntegrationError& e) {
      integration_error(e.what());  // the message names the time and the state
    }
  });

  py::class_<Model, std::shared_ptr<Model>> model_class(
      m, "Model", "An immutable allmin model loaded from a model file.");

  m.def(
      "mtu_equilibrium",
      [](const Model& s, const std::string& name, const Array& l_mtu, const Array& a) {
        const allmin::MtuConstants& c = s.muscle_constants[muscle_index(s, name)];
        const Broadcast b_lmtu{"l_mtu", l_mtu}, b_a{"a", a};
        const py::ssize_t n = broadcast_length({b_lmtu, b_a});
        check_activity(b_a, n);
        py::array_t<double> l_ce(n), f_mtu(n), f_pee(n);
        std::vector<std::string> status;
        for (py::ssize_t i = 0; i < n; ++i) {
          const allmin::StaticMtu mtu = allmin::static_mtu(c, b_lmtu[i], b_a[i]);
          l_ce.mutable_data()[i] = mtu.equilibrium.l_CE;
          f_mtu.mutable_data()[i] = mtu.F_MTU;
          f_pee.mutable_data()[i] = mtu.F_PEE;
          status.emplace_back(allmin::to_string(mtu.equilibrium.status));
        }
        py::dict d;
        d["l_CE"] = l_ce;
        d["F_MTU"] = f_mtu;
        d["F_PEE"] = f_pee;
        d["status"] = status;
        return d;
      },
      py::arg("model"), py::arg("name"), py::arg("l_mtu"), py::arg("a"),
      "Static equilibrium of the named MTU at MTU length l_mtu [m] and activity a (scalars or "
      "1-D arrays, broadcast): dict of (n,) arrays l_CE [m], F_MTU and F_PEE [N] (0 with a slack "
      "tendon) and 'status', a list of 'ok', 'tendon_slack' or 'no_equilibrium'. The same "
      "computation as Model.equilibrium_lce and `allmin validate`.");

  m.def("mtu_eval", &mtu_eval, py::arg("model"), py::arg("name"), py::arg("l_ce"), py::arg("l_mtu"),
        py::arg("dl_mtu"), py::arg("a"),
        "Haeufle et al. (2014) MTU of the named muscle: CE length l_ce [m], MTU length l_mtu "
        "[m], MTU velocity dl_mtu [m/s] and activity a (in [0, 1]), each a scalar or a 1-D "
        "array (all 1-D arrays of one length n; scalars are broadcast). Returns a dict of (n,) "
        "arrays (n = 1 if all are scalars): F_MTU, F_SEE, F_PEE, F_CE, F_SDE [N], dl_CE [m/s], "
        "F_isom [1], and 'branch', a list of n strings ('concentric', 'eccentric', "
        "'no_real_root'). KeyError for an unknown muscle, ValueError for bad shapes, non-finite "
        "values or a outside [0, 1].");

  model_class
      .def_static(
          "load",
          [](std::optional<std::string> path) {
            return std::make_shared<Model>(
                allmin::load_model(path ? *path : allmin::bundled_model_path()));
          },
          py::arg("path") = py::none(),
          "Load and validate a model file; without a path, the bundled allmin model. Raises "
          "ModelError (with .file, .line, .column, .field) on any problem.")
      .def_readonly("name", &Model::name)
      .def_readonly("source_file", &Model::source_file)
      .def_property_readonly("n_bodies", &Model::nbody)
      .def_property_readonly("n_joints", &Model::njoint)
      .def_property_readonly("n_dofs", &Model::ndof)
      .def_property_readonly("n_muscles", &Model::nmuscle)
      .def_property_readonly("total_mass", &Model::total_mass, "kg")
      .def_readonly("body_names", &Model::body_names)
      .def_readonly("joint_names", &Model::joint_names)
      .def_readonly("dof_names", &Model::dof_names)
      .def_readonly("muscle_names", &Model::muscle_names)
      .def_readonly("muscle_types", &Model::muscle_type)
      .def_property_readonly("root_body", [](const Model& s) { return s.body_names[s.root_body]; })
      .def_property_readonly("root_mode",
                             [](const Model& s) { return std::string(to_string(s.root_mode)); })
      .def_readonly("root_dof_names", &Model::root_dof_names)
      .def_property_readonly(
          "gravity", [](const Model& s) { return vec3_rows({s.gravity}).reshape({3}); }, "m/s^2")
      .def_readonly("body_masses", &Model::body_mass, "kg, in body order")
      .def_property_readonly(
          "body_parents",
          [](const Model& s) {
            std::vector<std::optional<std::string>> parents;
            for (int p : s.body_parent)
              parents.push_back(p < 0 ? std::nullopt : std::optional(s.body_names[p]));
            return parents;
          },
          "parent body name of each body (None for the root)")
      .def_property_readonly(
          "body_coms", [](const Model& s) { return vec3_rows(s.body_com); },
          "(n_bodies, 3) centres of mass in body frames, m")
      .def_property_readonly(
          "body_inertias", [](const Model& s) { return mat3_stack(s.body_inertia); },
          "(n_bodies, 3, 3) inertia tensors about the centres of mass, body axes, kg m^2")
      .def_property_readonly("joint_types",
                             [](const Model& s) {
                               std::vector<std::string> types;
                               for (auto t : s.joint_type) types.emplace_back(to_string(t));
                               return types;
                             })
      .def_property_readonly(
          "dof_ranges",
          [](const Model& s) {
            py::array_t<double> out({static_cast<py::ssize_t>(s.ndof()), py::ssize_t{2}});
            auto v = out.mutable_unchecked<2>();
            for (int d = 0; d < s.ndof(); ++d) {
              v(d, 0) = s.dof_range_lower[d];
              v(d, 1) = s.dof_range_upper[d];
            }
            return out;
          },
          "(n_dofs, 2) range of motion [lower, upper] in rad, in generalized-coordinate order")
      .def_property_readonly(
          "dof_axes", [](const Model& s) { return vec3_rows(s.dof_axis); }, "(n_dofs, 3)")
      .def_property_readonly(
          "dof_joints",
          [](const Model& s) {
            std::vector<std::optional<std::string>> joints;
            for (int j : s.dof_joint)
              joints.push_back(j < 0 ? std::nullopt : std::optional(s.joint_names[j]));
            return joints;
          },
          "name of the joint of each DoF, in generalized-coordinate order; None for the six DoFs "
          "of a free root (they belong to no joint)")
      .def_property_readonly(
          "dof_limit_laws",
          [](const Model& s) {
            py::list laws;
            for (int d = 0; d < s.ndof(); ++d) {
              py::dict law;
              law["name"] = s.dof_limit_law[d];
              law["k"] = s.dof_limit_k[d];
              law["d"] = s.dof_limit_d[d];
              law["lower"] = s.dof_limit_lower[d];
              law["upper"] = s.dof_limit_upper[d];
              laws.append(law);
            }
            return laws;
          },
          "seed eq. 2 parameters per DoF (k N m/rad, d N m s/rad, thresholds rad)")
      .def("muscle_parameters", &muscle_parameters, py::arg("name"),
           "All Haeufle 2014 parameters of the named muscle (after overrides)")
      .def(
          "muscle_spans",
          [](const Model& s, const std::string& name) {
            const int i = muscle_index(s, name);
            std::vector<std::string> dofs;
            for (int k = 0; k < s.muscle_spannum[i]; ++k)
              dofs.push_back(s.dof_names[s.span_dof[s.muscle_spanadr[i] + k]]);
            return dofs;
          },
          py::arg("name"), "Names of the DoFs the muscle spans")
      .def_property_readonly(
          "muscle_dofs",
          [](const Model& s) {
            std::vector<std::vector<std::string>> dofs(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              for (int k = 0; k < s.muscle_dofnum[i]; ++k)
                dofs[i].push_back(s.dof_names[s.muscle_dof[s.muscle_dofadr[i] + k]]);
            return dofs;
          },
          "per muscle, the names of every DoF of the joints its path crosses (ascending DoF "
          "order): the only DoFs its length can depend on. A superset of muscle_spans (a "
          "universal joint's other axis).")
      .def_property_readonly(
          "muscle_rest_lengths",
          [](const Model& s) {
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] = s.muscle_params[i].l_CEopt + s.muscle_params[i].l_SEE0;
            return out;
          },
          "(n_muscles,) l_CEopt + l_SEE0 of each muscle, m")
      .def(
          "muscle_lengths",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            compute_paths(s, d, q);
            return to_numpy(d.muscle_length);
          },
          py::arg("q"), "(n_muscles,) MTU lengths L at posture q, m")
      .def(
          "moment_arms",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            compute_paths(s, d, q);
            return to_numpy(Eigen::MatrixXd(d.muscle_moment_arm));
          },
          py::arg("q"),
          "(n_muscles, nv) dL/dq at posture q, m/rad (analytic). dL/dq > 0: the muscle lengthens "
          "as q grows, so its tension F drives q negative (generalized force -dL/dq F).")
      .def(
          "muscle_velocities",
          [](const Model& s, const Array& q, const Array& qd) {
            allmin::Data d(s);
            compute_paths(s, d, q);
            allmin::muscle_velocities(s, d, vector_arg(qd, "qd", s.nv, "nv"));
            return to_numpy(d.muscle_velocity);
          },
          py::arg("q"), py::arg("qd"), "(n_muscles,) MTU velocities dL/dt = (dL/dq) qd, m/s")
      .def(
          "path_points",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            compute_paths(s, d, q);
            allmin::muscle_path_points(s, d);
            py::list out;
            for (int i = 0; i < s.nmuscle(); ++i) {
              std::vector<allmin::Vec3> points;
              for (int k = s.muscle_pathadr[i]; k < s.muscle_pathadr[i] + s.muscle_pathnum[i]; ++k)
                if (d.path_point_active[k]) points.push_back(d.path_point_world[k]);
              out.append(vec3_rows(points));
            }
            return out;
          },
          py::arg("q"),
          "per muscle, a (k, 3) array of the world positions of the points on its path at "
          "posture q, origin to insertion (fixed points, and the rim points of the deflection "
          "ellipses that deflect the path), m")
      .def(
          "muscle_generalized_forces",
          [](const Model& s, const Array& q, const Array& f_mtu) {
            allmin::Data d(s);
            compute_paths(s, d, q);
            d.muscle_force = vector_arg(f_mtu, "f_mtu", s.nmuscle(), "n_muscles");
            allmin::muscle_generalized_forces(s, d);
            return to_numpy(d.muscle_generalized_force);
          },
          py::arg("q"), py::arg("f_mtu"),
          "(nv,) generalized muscle forces -(dL/dq)^T F_MTU at posture q for MTU forces f_mtu "
          "(n_muscles,) in N")
      .def(
          "equilibrium_lce",
          [](const Model& s, const Array& q, const Array& a, bool return_status) -> py::object {
            allmin::Data d(s);
            compute_paths(s, d, q);
            const Broadcast b_a{"a", a};
            broadcast_length({b_a}, s.nmuscle(), "n_muscles");
            check_activity(b_a, s.nmuscle());
            py::array_t<double> l_ce(s.nmuscle());
            std::vector<std::string> status;
            for (int i = 0; i < s.nmuscle(); ++i) {
              const allmin::Equilibrium e =
                  allmin::equilibrium_lce(s.muscle_constants[i], d.muscle_length[i], b_a[i]);
              l_ce.mutable_data()[i] = e.l_CE;
              status.emplace_back(allmin::to_string(e.status));
            }
            if (return_status) return py::make_tuple(l_ce, status);
            return l_ce;
          },
          py::arg("q"), py::arg("a"), py::arg("return_status") = false,
          "(n_muscles,) CE lengths in static equilibrium (dl_MTU = dl_CE = 0: F_CE + F_PEE = "
          "F_SEE) at the MTU lengths of posture q, for activity a (scalar or (n_muscles,), in "
          "[0, 1]), m. With return_status=True, (l_ce, statuses) with each status 'ok', "
          "'tendon_slack' or 'no_equilibrium' (then l_ce is the shortest CE length searched).")
      .def(
          "activation_rhs",
          [](const Model& s, const Array& u, const Array& gamma) {
            const Broadcast b_u{"u", u}, b_gamma{"gamma", gamma};
            broadcast_length({b_u, b_gamma}, s.nmuscle(), "n_muscles");
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] = allmin::calcium_rate(s.activation, b_u[i], b_gamma[i]);
            return out;
          },
          py::arg("u"), py::arg("gamma"),
          "(n_muscles,) d gamma/dt = M_H (clamp(u, 0, 1) - gamma) (seed eq. 3), 1/s; u and "
          "gamma scalars or (n_muscles,)")
      .def(
          "activity",
          [](const Model& s, const Array& gamma, const Array& l_ce) {
            const Broadcast b_gamma{"gamma", gamma}, b_lce{"l_ce", l_ce};
            broadcast_length({b_gamma, b_lce}, s.nmuscle(), "n_muscles");
            py::array_t<double> out(s.nmuscle());
            for (int i = 0; i < s.nmuscle(); ++i)
              out.mutable_data()[i] =
                  allmin::activity(s.activation, b_gamma[i], b_lce[i], s.muscle_params[i].l_CEopt);
            return out;
          },
          py::arg("gamma"), py::arg("l_ce"),
          "(n_muscles,) activity a = (a0 + w) / (1 + w), w = (gamma rho(l_CE))^nu (seed eq. 4); "
          "gamma and l_ce (m) scalars or (n_muscles,)")
      .def_property_readonly("activation_parameters",
                             [](const Model& s) {
                               py::dict d;
                               d["rho_model"] = std::string(to_string(s.activation.rho_model));
                               d["M_H"] = s.activation.M_H;
                               d["a0"] = s.activation.a0;
                               d["nu"] = s.activation.nu;
                               d["gamma_c"] = s.activation.gamma_c;
                               d["rho0"] = s.activation.rho0;
                               d["k"] = s.activation.k;
                               return d;
                             })
      .def_readonly("nq", &Model::nq, "number of position coordinates (20; 27 with a free root)")
      .def_readonly("nv", &Model::nv, "number of velocity coordinates = DoFs")
      .def(
          "neutral_q", [](const Model& s) { return to_numpy(s.neutral_q()); },
          "q of the neutral posture (all joint angles zero; a free root at its model pose)")
      .def(
          "mass_matrix",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            return to_numpy(allmin::mass_matrix(s, d, vector_arg(q, "q", s.nq, "nq")));
          },
          py::arg("q"), "M(q), nv x nv (seed eq. 1)")
      .def(
          "bias_forces",
          [](const Model& s, const Array& q, const Array& qd) {
            allmin::Data d(s);
            return to_numpy(allmin::bias_forces(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                vector_arg(qd, "qd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"),
          "C(q, qd) of seed eq. 1: gravity, Coriolis and centrifugal generalized forces")
      .def(
          "forward_dynamics",
          [](const Model& s, const Array& q, const Array& qd, const Array& tau) {
            allmin::Data d(s);
            return to_numpy(allmin::forward_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(tau, "tau", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), "qdd = M^-1 (tau - C)")
      .def(
          "inverse_dynamics",
          [](const Model& s, const Array& q, const Array& qd, const Array& qdd) {
            allmin::Data d(s);
            return to_numpy(allmin::inverse_dynamics(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                     vector_arg(qd, "qd", s.nv, "nv"),
                                                     vector_arg(qdd, "qdd", s.nv, "nv")));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "tau = M qdd + C")
      .def(
          "body_poses",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
            std::vector<allmin::Vec3> positions;
            std::vector<allmin::Mat3> rotations;
            for (const auto& pose : d.body_pose) {
              positions.push_back(pose.p);
              rotations.push_back(pose.R);
            }
            return py::make_tuple(vec3_rows(positions), mat3_stack(rotations));
          },
          py::arg("q"),
          "(positions (n_bodies, 3), rotations (n_bodies, 3, 3)) of every body frame in the "
          "world, in body order")
      .def(
          "energy",
          [](const Model& s, const Array& q, const Array& qd) {
            allmin::Data d(s);
            const allmin::Energy e = allmin::energy(s, d, vector_arg(q, "q", s.nq, "nq"),
                                                    vector_arg(qd, "qd", s.nv, "nv"));
            py::dict out;
            out["kinetic"] = e.kinetic;
            out["potential"] = e.potential;
            out["total"] = e.kinetic + e.potential;
            return out;
          },
          py::arg("q"), py::arg("qd"), "kinetic and gravitational potential energy, J")
      .def(
          "center_of_mass",
          [](const Model& s, const Array& q) {
            allmin::Data d(s);
            allmin::kinematics_position(s, d, vector_arg(q, "q", s.nq, "nq"));
            return vec3_rows({allmin::center_of_mass(s, d)}).reshape({3});
          },
          py::arg("q"), "whole-body centre of mass in the world, m")
      .def(
          "joint_limit_forces",
          [](const Model& s, const Array& q, const Array& qd) {
            Eigen::VectorXd out(s.nv);
            allmin::joint_limit_forces(s, vector_arg(q, "q", s.nq, "nq"),
                                       vector_arg(qd, "qd", s.nv, "nv"), out);
            return to_numpy(out);
          },
          py::arg("q"), py::arg("qd"), "generalized joint-limit forces -f_lmt of seed eq. 2")
      .def("__repr__", [](const Model& s) {
        return "<allmin.Model '" + s.name + "': " + std::to_string(s.nbody()) + " bodies, " +
               std::to_string(s.njoint()) + " joints, " + std::to_string(s.ndof()) + " DoFs, " +
               std::to_string(s.nmuscle()) + " muscles>";
      });

  using allmin::Simulation;
  py::class_<Simulation>(
      m, "Simulation",
      "A running simulation of a model, stepped from Python: state y = [q | qd | "
      "l_CE | gamma] (state_names), stimulation u per muscle (excitation), "
      "SUNDIALS integrators (docs/simulation.md).")
      .def(py::init([](std::shared_ptr<Model> model, const std::string& integrator, double rtol,
                       double atol, double fixed_step, double max_step, bool muscles,
                       bool joint_limits, std::optional<py::dict> contacts) {
             allmin::IntegratorSettings s;
             if (integrator == "cvode_bdf") {
               s.kind = allmin::IntegratorKind::cvode_bdf;
             } else if (integrator == "arkode_erk") {
               s.kind = allmin::IntegratorKind::arkode_erk;
             } else if (integrator == "fixed_step") {
               s.kind = allmin::IntegratorKind::fixed_step;
             } else {
               throw py::value_error(
                   "integrator must be 'cvode_bdf', 'arkode_erk' or "
                   "'fixed_step', got '" +
                   integrator + "'");
             }
             for (const auto& [name, value] : {std::pair<const char*, double>{"rtol", rtol},
                                               {"atol", atol},
                                               {"fixed_step", fixed_step}}) {
               if (!(value > 0) || !std::isfinite(value)) {
                 throw py::value_error(std::string(name) + " must be a positive number");
               }
             }
             if (!(max_step >= 0)) throw py::value_error("max_step must be >= 0 (0: no limit)");
             s.rtol = rtol;
             s.atol = atol;
             s.fixed_step = fixed_step;
             s.max_step = max_step;
             allmin::Environment e;
             e.muscles = muscles;
             e.joint_limits = joint_limits;
             if (contacts) e.contacts = contacts_arg(*model, *contacts);
             e.integrator = s;
             return std::make_unique<Simulation>(*model, std::move(e));
           }),
           py::arg("model"), py::arg("integrator") = "cvode_bdf", py::arg("rtol") = 1e-6,
           py::arg("atol") = 1e-8, py::arg("fixed_step") = 1e-4, py::arg("max_step") = 0.0,
           py::arg("muscles") = true, py::arg("joint_limits") = true,
           py::arg("contacts") = py::none(), py::keep_alive<1, 2>())
      .def(
          "rest_state",
          [](const Simulation& sim, std::optional<Array> q, double gamma) {
            const Model& mod = sim.model();
            Eigen::VectorXd qv =
                q ? vector_arg(*q, "q", mod.nq, "nq") : Eigen::VectorXd::Zero(mod.nq);
            if (!q && mod.root_nv() > 0) qv[3] = 1;  // identity quaternion
            if (!(gamma >= 0 && gamma <= 1)) throw py::value_error("gamma must be in [0, 1]");
            std::vector<allmin::EquilibriumStatus> statuses;
            const Eigen::VectorXd y = sim.rest_state(qv, gamma, &statuses);
            for (int i = 0; i < mod.nmuscle(); ++i) {
              if (statuses[i] != allmin::EquilibriumStatus::ok) {
                throw py::value_error("muscle '" + mod.muscle_names[i] +
                                      "' has no static equilibrium here: " +
                                      std::string(allmin::to_string(statuses[i])));
              }
            }
            return to_numpy(y);
          },
          py::arg("q") = py::none(), py::arg("gamma") = 0.01,
          "a state at rest at posture q (default neutral): zero velocities, every muscle at "
          "calcium level gamma in static equilibrium; ValueError if a muscle has none")
      .def(
          "reset",
          [](Simulation& sim, const Array& y0, double t0) {
            sim.reset(t0, vector_arg(y0, "y0", sim.layout().size, "state size"));
          },
          py::arg("y0"), py::arg("t0") = 0.0, "start (or restart) from state y0 at time t0")
      .def(
          "step",
          [](Simulation& sim, double dt) {
            if (!(dt > 0)) throw py::value_error("dt must be positive");
            return to_numpy(sim.step(dt));
          },
          py::arg("dt"), "advance by dt seconds; returns the state")
      .def(
          "advance_to", [](Simulation& sim, double t) { return to_numpy(sim.advance_to(t)); },
          py::arg("t"), "advance to time t; returns the state")
      .def(
          "set_breakpoints",
          [](Simulation& sim, const std::vector<double>& times) { sim.set_breakpoints(times); },
          py::arg("times"),
          "times [s] at which the integrator must stop rather than step across, e.g. where "
          "you will change the excitation or where an input has a kink: the integrator then "
          "lands on each one exactly (otherwise it may have run past a requested time, and a "
          "change made there takes effect at its internal time). Replaces earlier ones; times "
          "<= 0 and duplicates are ignored")
      .def_property_readonly("time", &Simulation::time)
      .def_property(
          "state", [](const Simulation& sim) { return to_numpy(sim.state()); },
          [](Simulation& sim, const Array& y) {
            sim.reset(sim.time(), vector_arg(y, "state", sim.layout().size, "state size"));
          },
          "the state y; setting it restarts the integrator at the current time")
      .def_property(
          "excitation", [](Simulation& sim) { return to_numpy(Eigen::VectorXd(sim.excitation())); },
          [](Simulation& sim, const Array& u) {
            sim.excitation() = vector_arg(u, "excitation", sim.model().nmuscle(), "n_muscles");
          },
          "stimulation u per muscle (held constant between steps, clamped to [0, 1])")
      .def(
          "set_excitation",
          [](Simulation& sim, const std::string& name, double u) {
            if (!std::isfinite(u)) throw py::value_error("u must be finite");
            sim.excitation()[muscle_index(sim.model(), name)] = u;
          },
          py::arg("name"), py::arg("u"))
      .def(
          "add_lambda_controller",
          [](Simulation& sim, std::optional<std::vector<std::string>> muscles, py::object kp,
             py::object kd, double delay, py::object lambda_, py::object dlambda, bool hybrid) {
            const Model& mod = sim.model();
            const std::vector<int> ids = muscle_indices(mod, muscles);
            const auto kps = per_muscle_values(mod, ids, kp, 3.0, "kp");
            const auto kds = per_muscle_values(mod, ids, kd, 1.0, "kd");
            const auto lambdas = per_muscle_values(
                mod, ids, lambda_, std::numeric_limits<double>::quiet_NaN(), "lambda_");
            const auto dlambdas = per_muscle_values(mod, ids, dlambda, 0.0, "dlambda");
            std::vector<allmin::LambdaParameters> params(ids.size());
            for (size_t i = 0; i < ids.size(); ++i)
              params[i] = {kps[i], kds[i], lambdas[i], dlambdas[i]};
            std::shared_ptr<allmin::Controller> c;
            try {
              c = std::make_shared<allmin::LambdaController>(ids, params, delay, hybrid);
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
            add_controller(sim, c);
          },
          py::arg("muscles") = py::none(), py::arg("kp") = 3.0, py::arg("kd") = 1.0,
          py::arg("delay") = 0.0, py::arg("lambda_") = py::none(), py::arg("dlambda") = 0.0,
          py::arg("hybrid") = false,
          "equilibrium-point (lambda) control of `muscles` (default all): u = clamp([kp (l_CE - "
          "lambda) + kd (dl_CE - dlambda)] / l_CEopt, 0, 1) while l_CE > lambda, else 0, with "
          "l_CE, dl_CE delayed by `delay` s; hybrid=True adds the open-loop excitation before "
          "clamping. kp (dimensionless), kd [s], lambda_ [m] (default: the l_CE at the next "
          "reset) and dlambda [m/s]: a number, a list per muscle or a dict by muscle name")
      .def(
          "add_reflex_controller",
          [](Simulation& sim, std::optional<std::vector<std::string>> muscles, py::object threshold,
             double delay, py::object reference) {
            const Model& mod = sim.model();
            const std::vector<int> ids = muscle_indices(mod, muscles);
            const auto thresholds = per_muscle_values(mod, ids, threshold, 0.05, "threshold");
            const auto references = per_muscle_values(
                mod, ids, reference, std::numeric_limits<double>::quiet_NaN(), "reference");
            std::vector<allmin::ReflexParameters> params(ids.size());
            for (size_t i = 0; i < ids.size(); ++i) params[i] = {thresholds[i], references[i]};
            std::shared_ptr<allmin::Controller> c;
            try {
              c = std::make_shared<allmin::ReflexController>(ids, params, delay);
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
            add_controller(sim, c);
          },
          py::arg("muscles") = py::none(), py::arg("threshold") = 0.05, py::arg("delay") = 0.0,
          py::arg("reference") = py::none(),
          "stretch reflex: u = 1 once the delayed CE strain (l_CE - reference) / reference "
          "exceeds `threshold`, held while the strain stays >= 0; otherwise the open-loop "
          "excitation. reference [m] defaults to the l_CE at the next reset")
      .def(
          "add_callback_controller",
          [](Simulation& sim, py::function callback,
             std::optional<std::vector<std::string>> muscles, double delay) {
            std::shared_ptr<allmin::Controller> c;
            try {
              c = std::make_shared<PythonController>(muscle_indices(sim.model(), muscles), delay,
                                                     std::move(callback));
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
            add_controller(sim, c);
          },
          py::arg("callback"), py::arg("muscles") = py::none(), py::arg("delay") = 0.0,
          "a controller in Python: callback(t, lce, dlce, u_open) -> u, 1-D arrays over "
          "`muscles` (default all, in the order given), lce [m] and dlce [m/s] delayed by "
          "`delay` s, u_open the open-loop excitation. Called in every right-hand side with "
          "the GIL held: far slower than the built-in controllers")
      .def_property_readonly(
          "controllers",
          [](const Simulation& sim) {
            py::list out;
            for (const auto& c : sim.controllers().controllers())
              out.append(controller_dict(sim.model(), *c));
            return out;
          },
          "the controllers and their parameters (lambda filled in once started)")
      .def_property_readonly(
          "applied_excitation",
          [](Simulation& sim) { return to_numpy(sim.data().muscle_excitation); },
          "the stimulation u each muscle received at the current state: the open-loop "
          "excitation, or its controller's command")
      .def_property_readonly(
          "muscle_dlce", [](Simulation& sim) { return to_numpy(sim.data().muscle_dlce); },
          "dl_CE/dt of every muscle at the current state [m/s]")
      .def_property_readonly("state_names",
                             [](const Simulation& sim) {
                               std::vector<std::string> names;
                               for (int i = 0; i < sim.layout().size; ++i)
                                 names.push_back(allmin::state_name(sim.model(), i));
                               return names;
                             })
      .def_property_readonly(
          "contact",
          [](const Simulation& sim) {
            const allmin::ContactData& c = sim.contact_data();
            py::dict d;
            d["force"] = vec3_rows(c.force);
            d["normal_force"] = py::array_t<double>(static_cast<py::ssize_t>(c.normal_force.size()),
                                                    c.normal_force.data());
            d["penetration"] = py::array_t<double>(static_cast<py::ssize_t>(c.penetration.size()),
                                                   c.penetration.data());
            std::vector<bool> sliding(c.sliding.begin(), c.sliding.end());
            d["sliding"] = sliding;
            return d;
          },
          "per contact pair at the current state: world force on the body (n, 3) [N], normal "
          "force [N], penetration [m], sliding (the friction mode, switched at located events)")
      .def_property_readonly("stats", [](const Simulation& sim) {
        const allmin::IntegratorStats st = sim.stats();
        py::dict d;
        d["steps"] = st.steps;
        d["rhs_evaluations"] = st.rhs_evaluations;
        d["jacobian_evaluations"] = st.jacobian_evaluations;
        d["error_test_failures"] = st.error_test_failures;
        d["nonlinear_failures"] = st.nonlinear_failures;
        d["events"] = st.events;
        return d;
      });
}
