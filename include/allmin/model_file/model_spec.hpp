// The parsed but not yet compiled model: what the file says, in SI units, with the source
// position of every field so that compile-time (semantic) errors can name file, line and field.
// parse_model_yaml() fills it; compile_model() checks it and builds the immutable Model.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "allmin/model/model.hpp"
#include "allmin/model_file/model_error.hpp"

namespace allmin {

// A value read from the file, with where it was and its field path (e.g. "bodies[2].mass").
template <class T>
struct Field {
  T value{};
  SourceLoc loc;
  std::string path;
};

struct LimitLawSpec {
  std::string name;
  SourceLoc loc;
  Field<double> k, d;
  LimitThresholds thresholds = LimitThresholds::range;
};

struct BodySpec {
  Field<std::string> name;
  Field<double> mass;
  Field<double> r_x, r_y, h_z;
  Field<Mat3> geometry_rotation{Mat3::Identity(), {}, {}};
  Field<Vec3> long_axis{Vec3(0, 0, -1), {}, {}};
  std::optional<Field<double>> d1, d2;
  std::optional<Field<Vec3>> com, distal;
  std::optional<Field<Mat3>> inertia;
  Vec3 color{0.8, 0.7, 0.6};
  SourceLoc loc;
  std::string path;
};

struct DofSpec {
  Field<std::string> name;
  Field<Vec3> axis;
  Field<double> lower, upper;  // rad
  Field<std::string> limit_law;
  SourceLoc loc;
  std::string path;
};

struct JointSpec {
  Field<std::string> name;
  Field<JointType> type;
  Field<std::string> parent, child;
  std::optional<Field<Vec3>> location;
  Mat3 rotation = Mat3::Identity();
  std::vector<DofSpec> dofs;
  SourceLoc dofs_loc;
  SourceLoc loc;
  std::string path;
};

struct PathPointSpec {
  Field<std::string> body;
  Field<Vec3> center;
  Mat3 rotation = Mat3::Identity();
  Field<Vec2> half_axes{Vec2::Zero(), {}, {}};
};

// Muscle parameters as named in the file, with their positions (for overrides and checks).
using ParameterFields = std::map<std::string, Field<double>>;

struct MuscleSpec {
  Field<std::string> name;
  std::string type;
  std::vector<Field<std::string>> spans;
  SourceLoc spans_loc;
  ParameterFields specific;         // F_max, l_CEopt, dW_asc, l_SEE0
  ParameterFields overrides;        // any non-specific parameter
  std::vector<PathPointSpec> path;  // origin, deflections..., insertion
  SourceLoc path_loc;
  SourceLoc loc;
  std::string path_field;  // "muscles[i].path"
};

struct ModelSpec {
  std::string file;
  std::string name;
  Vec3 gravity = Vec3::Zero();

  Field<std::string> root_body;
  RootMode root_mode = RootMode::fixed;
  Vec3 root_position = Vec3::Zero();
  Mat3 root_rotation = Mat3::Identity();
  std::vector<Field<std::string>> root_dof_names;

  std::vector<LimitLawSpec> limit_laws;
  std::optional<ParameterFields> muscle_parameters;
  SourceLoc muscle_parameters_loc;
  std::optional<ActivationParameters> activation;
  SourceLoc activation_loc;

  std::vector<BodySpec> bodies;
  std::vector<JointSpec> joints;
  std::vector<MuscleSpec> muscles;
  SourceLoc muscles_loc;
};

// Names of the muscle non-specific parameters, in MuscleParameters order.
const std::vector<std::string>& nonspecific_muscle_parameter_names();
// Names of the muscle-specific parameters (seed Table 4).
const std::vector<std::string>& specific_muscle_parameter_names();

}  // namespace allmin
