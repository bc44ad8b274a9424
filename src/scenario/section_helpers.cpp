#include "scenario/section_helpers.hpp"

#include <sstream>

#include "allmin/model_file/edit_distance.hpp"

namespace allmin::scenario_yaml {

using yaml::MapReader;

// An ostringstream: GCC 12 warns falsely on some string operator+ chains.
std::string indexed(const std::string& field, size_t i) {
  std::ostringstream out;
  out << field << "[" << i << "]";
  return out.str();
}

YAML::Node present(MapReader& map, std::string_view key) {
  return map.has(key) ? map.optional(key) : YAML::Node(YAML::NodeType::Undefined);
}

namespace {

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

}  // namespace

std::vector<Vec3> vec3_list(const yaml::Reader& reader, const YAML::Node& node,
                            const std::string& field, size_t n) {
  return list_of<Vec3>(reader, node, field, n, &yaml::Reader::vec3);
}

std::vector<double> number_list(const yaml::Reader& reader, const YAML::Node& node,
                                const std::string& field, size_t n) {
  return list_of<double>(reader, node, field, n, &yaml::Reader::number);
}

bool read_bool(const yaml::Reader& reader, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar() || (node.Scalar() != "true" && node.Scalar() != "false")) {
    reader.fail(node, field, "expected true or false");
  }
  return node.Scalar() == "true";
}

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

int body_ref(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
             const Model& model) {
  const std::string name = reader.string(node, field);
  const int id = model.body_id(name);
  if (id < 0) {
    reader.fail(node, field, "no body named " + echo(name) + did_you_mean(name, model.body_names));
  }
  return id;
}

double in_range(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
                const Range& range) {
  const double value = reader.number(node, field);
  if (!(value >= range.low && value <= range.high)) {
    std::ostringstream rule;
    // A symmetric range bounds the size alone (the sign rules are the value's own).
    if (range.low == -range.high)
      rule << "must be at most " << range.high << (*range.unit ? " " : "") << range.unit
           << " in size";
    else
      rule << "must be in [" << range.low << ", " << range.high << "]" << (*range.unit ? " " : "")
           << range.unit;
    rule << ", got " << node.Scalar() << " (docs/scenario-format.md, Ranges)";
    reader.fail(node, field, rule.str());
  }
  return value;
}

Vec3 vec3_in(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
             const Range& range) {
  const Vec3 v = reader.vec3(node, field);
  for (int i = 0; i < 3; ++i)
    if (!(v[i] >= range.low && v[i] <= range.high))
      in_range(reader, node[i], indexed(field, i), range);
  return v;
}

PiecewiseLinear<Vec3> vec3_profile(const yaml::Reader& reader, const YAML::Node& node,
                                   const std::string& field, const Range& range) {
  if (!node.IsMap()) return PiecewiseLinear<Vec3>({0.0}, {vec3_in(reader, node, field, range)});
  MapReader p(reader, node, field, {"times", "values"});
  const std::vector<double> times = knot_times(reader, p.required("times"), p.field("times"));
  const YAML::Node values = p.required("values");
  std::vector<Vec3> list = vec3_list(reader, values, p.field("values"), times.size());
  for (size_t i = 0; i < list.size(); ++i)
    vec3_in(reader, values[i], indexed(p.field("values"), i), range);
  return PiecewiseLinear<Vec3>(times, std::move(list));
}

}  // namespace allmin::scenario_yaml
