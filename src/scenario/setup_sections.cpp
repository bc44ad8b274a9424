// The scenario's sections that set up the run: model, root, integrator, forces, initial state
// and outputs (sections.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "allmin/model_file/load_model.hpp"
#include "allmin/scenario/sections.hpp"
#include "scenario/section_helpers.hpp"

namespace allmin {

namespace fs = std::filesystem;
using yaml::MapReader;
using namespace scenario_yaml;

std::string read_model_ref(const yaml::Reader& reader, const YAML::Node& node) {
  const std::string model_ref = node ? reader.string(node, "model") : "bundled";
  if (model_ref == "bundled") return bundled_model_path();
  // Empty, the path would be the scenario's folder.
  if (model_ref.empty()) reader.fail(node, "model", "is empty: give a model file or 'bundled'");
  const fs::path path = fs::path(model_ref).is_absolute()
                            ? fs::path(model_ref)
                            : fs::path(reader.file()).parent_path() / model_ref;
  if (!fs::exists(path)) reader.fail_missing(node, "model", path.string());
  if (fs::is_directory(path)) {
    reader.fail(node, "model",
                echo(path.string(), kPathEchoLimit) + " is a directory, not a model file");
  }
  return path.string();
}

bool read_root(const yaml::Reader& reader, const YAML::Node& node, ModelSpec& spec,
               VehicleMotion::Profile& p) {
  MapReader m(reader, node, "root", {"mode", "position", "rpy", "motion"});
  if (const YAML::Node mode = present(m, "mode")) {
    const std::string name = reader.choice(mode, m.field("mode"), {"fixed", "prescribed", "free"});
    spec.root_mode = name == "fixed"        ? RootMode::fixed
                     : name == "prescribed" ? RootMode::prescribed
                                            : RootMode::free;
  }
  if (const YAML::Node v = present(m, "position")) {
    spec.root_position = vec3_in(reader, v, m.field("position"), kLength);
  }
  if (const YAML::Node v = present(m, "rpy")) {
    spec.root_rotation = rotation_from_rpy(reader.vec3(v, m.field("rpy")) * kDegree);
  }
  const YAML::Node motion = present(m, "motion");
  if (!motion) return false;
  if (spec.root_mode != RootMode::prescribed) {
    reader.fail(motion, m.field("motion"), "a root motion needs mode: prescribed");
  }
  MapReader v(
      reader, motion, m.field("motion"),
      {"times", "acceleration", "angular_acceleration", "axis", "velocity", "angular_velocity"});
  p.times = knot_times(reader, v.required("times"), v.field("times"));
  const size_t n = p.times.size();
  p.linear_acceleration = vec3_list(reader, v.required("acceleration"), v.field("acceleration"), n);
  // Vehicle pulses: severe crashes peak near 100 g; 1e4 m/s^2 (1000 g) is no vehicle.
  const YAML::Node accelerations = v.required("acceleration");
  for (size_t i = 0; i < n; ++i)
    vec3_in(reader, accelerations[i], indexed(v.field("acceleration"), i), {-1e4, 1e4, "m/s^2"});
  p.angular_acceleration.assign(n, 0.0);
  if (const YAML::Node a = present(v, "angular_acceleration")) {
    p.angular_acceleration = number_list(reader, a, v.field("angular_acceleration"), n);
  }
  if (const YAML::Node a = present(v, "axis")) {
    p.axis = reader.vec3(a, v.field("axis"));
    if (!(p.axis.norm() > 0)) reader.fail(a, v.field("axis"), "must be nonzero");
  }
  if (const YAML::Node a = present(v, "velocity"))  // 1000 m/s: about 3x the speed of sound
    p.initial_velocity = vec3_in(reader, a, v.field("velocity"), {-1e3, 1e3, "m/s"});
  if (const YAML::Node a = present(v, "angular_velocity")) {
    p.initial_angular_velocity = reader.number(a, v.field("angular_velocity"));
  }
  return true;
}

IntegratorSettings read_integrator(const yaml::Reader& reader, const YAML::Node& node) {
  IntegratorSettings s;
  MapReader m(
      reader, node, "integrator",
      {"kind", "rtol", "atol", "step", "max_step", "max_steps", "max_order", "jacobian_interval"});
  if (const YAML::Node k = present(m, "kind")) {
    const std::string kind =
        reader.choice(k, m.field("kind"), {"cvode_bdf", "arkode_erk", "fixed_step"});
    s.kind = kind == "cvode_bdf"    ? IntegratorKind::cvode_bdf
             : kind == "arkode_erk" ? IntegratorKind::arkode_erk
                                    : IntegratorKind::fixed_step;
  }
  // rtol: below 1e-12 (about 1e4 rounding units of a double) no solver meets it; above 0.1 a
  // step may be 10 % wrong and the run is no solution (rtol 1e3 ended with 1.7e14 rad).
  if (const YAML::Node v = present(m, "rtol"))
    s.rtol = in_range(reader, v, m.field("rtol"), {1e-12, 0.1, ""});
  // atol, in the states' units (rad, m, rad/s, the calcium level): above 1e-3 it exceeds 2 %
  // of a fibre length (l_CEopt 0.05 m) and of low calcium levels (0.01 and up) (atol 1e26
  // diverged); below 1e-14 it is round-off of the states.
  if (const YAML::Node v = present(m, "atol"))
    s.atol = in_range(reader, v, m.field("atol"), {1e-14, 1e-3, ""});
  // fixed_step: 10 ns to 10 ms (the output step at 100 Hz; explicit steps are stable on the
  // stiff tendons only below about 1e-5 s).
  if (const YAML::Node v = present(m, "step"))
    s.fixed_step = in_range(reader, v, m.field("step"), {1e-8, 0.01, "s"});
  if (const YAML::Node v = present(m, "max_step")) {
    s.max_step = reader.non_negative(v, m.field("max_step"));
    if (s.max_step > 0) in_range(reader, v, m.field("max_step"), {1e-8, 1e4, "s"});  // 0: none
  }
  // Whole numbers, within ranges (a bounded step count turns a crawling run into an error).
  const auto whole = [&](const char* key, double low, double high) {
    const YAML::Node v = m.optional(key);
    const double x = reader.number(v, m.field(key));
    if (!(x >= low && x <= high) || x != std::floor(x)) {
      std::ostringstream rule;
      rule << "must be a whole number in [" << low << ", " << high << "]";
      reader.fail(v, m.field(key), rule.str());
    }
    return static_cast<long>(x);
  };
  // max_order and jacobian_interval are CVODE's options.
  const auto cvode_only = [&](const char* key) {
    if (s.kind != IntegratorKind::cvode_bdf)
      reader.fail(m.optional(key), m.field(key), "only for kind cvode_bdf");
  };
  if (m.has("max_steps")) s.max_steps = whole("max_steps", 1, 1e9);
  if (m.has("max_order")) {
    cvode_only("max_order");
    s.max_order = static_cast<int>(whole("max_order", 1, 5));
  }
  if (m.has("jacobian_interval")) {
    cvode_only("jacobian_interval");
    s.jacobian_interval = static_cast<int>(whole("jacobian_interval", 1, 1e6));
  }
  return s;
}

void read_forces(const yaml::Reader& reader, const YAML::Node& node, Scenario& s) {
  MapReader m(reader, node, "forces", {"muscles", "joint_limits"});
  if (const YAML::Node v = present(m, "muscles"))
    s.muscles = read_bool(reader, v, m.field("muscles"));
  if (const YAML::Node v = present(m, "joint_limits"))
    s.joint_limits = read_bool(reader, v, m.field("joint_limits"));
}

Eigen::VectorXd default_initial_q(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  if (model.root_nv() > 0) {  // a free root starts at the model's (or the scenario's) root pose
    const Eigen::Quaterniond orientation(model.root_rotation);
    q.head<3>() = model.root_position;
    q.segment<4>(3) << orientation.w(), orientation.x(), orientation.y(), orientation.z();
  }
  return q;
}

void read_settle(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
                 SettleSpec& settle) {
  settle.given = true;
  settle.loc = yaml::loc_of(node);
  if (node.IsScalar()) {
    settle.enabled = read_bool(reader, node, field);
    return;
  }
  MapReader m(reader, node, field, {"tolerance", "max_time"});
  settle.enabled = true;
  if (const YAML::Node v = present(m, "tolerance"))
    settle.settings.tolerance = reader.positive(v, m.field("tolerance"));
  if (const YAML::Node v = present(m, "max_time")) {  // as the duration's bound
    settle.settings.max_time = reader.positive(v, m.field("max_time"));
    in_range(reader, v, m.field("max_time"), {0, 1e4, "s"});
  }
}

void read_initial(const yaml::Reader& reader, const YAML::Node& node, const Model& model,
                  Scenario& s) {
  MapReader m(reader, node, "initial", {"posture", "gamma", "settle"});
  if (const YAML::Node posture = present(m, "posture")) {
    MapReader p(reader, posture, m.field("posture"), {});
    for (const auto& item : posture) {
      const std::string dof = item.first.as<std::string>();
      const int d = model.dof_id(dof);
      if (d < 0 || d < model.root_nv()) {
        reader.fail(item.first, p.field(dof), "no joint DoF named " + echo(dof) + " in the model");
      }
      // A joint angle beyond a full turn is no posture (and trips the runaway bound of 4 pi).
      const double deg = in_range(reader, item.second, p.field(dof), {-360, 360, "deg"});
      s.initial_q[model.nq - model.nv + d] = deg * kDegree;
    }
  }
  if (const YAML::Node g = present(m, "gamma")) {
    s.initial_gamma = reader.non_negative(g, m.field("gamma"));
    if (s.initial_gamma > 1) reader.fail(g, m.field("gamma"), "must be in [0, 1]");
  }
  if (const YAML::Node v = present(m, "settle"))
    read_settle(reader, v, m.field("settle"), s.settle);
}

void read_outputs(const yaml::Reader& reader, const YAML::Node& node, const Model& model,
                  Scenario& s) {
  MapReader m(reader, node, "outputs", {"paths", "points"});
  if (const YAML::Node v = present(m, "paths"))
    s.write_paths = read_bool(reader, v, m.field("paths"));
  if (const YAML::Node list = present(m, "points")) {
    reader.require_sequence(list, m.field("points"));
    std::map<std::string, int> names;
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = indexed(m.field("points"), i);
      MapReader e(reader, list[i], f, {"name", "body", "point"});
      TrackedPoint point;
      const YAML::Node name = e.required("name");
      point.name = reader.name(name, e.field("name"));
      if (!names.emplace(point.name, static_cast<int>(i)).second)
        reader.fail(name, e.field("name"), "duplicate point name '" + point.name + "'");
      point.body = body_ref(reader, e.required("body"), e.field("body"), model);
      if (const YAML::Node v = present(e, "point"))
        point.point = vec3_in(reader, v, e.field("point"), kLength);
      s.points.push_back(point);
    }
  }
}

}  // namespace allmin
