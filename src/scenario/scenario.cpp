#include "scenario/scenario.hpp"

#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "model/load_model.hpp"
#include "model/yaml_reader.hpp"
#include "scenario/controllers_section.hpp"

namespace allmin {
namespace {

namespace fs = std::filesystem;
using yaml::MapReader;

constexpr double kDegree = std::numbers::pi / 180;

// "field[i]" (an ostringstream: GCC 12 warns falsely on some string operator+ chains).
std::string indexed(const std::string& field, size_t i) {
  std::ostringstream out;
  out << field << "[" << i << "]";
  return out.str();
}

// The value of an optional key, or an undefined node (false in a condition) when absent.
YAML::Node present(MapReader& map, std::string_view key) {
  return map.has(key) ? map.optional(key) : YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

LoadedScenario load_scenario(const std::string& file) {
  const yaml::Reader reader(file);
  const YAML::Node root = yaml::load_file(file);
  if (!root.IsMap()) reader.fail(root, "(top level)", "a scenario file is a YAML mapping");
  MapReader top(reader, root, "",
                {"format", "description", "model", "duration", "output_rate", "integrator",
                 "forces", "initial", "stimulation", "contacts", "controllers"});
  const YAML::Node format = top.required("format");
  if (reader.string(format, "format") != "allmin-scenario/1") {
    reader.fail(format, "format", "expected 'allmin-scenario/1'");
  }
  Scenario s;
  s.file = file;
  // The model: 'bundled' or a file relative to the scenario.
  const YAML::Node model_node = present(top, "model");
  const std::string model_ref = model_node ? reader.string(model_node, "model") : "bundled";
  if (model_ref == "bundled") {
    s.model_file = bundled_model_path();
  } else {
    const fs::path path = fs::path(model_ref).is_absolute()
                              ? fs::path(model_ref)
                              : fs::path(file).parent_path() / model_ref;
    if (!fs::exists(path)) reader.fail(model_node, "model", "no file '" + path.string() + "'");
    s.model_file = path.string();
  }
  Model model = load_model(s.model_file);

  s.duration = reader.positive(top.required("duration"), "duration");
  if (const YAML::Node n = present(top, "output_rate")) {
    s.output_rate = reader.positive(n, "output_rate");
  }
  if (const YAML::Node n = present(top, "integrator")) {
    MapReader m(reader, n, "integrator", {"kind", "rtol", "atol", "step", "max_step"});
    if (const YAML::Node k = present(m, "kind")) {
      const std::string kind =
          reader.choice(k, m.field("kind"), {"cvode_bdf", "arkode_erk", "fixed_step"});
      s.integrator.kind = kind == "cvode_bdf"    ? IntegratorKind::cvode_bdf
                          : kind == "arkode_erk" ? IntegratorKind::arkode_erk
                                                 : IntegratorKind::fixed_step;
    }
    if (const YAML::Node v = present(m, "rtol"))
      s.integrator.rtol = reader.positive(v, m.field("rtol"));
    if (const YAML::Node v = present(m, "atol"))
      s.integrator.atol = reader.positive(v, m.field("atol"));
    if (const YAML::Node v = present(m, "step"))
      s.integrator.fixed_step = reader.positive(v, m.field("step"));
    if (const YAML::Node v = present(m, "max_step"))
      s.integrator.max_step = reader.non_negative(v, m.field("max_step"));
  }
  if (const YAML::Node n = present(top, "forces")) {
    MapReader m(reader, n, "forces", {"muscles", "joint_limits"});
    const auto flag = [&](const char* key, bool& out) {
      if (const YAML::Node v = present(m, key)) {
        if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false")) {
          reader.fail(v, m.field(key), "expected true or false");
        }
        out = v.Scalar() == "true";
      }
    };
    flag("muscles", s.muscles);
    flag("joint_limits", s.joint_limits);
  }

  // Initial state.
  s.initial_q = Eigen::VectorXd::Zero(model.nq);
  if (model.root_nv() > 0) s.initial_q[3] = 1;  // identity quaternion
  if (const YAML::Node n = present(top, "initial")) {
    MapReader m(reader, n, "initial", {"posture", "gamma"});
    if (const YAML::Node posture = present(m, "posture")) {
      MapReader p(reader, posture, m.field("posture"), {});
      for (const auto& item : posture) {
        const std::string dof = item.first.as<std::string>();
        const int d = model.dof_id(dof);
        if (d < 0 || d < model.root_nv()) {
          reader.fail(item.first, p.field(dof), "no joint DoF named '" + dof + "' in the model");
        }
        const double deg = reader.number(item.second, p.field(dof));
        s.initial_q[model.nq - model.nv + d] = deg * kDegree;
      }
    }
    if (const YAML::Node g = present(m, "gamma")) {
      s.initial_gamma = reader.non_negative(g, m.field("gamma"));
      if (s.initial_gamma > 1) reader.fail(g, m.field("gamma"), "must be in [0, 1]");
    }
  }
  // Stimulation: a constant or a piecewise-linear profile per muscle, in [0, 1].
  const auto stimulation_value = [&](const YAML::Node& node, const std::string& field) {
    const double u = reader.non_negative(node, field);
    if (u > 1) reader.fail(node, field, "stimulation must be in [0, 1]");
    return u;
  };
  const auto profile = [&](const YAML::Node& node, const std::string& field) {
    if (!node.IsMap()) return PiecewiseLinear<double>({0.0}, {stimulation_value(node, field)});
    MapReader p(reader, node, field, {"times", "values"});
    const YAML::Node times = p.required("times"), values = p.required("values");
    reader.require_sequence(times, p.field("times"));
    reader.require_sequence(values, p.field("values"));
    if (times.size() == 0 || times.size() != values.size()) {
      reader.fail(values, p.field("values"), "needs as many entries as times (at least one)");
    }
    std::vector<double> t, u;
    for (size_t i = 0; i < times.size(); ++i) {
      const std::string time_field = indexed(p.field("times"), i);
      t.push_back(reader.number(times[i], time_field));
      if (i > 0 && !(t[i] > t[i - 1])) reader.fail(times[i], time_field, "times must increase");
      u.push_back(stimulation_value(values[i], indexed(p.field("values"), i)));
    }
    return PiecewiseLinear<double>(t, u);
  };
  s.stimulation.assign(model.nmuscle(), PiecewiseLinear<double>({0.0}, {0.0}));
  if (const YAML::Node n = present(top, "stimulation")) {
    MapReader m(reader, n, "stimulation", {});
    if (const YAML::Node d = present(m, "default")) {
      s.stimulation.assign(model.nmuscle(), profile(d, m.field("default")));
    }
    for (const auto& item : n) {
      const std::string name = item.first.as<std::string>();
      if (name == "default") continue;
      const int id = model.muscle_id(name);
      if (id < 0) reader.fail(item.first, m.field(name), "no muscle named '" + name + "'");
      s.stimulation[id] = profile(item.second, m.field(name));
    }
  }

  if (const YAML::Node n = present(top, "contacts")) {
    MapReader m(reader, n, "contacts", {"planes", "spheres", "pairs"});
    std::map<std::string, int> planes, spheres;
    if (const YAML::Node list = present(m, "planes")) {
      reader.require_sequence(list, m.field("planes"));
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string f = m.field("planes") + "[" + std::to_string(i) + "]";
        MapReader e(reader, list[i], f, {"name", "point", "normal"});
        ContactPlane plane;
        const YAML::Node name = e.required("name");
        plane.name = reader.name(name, e.field("name"));
        plane.point = reader.vec3(e.required("point"), e.field("point"));
        const YAML::Node normal = e.required("normal");
        plane.normal = reader.vec3(normal, e.field("normal"));
        if (!(plane.normal.norm() > 0)) reader.fail(normal, e.field("normal"), "must be nonzero");
        if (!planes.emplace(plane.name, static_cast<int>(i)).second)
          reader.fail(name, e.field("name"), "duplicate plane name '" + plane.name + "'");
        s.contacts.planes.push_back(plane);
      }
    }
    if (const YAML::Node list = present(m, "spheres")) {
      reader.require_sequence(list, m.field("spheres"));
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string f = m.field("spheres") + "[" + std::to_string(i) + "]";
        MapReader e(reader, list[i], f, {"name", "body", "center", "radius"});
        ContactSphere sphere;
        const YAML::Node name = e.required("name");
        sphere.name = reader.name(name, e.field("name"));
        const YAML::Node body = e.required("body");
        const std::string body_name = reader.string(body, e.field("body"));
        sphere.body = model.body_id(body_name);
        if (sphere.body < 0)
          reader.fail(body, e.field("body"), "no body named '" + body_name + "'");
        sphere.center = reader.vec3(e.required("center"), e.field("center"));
        sphere.radius = reader.positive(e.required("radius"), e.field("radius"));
        if (!spheres.emplace(sphere.name, static_cast<int>(i)).second)
          reader.fail(name, e.field("name"), "duplicate sphere name '" + sphere.name + "'");
        s.contacts.spheres.push_back(sphere);
      }
    }
    if (const YAML::Node list = present(m, "pairs")) {
      reader.require_sequence(list, m.field("pairs"));
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string f = m.field("pairs") + "[" + std::to_string(i) + "]";
        MapReader e(reader, list[i], f,
                    {"sphere", "plane", "stiffness", "exponent", "dissipation", "mu_static",
                     "mu_kinetic", "tangential_stiffness", "tangential_damping"});
        ContactPair pair;
        const YAML::Node sphere = e.required("sphere"), plane = e.required("plane");
        const std::string sphere_name = reader.string(sphere, e.field("sphere"));
        const std::string plane_name = reader.string(plane, e.field("plane"));
        if (!spheres.count(sphere_name))
          reader.fail(sphere, e.field("sphere"), "no sphere named '" + sphere_name + "'");
        if (!planes.count(plane_name))
          reader.fail(plane, e.field("plane"), "no plane named '" + plane_name + "'");
        pair.sphere = spheres[sphere_name];
        pair.plane = planes[plane_name];
        ContactLaw& law = pair.law;
        const std::pair<const char*, double*> positive[] = {
            {"stiffness", &law.stiffness},
            {"exponent", &law.exponent},
            {"tangential_stiffness", &law.tangential_stiffness},
            {"tangential_damping", &law.tangential_damping}};
        for (const auto& [key, target] : positive)
          if (const YAML::Node v = present(e, key)) *target = reader.positive(v, e.field(key));
        const std::pair<const char*, double*> non_negative[] = {{"dissipation", &law.dissipation},
                                                                {"mu_static", &law.mu_static},
                                                                {"mu_kinetic", &law.mu_kinetic}};
        for (const auto& [key, target] : non_negative)
          if (const YAML::Node v = present(e, key)) *target = reader.non_negative(v, e.field(key));
        if (law.mu_kinetic > law.mu_static) {
          reader.fail(e.loc(), f + ".mu_kinetic", "must not exceed mu_static");
        }
        s.contacts.pairs.push_back(pair);
      }
    }
    validate_contacts(model, s.contacts);
  }
  if (const YAML::Node n = present(top, "controllers")) {
    s.controllers = read_controllers(reader, n, "controllers", model, s.integrator);
  }
  return {std::move(model), std::move(s)};
}

}  // namespace allmin
