#include "scenario/scenario.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/parse_model.hpp"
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

// A list of n values read by `one` (reader.vec3, reader.number, ...), one per knot time.
template <class T, class ReadOne>
std::vector<T> list_of(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
                       size_t n, ReadOne one) {
  reader.require_sequence(node, field);
  if (node.size() != n) {
    reader.fail(node, field, "needs " + std::to_string(n) + " entries (one per time)");
  }
  std::vector<T> out;
  for (size_t i = 0; i < n; ++i) out.push_back((reader.*one)(node[i], indexed(field, i)));
  return out;
}

std::vector<Vec3> vec3_list(const yaml::Reader& reader, const YAML::Node& node,
                            const std::string& field, size_t n) {
  return list_of<Vec3>(reader, node, field, n, &yaml::Reader::vec3);
}

std::vector<double> number_list(const yaml::Reader& reader, const YAML::Node& node,
                                const std::string& field, size_t n) {
  return list_of<double>(reader, node, field, n, &yaml::Reader::number);
}

// true or false.
bool read_bool(const yaml::Reader& reader, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar() || (node.Scalar() != "true" && node.Scalar() != "false")) {
    reader.fail(node, field, "expected true or false");
  }
  return node.Scalar() == "true";
}

// Strictly increasing knot times.
std::vector<double> knot_times(const yaml::Reader& reader, const YAML::Node& node,
                               const std::string& field) {
  reader.require_sequence(node, field);
  if (node.size() == 0) reader.fail(node, field, "needs at least one time");
  std::vector<double> t;
  for (size_t i = 0; i < node.size(); ++i) {
    t.push_back(reader.number(node[i], indexed(field, i)));
    if (i > 0 && !(t[i] > t[i - 1])) reader.fail(node[i], indexed(field, i), "times must increase");
  }
  return t;
}

// root: {mode, position, rpy, motion} overrides the model file's root.
void read_root(const yaml::Reader& reader, const YAML::Node& node, ModelSpec& spec, Scenario& s) {
  MapReader m(reader, node, "root", {"mode", "position", "rpy", "motion"});
  if (const YAML::Node mode = present(m, "mode")) {
    const std::string name = reader.choice(mode, m.field("mode"), {"fixed", "prescribed", "free"});
    spec.root_mode = name == "fixed"        ? RootMode::fixed
                     : name == "prescribed" ? RootMode::prescribed
                                            : RootMode::free;
  }
  if (const YAML::Node v = present(m, "position")) {
    spec.root_position = reader.vec3(v, m.field("position"));
  }
  if (const YAML::Node v = present(m, "rpy")) {
    spec.root_rotation = rotation_from_rpy(reader.vec3(v, m.field("rpy")) * kDegree);
  }
  const YAML::Node motion = present(m, "motion");
  if (!motion) return;
  if (spec.root_mode != RootMode::prescribed) {
    reader.fail(motion, m.field("motion"), "a root motion needs mode: prescribed");
  }
  MapReader v(
      reader, motion, m.field("motion"),
      {"times", "acceleration", "angular_acceleration", "axis", "velocity", "angular_velocity"});
  VehicleMotion::Profile& p = s.vehicle_motion;
  p.times = knot_times(reader, v.required("times"), v.field("times"));
  const size_t n = p.times.size();
  p.linear_acceleration = vec3_list(reader, v.required("acceleration"), v.field("acceleration"), n);
  p.angular_acceleration.assign(n, 0.0);
  if (const YAML::Node a = present(v, "angular_acceleration")) {
    p.angular_acceleration = number_list(reader, a, v.field("angular_acceleration"), n);
  }
  if (const YAML::Node a = present(v, "axis")) {
    p.axis = reader.vec3(a, v.field("axis"));
    if (!(p.axis.norm() > 0)) reader.fail(a, v.field("axis"), "must be nonzero");
  }
  if (const YAML::Node a = present(v, "velocity"))
    p.initial_velocity = reader.vec3(a, v.field("velocity"));
  if (const YAML::Node a = present(v, "angular_velocity")) {
    p.initial_angular_velocity = reader.number(a, v.field("angular_velocity"));
  }
  s.root_motion = true;
}

// A stimulation in [0, 1].
double stimulation_in_range(const yaml::Reader& reader, const YAML::Node& node,
                            const std::string& field) {
  const double u = reader.non_negative(node, field);
  if (u > 1) reader.fail(node, field, "stimulation must be in [0, 1]");
  return u;
}

// {pulse: {start, duration, value, base, rise}} or {ramp: {start, end, from, to}}, as a
// piecewise-linear profile. A pulse rises and falls linearly over `rise` (default 5 ms):
// a true step would be a discontinuity that every integrator has to find by failing steps.
PiecewiseLinear<double> stimulation_shape(const yaml::Reader& reader, const YAML::Node& node,
                                          const std::string& field) {
  MapReader outer(reader, node, field, {"pulse", "ramp"});
  if (outer.has("pulse") && outer.has("ramp")) reader.fail(node, field, "either pulse or ramp");
  if (outer.has("pulse")) {
    const YAML::Node pulse = outer.required("pulse");
    MapReader p(reader, pulse, outer.field("pulse"),
                {"start", "duration", "value", "base", "rise"});
    const double start = reader.non_negative(p.required("start"), p.field("start"));
    const double duration = reader.positive(p.required("duration"), p.field("duration"));
    const double value = stimulation_in_range(reader, p.required("value"), p.field("value"));
    double base = 0, rise = 0.005;
    if (const YAML::Node b = present(p, "base"))
      base = stimulation_in_range(reader, b, p.field("base"));
    if (const YAML::Node r = present(p, "rise")) rise = reader.positive(r, p.field("rise"));
    if (!(rise < duration)) {
      reader.fail(pulse, p.field("rise"), "must be shorter than the pulse's duration");
    }
    return PiecewiseLinear<double>({start, start + rise, start + duration, start + duration + rise},
                                   {base, value, value, base});
  }
  const YAML::Node ramp = outer.required("ramp");
  MapReader r(reader, ramp, outer.field("ramp"), {"start", "end", "from", "to"});
  const YAML::Node start_node = r.required("start"), end_node = r.required("end");
  const double start = reader.non_negative(start_node, r.field("start"));
  const double end = reader.number(end_node, r.field("end"));
  if (!(end > start)) reader.fail(end_node, r.field("end"), "must be after start");
  const double from = stimulation_in_range(reader, r.required("from"), r.field("from"));
  const double to = stimulation_in_range(reader, r.required("to"), r.field("to"));
  return PiecewiseLinear<double>({start, end}, {from, to});
}

// The fields of one CSV line (no quoting: numbers and names only).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const size_t a = field.find_first_not_of(" \t\r"), b = field.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// stimulation.file: a CSV with a header `time,<muscle>,...` and one row per knot; each column
// becomes that muscle's piecewise-linear u(t). Errors name the CSV file, line and column.
void read_stimulation_csv(const yaml::Reader& reader, const YAML::Node& node,
                          const std::string& field, const Model& model,
                          std::vector<PiecewiseLinear<double>>& stimulation) {
  const std::string name = reader.string(node, field);
  const fs::path path =
      fs::path(name).is_absolute() ? fs::path(name) : fs::path(reader.file()).parent_path() / name;
  std::ifstream in(path);
  if (!in) reader.fail(node, field, "cannot read '" + path.string() + "'");
  const std::string csv = path.string();
  const auto fail = [&](int line, int column, const std::string& what, const std::string& message) {
    throw ModelError(csv, SourceLoc{line, column}, what, message);
  };
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    header = csv_fields(line);
  }
  if (header.empty()) fail(line_no, 0, "", "empty file: expected a header time,<muscle>,...");
  if (header[0] != "time") fail(line_no, 1, "time", "the first column must be 'time'");
  std::vector<int> muscles;
  for (size_t c = 1; c < header.size(); ++c) {
    const int id = model.muscle_id(header[c]);
    if (id < 0) {
      fail(line_no, static_cast<int>(c + 1), header[c], "no muscle named '" + header[c] + "'");
    }
    muscles.push_back(id);
  }
  std::vector<double> times;
  std::vector<std::vector<double>> values(muscles.size());
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> row = csv_fields(line);
    if (row.size() != header.size()) {
      fail(line_no, 0, "",
           "expected " + std::to_string(header.size()) + " fields, found " +
               std::to_string(row.size()));
    }
    for (size_t c = 0; c < row.size(); ++c) {
      char* end = nullptr;
      const double x = std::strtod(row[c].c_str(), &end);
      if (row[c].empty() || *end != '\0' || !std::isfinite(x)) {
        fail(line_no, static_cast<int>(c + 1), header[c], "not a number: '" + row[c] + "'");
      }
      if (c == 0) {
        if (!times.empty() && !(x > times.back())) {
          fail(line_no, 1, "time", "times must increase");
        }
        times.push_back(x);
      } else {
        if (x < 0 || x > 1)
          fail(line_no, static_cast<int>(c + 1), header[c], "stimulation must be in [0, 1]");
        values[c - 1].push_back(x);
      }
    }
  }
  if (times.empty()) fail(line_no, 0, "", "no data rows after the header");
  for (size_t c = 0; c < muscles.size(); ++c) {
    stimulation[muscles[c]] = PiecewiseLinear<double>(times, values[c]);
  }
}

// A body's name -> id, or an error naming the field.
int body_ref(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
             const Model& model) {
  const std::string name = reader.string(node, field);
  const int id = model.body_id(name);
  if (id < 0) reader.fail(node, field, "no body named '" + name + "'");
  return id;
}

// A constant 3-vector or {times, values} (piecewise linear).
PiecewiseLinear<Vec3> vec3_profile(const yaml::Reader& reader, const YAML::Node& node,
                                   const std::string& field) {
  if (!node.IsMap()) return PiecewiseLinear<Vec3>({0.0}, {reader.vec3(node, field)});
  MapReader p(reader, node, field, {"times", "values"});
  const std::vector<double> times = knot_times(reader, p.required("times"), p.field("times"));
  return PiecewiseLinear<Vec3>(
      times, vec3_list(reader, p.required("values"), p.field("values"), times.size()));
}

void read_loads(const yaml::Reader& reader, const YAML::Node& list, const Model& model,
                Scenario& s) {
  reader.require_sequence(list, "loads");
  std::map<std::string, int> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = indexed("loads", i);
    MapReader e(reader, list[i], f, {"name", "body", "point", "frame", "force", "torque"});
    PrescribedLoad load;
    const YAML::Node name = e.required("name");
    load.name = reader.name(name, e.field("name"));
    if (!names.emplace(load.name, static_cast<int>(i)).second)
      reader.fail(name, e.field("name"), "duplicate load name '" + load.name + "'");
    load.body = body_ref(reader, e.required("body"), e.field("body"), model);
    if (const YAML::Node v = present(e, "point")) load.point = reader.vec3(v, e.field("point"));
    if (const YAML::Node v = present(e, "frame")) {
      load.frame = reader.choice(v, e.field("frame"), {"world", "body"}) == "body" ? Frame::body
                                                                                   : Frame::world;
    }
    if (!e.has("force") && !e.has("torque")) reader.fail(e.loc(), f, "needs a force or a torque");
    if (const YAML::Node v = present(e, "force"))
      load.force = vec3_profile(reader, v, e.field("force"));
    if (const YAML::Node v = present(e, "torque"))
      load.torque = vec3_profile(reader, v, e.field("torque"));
    s.loads.push_back(std::move(load));
  }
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
      if (const YAML::Node v = present(e, "point")) point.point = reader.vec3(v, e.field("point"));
      s.points.push_back(point);
    }
  }
}
}  // namespace

LoadedScenario load_scenario(const std::string& file) {
  const yaml::Reader reader(file);
  const YAML::Node root = yaml::load_file(file);
  if (!root.IsMap()) reader.fail(root, "(top level)", "a scenario file is a YAML mapping");
  MapReader top(
      reader, root, "",
      {"format", "description", "model", "root", "duration", "output_rate", "integrator", "forces",
       "initial", "stimulation", "contacts", "loads", "outputs", "controllers"});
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
  ModelSpec spec = parse_model_yaml(s.model_file);
  const YAML::Node root_node = present(top, "root");
  if (root_node) read_root(reader, root_node, spec, s);
  Model model = compile_model(spec);

  s.duration = reader.positive(top.required("duration"), "duration");
  if (const YAML::Node n = present(top, "output_rate")) {
    s.output_rate = reader.positive(n, "output_rate");
  }
  if (const YAML::Node n = present(top, "integrator")) {
    MapReader m(reader, n, "integrator",
                {"kind", "rtol", "atol", "step", "max_step", "max_steps", "max_order",
                 "jacobian_interval"});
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
    if (m.has("max_steps")) s.integrator.max_steps = whole("max_steps", 1, 1e9);
    if (m.has("max_order")) {
      if (s.integrator.kind != IntegratorKind::cvode_bdf)
        reader.fail(m.optional("max_order"), m.field("max_order"), "only for kind cvode_bdf");
      s.integrator.max_order = static_cast<int>(whole("max_order", 1, 5));
    }
    if (m.has("jacobian_interval")) {
      if (s.integrator.kind != IntegratorKind::cvode_bdf) {
        reader.fail(m.optional("jacobian_interval"), m.field("jacobian_interval"),
                    "only for kind cvode_bdf");
      }
      s.integrator.jacobian_interval = static_cast<int>(whole("jacobian_interval", 1, 1e6));
    }
  }
  if (const YAML::Node n = present(top, "forces")) {
    MapReader m(reader, n, "forces", {"muscles", "joint_limits"});
    if (const YAML::Node v = present(m, "muscles"))
      s.muscles = read_bool(reader, v, m.field("muscles"));
    if (const YAML::Node v = present(m, "joint_limits"))
      s.joint_limits = read_bool(reader, v, m.field("joint_limits"));
  }

  // Initial state.
  s.initial_q = Eigen::VectorXd::Zero(model.nq);
  if (model.root_nv() > 0) {  // a free root starts at the model's (or the scenario's) root pose
    const Eigen::Quaterniond orientation(model.root_rotation);
    s.initial_q.head<3>() = model.root_position;
    s.initial_q.segment<4>(3) << orientation.w(), orientation.x(), orientation.y(), orientation.z();
  }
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
  const auto profile = [&](const YAML::Node& node, const std::string& field) {
    if (!node.IsMap()) {
      return PiecewiseLinear<double>({0.0}, {stimulation_in_range(reader, node, field)});
    }
    if (node["pulse"] || node["ramp"]) return stimulation_shape(reader, node, field);
    MapReader p(reader, node, field, {"times", "values"});
    const std::vector<double> t = knot_times(reader, p.required("times"), p.field("times"));
    const YAML::Node values = p.required("values");
    reader.require_sequence(values, p.field("values"));
    if (values.size() != t.size()) {
      reader.fail(values, p.field("values"), "needs as many entries as times (at least one)");
    }
    std::vector<double> u;
    for (size_t i = 0; i < t.size(); ++i) {
      u.push_back(stimulation_in_range(reader, values[i], indexed(p.field("values"), i)));
    }
    return PiecewiseLinear<double>(t, u);
  };
  s.stimulation.assign(model.nmuscle(), PiecewiseLinear<double>({0.0}, {0.0}));
  if (const YAML::Node n = present(top, "stimulation")) {
    MapReader m(reader, n, "stimulation", {});
    if (const YAML::Node d = present(m, "default")) {
      s.stimulation.assign(model.nmuscle(), profile(d, m.field("default")));
    }
    if (const YAML::Node f = present(m, "file")) {
      read_stimulation_csv(reader, f, m.field("file"), model, s.stimulation);
    }
    for (const auto& item : n) {
      const std::string name = item.first.as<std::string>();
      if (name == "default" || name == "file") continue;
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
        MapReader e(reader, list[i], f, {"name", "point", "normal", "frame"});
        ContactPlane plane;
        const YAML::Node name = e.required("name");
        plane.name = reader.name(name, e.field("name"));
        plane.point = reader.vec3(e.required("point"), e.field("point"));
        const YAML::Node normal = e.required("normal");
        plane.normal = reader.vec3(normal, e.field("normal"));
        if (!(plane.normal.norm() > 0)) reader.fail(normal, e.field("normal"), "must be nonzero");
        if (const YAML::Node frame = present(e, "frame")) {
          if (reader.choice(frame, e.field("frame"), {"world", "vehicle"}) == "vehicle") {
            if (model.root_mode != RootMode::prescribed) {
              reader.fail(frame, e.field("frame"),
                          "'vehicle' needs a prescribed root (root: {mode: prescribed})");
            }
            plane.frame = PlaneFrame::vehicle;
          }
        }
        if (!planes.emplace(plane.name, static_cast<int>(i)).second)
          reader.fail(name, e.field("name"), "duplicate plane name '" + plane.name + "'");
        s.contacts.planes.push_back(plane);
      }
    }
    if (const YAML::Node list = present(m, "spheres")) {
      reader.require_sequence(list, m.field("spheres"));
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string f = m.field("spheres") + "[" + std::to_string(i) + "]";
        MapReader e(reader, list[i], f, {"name", "body", "center", "radius", "radii", "rpy"});
        ContactSphere sphere;
        const YAML::Node name = e.required("name");
        sphere.name = reader.name(name, e.field("name"));
        sphere.body = body_ref(reader, e.required("body"), e.field("body"), model);
        sphere.center = reader.vec3(e.required("center"), e.field("center"));
        if (e.has("radii")) {  // an ellipsoid
          if (e.has("radius")) reader.fail(e.loc(), f, "give either radius (a sphere) or radii");
          const YAML::Node radii = e.required("radii");
          sphere.radii = reader.vec3(radii, e.field("radii"));
          if (!(sphere.radii.minCoeff() > 0))
            reader.fail(radii, e.field("radii"), "must all be positive");
          if (const YAML::Node rpy = present(e, "rpy")) {
            sphere.rotation = rotation_from_rpy(reader.vec3(rpy, e.field("rpy")) * kDegree);
          }
        } else {
          if (e.has("rpy")) reader.fail(e.loc(), e.field("rpy"), "only for an ellipsoid (radii)");
          sphere.radius = reader.positive(e.required("radius"), e.field("radius"));
        }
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
  if (const YAML::Node n = present(top, "loads")) read_loads(reader, n, model, s);
  if (const YAML::Node n = present(top, "outputs")) read_outputs(reader, n, model, s);
  if (const YAML::Node n = present(top, "controllers")) {
    s.controllers = read_controllers(reader, n, "controllers", model, s.integrator);
  }
  return {std::move(model), std::move(s)};
}

}  // namespace allmin
