// YAML model file -> ModelSpec. Checks syntax, keys, types, units and value signs; the
// relations between objects (names, tree, paths) are checked by compile_model().
#include "allmin/model_file/parse_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "allmin/math/spatial.hpp"
#include "allmin/model/muscle_parameters.hpp"
#include "allmin/model_file/yaml_reader.hpp"

namespace allmin {
namespace {

using yaml::MapReader;
using yaml::Reader;

std::string indexed(const std::string& field, size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

class ModelParser {
 public:
  explicit ModelParser(const std::string& file) : reader_(file) { spec_.file = file; }

  ModelSpec parse(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) reader_.fail(SourceLoc{}, "", "the file is empty");
    MapReader top(reader_, root, "",
                  {"format", "name", "description", "units", "gravity", "root", "limit_laws",
                   "muscle_parameters", "activation", "bodies", "joints", "muscles"});
    const YAML::Node format = top.required("format");
    const std::string version = reader_.string(format, "format");
    if (version != "allmin-model/1") {
      reader_.fail(
          format, "format",
          "unsupported format " + echo(version) + " (this version reads 'allmin-model/1')");
    }
    spec_.name = reader_.string(top.required("name"), "name");
    if (top.has("description")) reader_.string(top.optional("description"), "description");
    parse_units(top.required("units"));
    spec_.gravity = reader_.vec3(top.required("gravity"), "gravity");
    parse_root(top.required("root"));
    parse_limit_laws(top.required("limit_laws"));
    if (top.has("muscle_parameters")) {
      const YAML::Node node = top.optional("muscle_parameters");
      spec_.muscle_parameters_loc = yaml::loc_of(node);
      spec_.muscle_parameters =
          parse_parameters(node, "muscle_parameters", nonspecific_muscle_parameter_names(), true);
    }
    if (top.has("activation")) parse_activation(top.optional("activation"));
    parse_list(top.required("bodies"), "bodies",
               [&](const YAML::Node& n, const std::string& f) { parse_body(n, f); });
    parse_list(top.required("joints"), "joints",
               [&](const YAML::Node& n, const std::string& f) { parse_joint(n, f); });
    if (top.has("muscles")) {
      const YAML::Node muscles = top.optional("muscles");
      spec_.muscles_loc = yaml::loc_of(muscles);
      parse_list(muscles, "muscles",
                 [&](const YAML::Node& n, const std::string& f) { parse_muscle(n, f); });
    }
    return std::move(spec_);
  }

 private:
  template <class F>
  void parse_list(const YAML::Node& node, const std::string& field, F&& each) {
    reader_.require_sequence(node, field);
    for (size_t i = 0; i < node.size(); ++i) each(node[i], indexed(field, i));
  }

  void parse_units(const YAML::Node& node) {
    MapReader units(reader_, node, "units", {"length", "mass", "time", "force", "angle"});
    const auto expect = [&](const char* key, const std::vector<std::string>& accepted) {
      return reader_.choice(units.required(key), units.field(key), accepted);
    };
    expect("length", {"m"});
    expect("mass", {"kg"});
    expect("time", {"s"});
    expect("force", {"N"});
    const std::string angle = expect("angle", {"deg", "rad"});
    angle_to_rad_ = angle == "deg" ? std::numbers::pi / 180.0 : 1.0;
  }

  double angle(const YAML::Node& node, const std::string& field) const {
    return reader_.number(node, field) * angle_to_rad_;
  }

  Mat3 rotation(const YAML::Node& node, const std::string& field) const {
    return rotation_from_rpy(reader_.vec3(node, field) * angle_to_rad_);
  }

  template <class T>
  Field<T> field_of(const T& value, const YAML::Node& node, const std::string& path) const {
    return Field<T>{value, yaml::loc_of(node), path};
  }

  Field<std::string> name_field(MapReader& map, const char* key) {
    const YAML::Node node = map.required(key);
    return field_of(reader_.name(node, map.field(key)), node, map.field(key));
  }

  Field<double> positive_field(MapReader& map, const char* key) {
    const YAML::Node node = map.required(key);
    return field_of(reader_.positive(node, map.field(key)), node, map.field(key));
  }

  Field<double> non_negative_field(MapReader& map, const char* key) {
    const YAML::Node node = map.required(key);
    return field_of(reader_.non_negative(node, map.field(key)), node, map.field(key));
  }

  Field<Vec3> vec3_field(MapReader& map, const char* key) {
    const YAML::Node node = map.required(key);
    return field_of(reader_.vec3(node, map.field(key)), node, map.field(key));
  }

  // Lengths and body-frame coordinates (a body's size, a point on it, a joint centre, a
  // deflection ellipse) are a human's: beyond kMaxBodyLength a value is a unit slip (mm read
  // as m) or garbage that would make a run diverge far from its cause, so it is refused here.
  // 10 m is over three times the tallest human's height, so no real model comes near it.
  static constexpr double kMaxBodyLength = 10.0;
  // The root's world position at t = 0: a test track's scale, 1 km (positions there still
  // resolve 1e-13 m in double precision).
  static constexpr double kMaxRootPosition = 1000.0;

  void check_length(const YAML::Node& node, const std::string& field, double value,
                    double bound = kMaxBodyLength) const {
    if (std::abs(value) > bound) {
      std::ostringstream message;
      message << value << " m is out of range (at most " << bound << " m: "
              << (bound == kMaxBodyLength ? "a human's lengths and body-frame coordinates"
                                          : "the root's distance from the world origin")
              << ")";
      reader_.fail(node, field, message.str());
    }
  }

  // Each coordinate of a list of n at `node`, checked by check_length.
  template <class V>
  void check_coordinates(const YAML::Node& node, const std::string& field, const V& v,
                         double bound = kMaxBodyLength) const {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) {
      check_length(node[i], indexed(field, static_cast<size_t>(i)), v[i], bound);
    }
  }

  Field<double> length_field(MapReader& map, const char* key, bool positive) {
    const YAML::Node node = map.required(key);
    Field<double> f = positive ? positive_field(map, key) : non_negative_field(map, key);
    check_length(node, map.field(key), f.value);
    return f;
  }

  Field<Vec3> point_field(MapReader& map, const char* key) {
    Field<Vec3> f = vec3_field(map, key);
    check_coordinates(map.required(key), map.field(key), f.value);
    return f;
  }

  void parse_root(const YAML::Node& node) {
    MapReader root(reader_, node, "root", {"body", "mode", "position", "rpy", "dof_names"});
    spec_.root_body = name_field(root, "body");
    const std::string mode =
        reader_.choice(root.required("mode"), "root.mode", {"fixed", "prescribed", "free"});
    spec_.root_mode = mode == "fixed"        ? RootMode::fixed
                      : mode == "prescribed" ? RootMode::prescribed
                                             : RootMode::free;
    spec_.root_position = reader_.vec3(root.required("position"), "root.position");
    check_coordinates(root.required("position"), "root.position", spec_.root_position,
                      kMaxRootPosition);
    if (root.has("rpy")) spec_.root_rotation = rotation(root.optional("rpy"), "root.rpy");
    if (root.has("dof_names")) {
      const YAML::Node names = root.optional("dof_names");
      if (spec_.root_mode != RootMode::free) {
        reader_.fail(names, "root.dof_names", "only a root with `mode: free` has DoFs");
      }
      if (!names.IsSequence() || names.size() != 6) {
        reader_.fail(names, "root.dof_names",
                     "expected a list of six names (tx, ty, tz, rx, ry, rz)");
      }
      for (size_t i = 0; i < 6; ++i) {
        const std::string f = indexed("root.dof_names", i);
        spec_.root_dof_names.push_back(field_of(reader_.name(names[i], f), names[i], f));
      }
    }
  }

  void parse_limit_laws(const YAML::Node& node) {
    MapReader laws(reader_, node, "limit_laws", {});  // any law name
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = reader_.name(it->first, "limit_laws");
      const YAML::Node law_node = laws.required(name);
      MapReader law(reader_, law_node, laws.field(name), {"k", "d", "thresholds", "source"});
      LimitLawSpec spec;
      spec.name = name;
      spec.loc = yaml::loc_of(it->first);
      spec.k = non_negative_field(law, "k");
      spec.d = non_negative_field(law, "d");
      const std::string thresholds =
          reader_.choice(law.required("thresholds"), law.field("thresholds"), {"range", "zero"});
      spec.thresholds = thresholds == "range" ? LimitThresholds::range : LimitThresholds::zero;
      if (law.has("source")) reader_.string(law.optional("source"), law.field("source"));
      spec_.limit_laws.push_back(std::move(spec));
    }
  }

  // A map of named parameters; `all_required` demands every name, otherwise any subset.
  ParameterFields parse_parameters(const YAML::Node& node, const std::string& field,
                                   const std::vector<std::string>& names, bool all_required) {
    std::vector<std::string> allowed = names;
    allowed.push_back("source");
    MapReader map(reader_, node, field, allowed);
    ParameterFields params;
    for (const auto& name : names) {
      if (!all_required && !map.has(name)) continue;
      const YAML::Node value = map.required(name);
      const std::string f = map.field(name);
      const bool may_be_zero = muscle_parameter(name).range == MuscleParameterRange::non_negative;
      params[name] = field_of(
          may_be_zero ? reader_.non_negative(value, f) : reader_.positive(value, f), value, f);
    }
    if (map.has("source")) reader_.string(map.optional("source"), map.field("source"));
    return params;
  }

  void parse_activation(const YAML::Node& node) {
    spec_.activation_loc = yaml::loc_of(node);
    MapReader map(reader_, node, "activation",
                  {"rho_model", "M_H", "a0", "nu", "gamma_c", "rho0", "k", "source"});
    ActivationParameters a;
    const std::string rho = reader_.choice(map.required("rho_model"), "activation.rho_model",
                                           {"rockenfeller_guenther_2018", "hatze_1977"});
    a.rho_model = rho == "hatze_1977" ? RhoModel::hatze_1977 : RhoModel::rockenfeller_guenther_2018;
    a.M_H = reader_.positive(map.required("M_H"), "activation.M_H");
    a.a0 = reader_.positive(map.required("a0"), "activation.a0");
    if (a.a0 >= 1) reader_.fail(map.required("a0"), "activation.a0", "must be below 1");
    a.nu = reader_.positive(map.required("nu"), "activation.nu");
    a.gamma_c = reader_.positive(map.required("gamma_c"), "activation.gamma_c");
    a.rho0 = reader_.positive(map.required("rho0"), "activation.rho0");
    a.k = reader_.positive(map.required("k"), "activation.k");
    if (a.rho_model == RhoModel::hatze_1977 && a.k <= 1) {
      reader_.fail(map.required("k"), "activation.k",
                   "Hatze's k must exceed 1 (rho has a pole at l_CE/l_CEopt = k)");
    }
    if (map.has("source")) reader_.string(map.optional("source"), "activation.source");
    spec_.activation = a;
  }

  void parse_body(const YAML::Node& node, const std::string& field) {
    MapReader map(reader_, node, field,
                  {"name", "mass", "geometry", "long_axis", "d1", "d2", "com", "distal", "inertia",
                   "color", "source"});
    BodySpec body;
    body.loc = map.loc();
    body.path = field;
    body.name = name_field(map, "name");
    body.mass = positive_field(map, "mass");
    {
      const YAML::Node geometry_node = map.required("geometry");
      MapReader geometry(reader_, geometry_node, map.field("geometry"),
                         {"type", "r_x", "r_y", "h_z", "rpy"});
      reader_.choice(geometry.required("type"), geometry.field("type"), {"elliptic_cylinder"});
      body.r_x = length_field(geometry, "r_x", true);
      body.r_y = length_field(geometry, "r_y", true);
      body.h_z = length_field(geometry, "h_z", true);
      if (geometry.has("rpy")) {
        const YAML::Node rpy = geometry.optional("rpy");
        body.geometry_rotation =
            field_of(rotation(rpy, geometry.field("rpy")), rpy, geometry.field("rpy"));
      }
    }
    if (map.has("long_axis")) body.long_axis = vec3_field(map, "long_axis");
    if (map.has("d1") || map.has("d2")) {
      body.d1 = length_field(map, "d1", false);
      body.d2 = length_field(map, "d2", false);
      if (map.has("com")) {
        reader_.fail(map.required("com"), map.field("com"),
                     "give either `com` or `d1` and `d2`, not both");
      }
    } else if (map.has("com")) {
      body.com = point_field(map, "com");
    } else {
      reader_.fail(map.loc(), map.field("com"),
                   "missing centre of mass: give `d1` and `d2` (along `long_axis`) or `com`");
    }
    if (map.has("distal")) body.distal = point_field(map, "distal");
    if (map.has("inertia")) {
      const YAML::Node inertia_node = map.required("inertia");
      MapReader inertia(reader_, inertia_node, map.field("inertia"),
                        {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
      const auto get = [&](const char* key) {
        return reader_.number(inertia.required(key), inertia.field(key));
      };
      const double ixx = get("Ixx"), iyy = get("Iyy"), izz = get("Izz");
      const double ixy = get("Ixy"), ixz = get("Ixz"), iyz = get("Iyz");
      Mat3 I;
      I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
      body.inertia = field_of(I, inertia_node, map.field("inertia"));
    }
    if (map.has("color")) {
      const YAML::Node color = map.optional("color");
      body.color = reader_.vec3(color, map.field("color"));
      if (body.color.minCoeff() < 0 || body.color.maxCoeff() > 1) {
        reader_.fail(color, map.field("color"), "components must lie in 0...1");
      }
    }
    if (map.has("source")) reader_.string(map.optional("source"), map.field("source"));
    spec_.bodies.push_back(std::move(body));
  }

  void parse_joint(const YAML::Node& node, const std::string& field) {
    MapReader map(reader_, node, field,
                  {"name", "type", "parent", "child", "location", "rpy", "dofs", "source"});
    JointSpec joint;
    joint.loc = map.loc();
    joint.path = field;
    joint.name = name_field(map, "name");
    const YAML::Node type_node = map.required("type");
    const std::string type =
        reader_.choice(type_node, map.field("type"), {"revolute", "universal", "fixed"});
    joint.type = field_of(type == "revolute"    ? JointType::revolute
                          : type == "universal" ? JointType::universal
                                                : JointType::fixed,
                          type_node, map.field("type"));
    joint.parent = name_field(map, "parent");
    joint.child = name_field(map, "child");
    if (map.has("location")) joint.location = point_field(map, "location");
    if (map.has("rpy")) joint.rotation = rotation(map.optional("rpy"), map.field("rpy"));
    if (map.has("dofs")) {
      const YAML::Node dofs = map.optional("dofs");
      joint.dofs_loc = yaml::loc_of(dofs);
      parse_list(dofs, map.field("dofs"), [&](const YAML::Node& n, const std::string& f) {
        joint.dofs.push_back(parse_dof(n, f));
      });
    } else {
      joint.dofs_loc = map.loc();
    }
    if (map.has("source")) reader_.string(map.optional("source"), map.field("source"));
    spec_.joints.push_back(std::move(joint));
  }

  DofSpec parse_dof(const YAML::Node& node, const std::string& field) {
    MapReader map(reader_, node, field, {"name", "axis", "range", "limit"});
    DofSpec dof;
    dof.loc = map.loc();
    dof.path = field;
    dof.name = name_field(map, "name");
    dof.axis = vec3_field(map, "axis");
    const YAML::Node range = map.required("range");
    if (!range.IsSequence() || range.size() != 2) {
      reader_.fail(range, map.field("range"), "expected [lower, upper]");
    }
    dof.lower =
        field_of(angle(range[0], indexed(map.field("range"), 0)), range, map.field("range"));
    dof.upper =
        field_of(angle(range[1], indexed(map.field("range"), 1)), range, map.field("range"));
    if (map.has("limit")) {
      dof.limit_law = name_field(map, "limit");
    } else {
      dof.limit_law = Field<std::string>{"range_of_motion", map.loc(), map.field("limit")};
    }
    return dof;
  }

  PathPointSpec parse_point(const YAML::Node& node, const std::string& field, bool allow_ellipse) {
    MapReader map(reader_, node, field,
                  allow_ellipse ? std::vector<std::string>{"body", "point", "ellipse"}
                                : std::vector<std::string>{"body", "point"});
    PathPointSpec point;
    point.body = name_field(map, "body");
    if (allow_ellipse && map.has("ellipse")) {
      if (map.has("point")) {
        reader_.fail(map.required("point"), map.field("point"),
                     "give either `point` or `ellipse`, not both");
      }
      MapReader ellipse(reader_, map.required("ellipse"), map.field("ellipse"),
                        {"center", "rpy", "half_axes"});
      point.center = point_field(ellipse, "center");
      if (ellipse.has("rpy")) {
        point.rotation = rotation(ellipse.optional("rpy"), ellipse.field("rpy"));
      }
      const YAML::Node axes = ellipse.required("half_axes");
      const Vec2 half_axes = reader_.vec2(axes, ellipse.field("half_axes"));
      if (half_axes.minCoeff() < 0) {
        reader_.fail(axes, ellipse.field("half_axes"), "half-axes must not be negative");
      }
      check_coordinates(axes, ellipse.field("half_axes"), half_axes);
      point.half_axes = field_of(half_axes, axes, ellipse.field("half_axes"));
    } else {
      point.center = point_field(map, "point");
    }
    return point;
  }

  void parse_muscle(const YAML::Node& node, const std::string& field) {
    std::vector<std::string> keys = {"name", "type", "spans"};
    for (const std::string& name : specific_muscle_parameter_names()) keys.push_back(name);
    keys.insert(keys.end(), {"overrides", "path", "source"});
    MapReader map(reader_, node, field, keys);
    MuscleSpec muscle;
    muscle.loc = map.loc();
    muscle.name = name_field(map, "name");
    if (map.has("type")) muscle.type = reader_.name(map.optional("type"), map.field("type"));
    {
      const YAML::Node spans = map.required("spans");
      muscle.spans_loc = yaml::loc_of(spans);
      reader_.require_sequence(spans, map.field("spans"));
      if (spans.size() == 0) reader_.fail(spans, map.field("spans"), "must name at least one DoF");
      for (size_t i = 0; i < spans.size(); ++i) {
        const std::string f = indexed(map.field("spans"), i);
        muscle.spans.push_back(field_of(reader_.name(spans[i], f), spans[i], f));
      }
    }
    for (const auto& name : specific_muscle_parameter_names()) {
      const YAML::Node value = map.required(name);
      muscle.specific[name] =
          field_of(reader_.positive(value, map.field(name)), value, map.field(name));
    }
    if (map.has("overrides")) {
      muscle.overrides = parse_parameters(map.optional("overrides"), map.field("overrides"),
                                          nonspecific_muscle_parameter_names(), false);
    }
    {
      const YAML::Node path_node = map.required("path");
      muscle.path_loc = yaml::loc_of(path_node);
      muscle.path_field = map.field("path");
      if (!path_node.IsMap() || path_node.size() == 0) {
        reader_.fail(path_node, muscle.path_field,
                     "empty path: give `origin`, `deflections` (may be []) and `insertion`");
      }
      MapReader path(reader_, path_node, muscle.path_field, {"origin", "deflections", "insertion"});
      muscle.path.push_back(parse_point(path.required("origin"), path.field("origin"), false));
      if (path.has("deflections")) {
        parse_list(path.optional("deflections"), path.field("deflections"),
                   [&](const YAML::Node& n, const std::string& f) {
                     muscle.path.push_back(parse_point(n, f, true));
                   });
      }
      muscle.path.push_back(
          parse_point(path.required("insertion"), path.field("insertion"), false));
    }
    if (map.has("source")) reader_.string(map.optional("source"), map.field("source"));
    spec_.muscles.push_back(std::move(muscle));
  }

  Reader reader_;
  ModelSpec spec_;
  double angle_to_rad_ = 1.0;
};

}  // namespace

namespace {

std::vector<std::string> muscle_parameter_names(MuscleParameterGroup group) {
  std::vector<std::string> names;
  for (const MuscleParameterInfo& p : kMuscleParameters) {
    if (p.group == group) names.emplace_back(p.name);
  }
  return names;
}

}  // namespace

const std::vector<std::string>& nonspecific_muscle_parameter_names() {
  static const std::vector<std::string> names =
      muscle_parameter_names(MuscleParameterGroup::nonspecific);
  return names;
}

const std::vector<std::string>& specific_muscle_parameter_names() {
  static const std::vector<std::string> names =
      muscle_parameter_names(MuscleParameterGroup::specific);
  return names;
}

ModelSpec parse_model_yaml(const std::string& file) {
  const YAML::Node root = yaml::load_file(file);
  try {
    return ModelParser(file).parse(root);
  } catch (const YAML::Exception& e) {
    // yaml-cpp signals some malformed structures (e.g. aliases to missing anchors) while reading.
    SourceLoc loc;
    if (!e.mark.is_null()) loc = {e.mark.line + 1, e.mark.column + 1};
    throw ModelError(file, loc, "", "malformed YAML: " + e.msg);
  }
}

}  // namespace allmin
