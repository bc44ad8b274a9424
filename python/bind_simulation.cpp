// The Simulation class (simulation/) and its muscle-level controllers (controllers/).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "allmin/controllers/lambda_controller.hpp"
#include "allmin/controllers/reflex_controller.hpp"
#include "allmin/simulation/settle.hpp"
#include "allmin/simulation/simulation.hpp"
#include "allmin/simulation/state.hpp"
#include "binding.hpp"

namespace py = pybind11;
using allmin::Model;
using namespace allmin::python;

namespace {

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

// The dlambda of `muscle` under a lambda controller (0 if it has none: set_lambda reports it).
double current_dlambda(const allmin::Simulation& sim, int muscle) {
  for (const auto& c : sim.controllers().controllers()) {
    const auto* l = dynamic_cast<const allmin::LambdaController*>(c.get());
    if (l == nullptr) continue;
    const auto at = std::find(l->muscles().begin(), l->muscles().end(), muscle);
    if (at != l->muscles().end()) return l->parameters()[at - l->muscles().begin()].dlambda;
  }
  return 0;
}

// Adds a controller, turning the C++ argument errors into ValueError.
void add_controller(allmin::Simulation& sim, std::shared_ptr<allmin::Controller> controller) {
  try {
    sim.add_controller(std::move(controller));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

// The value of `E` whose C++ to_string() is `text` (the C++ spelling, in one place), or a
// ValueError listing them.
template <typename E>
E enum_arg(const std::string& text, std::initializer_list<E> values, const char* name) {
  std::string choices;
  for (const E value : values) {
    if (allmin::to_string(value) == text) return value;
    choices += (choices.empty() ? "'" : ", '") + std::string(allmin::to_string(value)) + "'";
  }
  throw py::value_error(std::string(name) + " must be one of " + choices + ", got '" + text + "'");
}

// Every IntegratorSettings field from Simulation's keyword arguments, checked as the scenario
// reader checks its integrator section.
struct IntegratorArgs {
  std::string kind, jacobian, linear_solver;
  double rtol, atol, fixed_step, max_step;
  long max_steps;
  int max_order, jacobian_interval;
  std::optional<Array> atol_per_state;
};

allmin::IntegratorSettings integrator_settings(const IntegratorArgs& a, int state_size) {
  using allmin::IntegratorKind, allmin::JacobianMethod, allmin::LinearSolverKind;
  allmin::IntegratorSettings s;
  s.kind = enum_arg(
      a.kind, {IntegratorKind::cvode_bdf, IntegratorKind::arkode_erk, IntegratorKind::fixed_step},
      "integrator");
  s.jacobian = enum_arg(
      a.jacobian, {JacobianMethod::structured, JacobianMethod::difference_quotient}, "jacobian");
  s.linear_solver = enum_arg(a.linear_solver, {LinearSolverKind::schur, LinearSolverKind::dense},
                             "linear_solver");
  for (const auto& [name, value] : {std::pair<const char*, double>{"rtol", a.rtol},
                                    {"atol", a.atol},
                                    {"fixed_step", a.fixed_step}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw py::value_error(std::string(name) + " must be a positive number");
    }
  }
  if (!(a.max_step >= 0)) throw py::value_error("max_step must be >= 0 (0: no limit)");
  if (a.max_steps < 1) throw py::value_error("max_steps must be >= 1");
  if (a.max_order < 0 || a.max_order > 5) {
    throw py::value_error("max_order must be in [0, 5] (0: CVODE's 5)");
  }
  if (a.jacobian_interval < 0) {
    throw py::value_error("jacobian_interval must be >= 0 (0: CVODE's 51)");
  }
  const allmin::IntegratorSettings defaults;
  if (s.kind != IntegratorKind::cvode_bdf &&
      (a.max_order != defaults.max_order || a.jacobian_interval != defaults.jacobian_interval)) {
    throw py::value_error("max_order and jacobian_interval are only for integrator 'cvode_bdf'");
  }
  s.rtol = a.rtol;
  s.atol = a.atol;
  s.fixed_step = a.fixed_step;
  s.max_step = a.max_step;
  s.max_steps = a.max_steps;
  s.max_order = a.max_order;
  s.jacobian_interval = a.jacobian_interval;
  if (a.atol_per_state) {
    const Eigen::VectorXd v =
        vector_arg(*a.atol_per_state, "atol_per_state", state_size, "state size");
    if ((v.array() <= 0).any()) throw py::value_error("atol_per_state must be positive");
    s.atol_per_state.assign(v.data(), v.data() + v.size());
  }
  return s;
}

py::dict settings_dict(const allmin::IntegratorSettings& s) {
  py::dict d;
  d["integrator"] = std::string(allmin::to_string(s.kind));
  d["rtol"] = s.rtol;
  d["atol"] = s.atol;
  d["atol_per_state"] = s.atol_per_state;
  d["fixed_step"] = s.fixed_step;
  d["max_step"] = s.max_step;
  d["max_steps"] = s.max_steps;
  d["max_order"] = s.max_order;
  d["jacobian_interval"] = s.jacobian_interval;
  d["jacobian"] = std::string(allmin::to_string(s.jacobian));
  d["linear_solver"] = std::string(allmin::to_string(s.linear_solver));
  return d;
}

using SimulationClass = py::class_<allmin::Simulation>;

void bind_construction(SimulationClass& cls) {
  using allmin::Simulation;
  const allmin::IntegratorSettings defaults;
  // The model by reference: None or a foreign object is a TypeError (a holder argument would
  // take None as a null pointer).
  cls.def(
      py::init([](const ModelHandle& model, const std::string& integrator, double rtol, double atol,
                  double fixed_step, double max_step, bool muscles, bool joint_limits,
                  std::optional<py::dict> contacts, long max_steps, int max_order,
                  int jacobian_interval, const std::string& jacobian,
                  const std::string& linear_solver, std::optional<Array> atol_per_state) {
        allmin::Environment environment;
        environment.muscles = muscles;
        environment.joint_limits = joint_limits;
        if (contacts) environment.contacts = contacts_arg(model, *contacts);
        // The state size (for atol_per_state): the layout with these contacts.
        const int size = allmin::state_layout(model, environment).size;
        environment.integrator = integrator_settings(
            {integrator, jacobian, linear_solver, rtol, atol, fixed_step, max_step, max_steps,
             max_order, jacobian_interval, std::move(atol_per_state)},
            size);
        return std::make_unique<Simulation>(model, std::move(environment));
      }),
      py::arg("model").none(false), py::arg("integrator") = std::string(to_string(defaults.kind)),
      py::arg("rtol") = defaults.rtol, py::arg("atol") = defaults.atol,
      py::arg("fixed_step") = defaults.fixed_step, py::arg("max_step") = defaults.max_step,
      py::arg("muscles") = true, py::arg("joint_limits") = true, py::arg("contacts") = py::none(),
      py::arg("max_steps") = defaults.max_steps, py::arg("max_order") = defaults.max_order,
      py::arg("jacobian_interval") = defaults.jacobian_interval,
      py::arg("jacobian") = std::string(to_string(defaults.jacobian)),
      py::arg("linear_solver") = std::string(to_string(defaults.linear_solver)),
      py::arg("atol_per_state") = py::none(), py::keep_alive<1, 2>(),
      "integrator: 'cvode_bdf', 'arkode_erk' or 'fixed_step'; the other integrator "
      "arguments are the fields of IntegratorSettings (simulation/integrator.hpp): rtol, atol "
      "(or atol_per_state, one per state), fixed_step [s], max_step [s] (0: no limit), "
      "max_steps per advance, and for cvode_bdf max_order (0: 5), jacobian_interval, "
      "jacobian ('structured', 'difference_quotient'), linear_solver ('schur', 'dense')");
  cls.def_property_readonly(
      "integrator_settings",
      [](const Simulation& sim) { return settings_dict(sim.integrator().settings()); },
      "the settings the integrator runs with (as given to the constructor; max_step may be "
      "lowered by controller delays)");
}

void bind_stepping(SimulationClass& cls) {
  using allmin::Simulation;
  cls.def(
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
          "settle",
          [](Simulation& sim, const Array& y0, double tolerance, double max_time) {
            allmin::SettleSettings settings;
            finite_arg(tolerance, "tolerance", true);
            finite_arg(max_time, "max_time", true);
            settings.tolerance = tolerance;
            settings.max_time = max_time;
            const allmin::SettleResult r = allmin::settle(
                sim.model(), sim.environment(),
                vector_arg(y0, "y0", sim.layout().size, "state size"), sim.excitation(), settings);
            py::dict out;
            out["converged"] = r.converged;
            out["time"] = r.time;
            out["wall_time"] = r.wall_time;
            out["steps"] = r.steps;
            out["rhs_evaluations"] = r.rhs_evaluations;
            out["max_qd"] = r.max_qd;
            out["max_qdd"] = r.max_qdd;
            out["max_dlce_rel"] = r.max_dlce;
            out["max_dgamma"] = r.max_dgamma;
            out["y"] = to_numpy(r.y);
            return out;
          },
          py::arg("y0"), py::arg("tolerance") = 1e-3, py::arg("max_time") = 5.0,
          "the settled start from y0 (simulation/settle.hpp): a damped pre-run with the current "
          "excitation held, the vehicle frozen at its t = 0 pose and the controllers off; a dict "
          "with converged, time, wall_time, steps, rhs_evaluations, the residual max_qd, "
          "max_qdd, max_dlce_rel, max_dgamma and the state y (zero velocities) to reset() from")
      .def(
          "reset",
          [](Simulation& sim, const Array& y0, double t0) {
            finite_arg(t0, "t0");
            sim.reset(t0, vector_arg(y0, "y0", sim.layout().size, "state size"));
          },
          py::arg("y0"), py::arg("t0") = 0.0, "start (or restart) from state y0 at time t0")
      .def(
          "step",
          [](Simulation& sim, double dt) {
            finite_arg(dt, "dt", true);
            return to_numpy(sim.step(dt));
          },
          py::arg("dt"), "advance by dt seconds; returns the state")
      .def(
          "advance_to",
          [](Simulation& sim, double t) {
            finite_arg(t, "t");
            return to_numpy(sim.advance_to(t));
          },
          py::arg("t"), "advance to time t; returns the state")
      .def(
          "set_breakpoints",
          [](Simulation& sim, const std::vector<double>& times) {
            for (const double t : times) finite_arg(t, "times");
            sim.set_breakpoints(times);
          },
          py::arg("times"),
          "times [s] at which the integrator must stop rather than step across, e.g. where "
          "an input has a kink: the integrator then lands on each one exactly (a change of "
          "the excitation or of a lambda between steps restarts it at the current time "
          "anyway). Replaces earlier ones; times <= 0 and duplicates are ignored")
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
            const Eigen::VectorXd v = vector_arg(u, "excitation", sim.model().nmuscle(), "nmuscle");
            for (int i = 0; i < v.size(); ++i) {
              excitation_arg(v[i], "excitation of muscle '" + sim.model().muscle_names[i] + "'");
            }
            sim.excitation() = v;
          },
          "stimulation u per muscle (held constant between steps), each in [0, 1] (ValueError "
          "otherwise: the activation dynamics are defined there, and nothing clamps it); a "
          "change takes effect at the current time")
      .def(
          "set_excitation",
          [](Simulation& sim, const std::string& name, double u) {
            const int m = muscle_index(sim.model(), name);
            excitation_arg(u, "u");
            sim.excitation()[m] = u;
          },
          py::arg("name"), py::arg("u"),
          "the open-loop stimulation u of one muscle, in [0, 1] (ValueError otherwise, NaN "
          "included; KeyError for an unknown muscle); takes effect at the current time (the "
          "next step restarts the integrator there)");
}

void bind_controllers(SimulationClass& cls) {
  using allmin::Simulation;
  cls.def(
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
      .def(
          "set_lambda",
          [](Simulation& sim, const std::string& name, double lambda_,
             std::optional<double> dlambda) {
            const int m = muscle_index(sim.model(), name);
            try {
              sim.set_lambda(m, lambda_, dlambda ? *dlambda : current_dlambda(sim, m));
            } catch (const std::invalid_argument& e) {
              throw py::value_error(std::string(e.what()) + " (muscle '" + name + "')");
            }
          },
          py::arg("name"), py::arg("lambda_"), py::arg("dlambda") = py::none(),
          "the target lambda_ [m] (and dlambda [m/s]; default: unchanged) of a muscle under a "
          "lambda or hybrid controller, from the current time on (the next step restarts the "
          "integrator there); ValueError for a muscle without one")
      .def_property_readonly(
          "controllers",
          [](const Simulation& sim) {
            py::list out;
            for (const auto& c : sim.controllers().controllers())
              out.append(controller_dict(sim.model(), *c));
            return out;
          },
          "the controllers and their parameters (lambda filled in once started)");
}

void bind_state(SimulationClass& cls) {
  using allmin::Simulation;
  cls.def_property_readonly(
         "data", [](Simulation& sim) -> allmin::Data& { return sim.data(); },
         py::return_value_policy::reference_internal,
         "the simulation's workspace (allmin.Data, numpy views) at the current state: every "
         "stage's results, as the right-hand side left them")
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
                                 names.push_back(allmin::state_name(sim.model(), sim.layout(), i));
                               return names;
                             })
      .def_property_readonly(
          "belt_data",
          [](const Simulation& sim) {
            const allmin::BeltData& b = sim.workspace().belt;
            const auto array = [](const std::vector<double>& v) {
              return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
            };
            py::dict d;
            d["names"] = [&sim] {
              std::vector<std::string> names;
              for (const allmin::Belt& belt : sim.environment().belts.belts)
                names.push_back(belt.name);
              return names;
            }();
            d["tension"] = array(b.tension);
            d["length"] = array(b.length);
            d["strain"] = array(b.strain);
            return d;
          },
          "per belt at the current state (the environment's order): names, tension [N], path "
          "length [m], strain")
      .def_property_readonly(
          "contact_data",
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

}  // namespace

void bind_simulation(py::module_& m) {
  SimulationClass cls(m, "Simulation",
                      "A running simulation of a model, stepped from Python: state y = [q | qd | "
                      "l_CE | gamma] (state_names), stimulation u per muscle (excitation), "
                      "SUNDIALS integrators (docs/simulation.md).");
  bind_construction(cls);
  bind_stepping(cls);
  bind_controllers(cls);
  bind_state(cls);
}
