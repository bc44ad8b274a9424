// Small readers shared by the scenario's section readers (sections.hpp): indexed field names,
// optional keys, knot times and lists of per-knot values, booleans and body names. Errors are
// ModelErrors naming file, line, column and field (yaml::Reader).
#pragma once

#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "allmin/math/piecewise_linear.hpp"
#include "allmin/model/model.hpp"
#include "allmin/model_file/yaml_reader.hpp"

namespace allmin::scenario_yaml {

constexpr double kDegree = std::numbers::pi / 180;

// A sane range of a scenario value (docs/scenario-format.md "Ranges"): beyond it a value is a
// unit mistake or garbage and would run without end or diverge (a contact sphere 2e9 m away,
// a gain of 1.8e19, rtol 1e3), so it is a located error rather than a run.
struct Range {
  double low, high;
  const char* unit;  // as written after the numbers ("m", "s", ""), may be empty
};
// Lengths in a scenario (positions, radii, anchors, route points) [m]: the body spans 2 m; 100 m
// from an origin is a unit mistake (mm as m) or garbage.
constexpr Range kLength{-100, 100, "m"};
constexpr Range kSize{-100, 100, "m"};  // radii, half axes (the sign: the validator's)

// A number in `range` (inclusive), else a located error "must be in [low, high] unit".
double in_range(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
                const Range& range);
// A 3-vector whose coordinates are each in `range`.
Vec3 vec3_in(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
             const Range& range);

// "field[i]".
std::string indexed(const std::string& field, size_t i);

// The value of an optional key, or an undefined node (false in a condition) when absent.
YAML::Node present(yaml::MapReader& map, std::string_view key);

// A list of n 3-vectors or numbers, one per knot time.
std::vector<Vec3> vec3_list(const yaml::Reader& reader, const YAML::Node& node,
                            const std::string& field, size_t n);
std::vector<double> number_list(const yaml::Reader& reader, const YAML::Node& node,
                                const std::string& field, size_t n);

// true or false.
bool read_bool(const yaml::Reader& reader, const YAML::Node& node, const std::string& field);

// Strictly increasing knot times (at least one).
std::vector<double> knot_times(const yaml::Reader& reader, const YAML::Node& node,
                               const std::string& field);

// A body's name -> id, or an error naming the field.
int body_ref(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
             const Model& model);

// A constant 3-vector or {times, values} (piecewise linear), each coordinate in `range`.
PiecewiseLinear<Vec3> vec3_profile(const yaml::Reader& reader, const YAML::Node& node,
                                   const std::string& field, const Range& range);

}  // namespace allmin::scenario_yaml
