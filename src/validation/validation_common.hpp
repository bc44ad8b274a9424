// Helpers shared by the checks (validation.cpp) and the figures' curves (validation_curves.cpp):
// DoF and muscle look-ups by name pattern ("{s}" for the side), the anatomical reading of a DoF,
// angle grids, and the published passive and strength references at a posture.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "allmin/validation/validation.hpp"

namespace allmin::validation::detail {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr int kRangeSamples = 41;  // angles per checked range
inline constexpr int kCurveSamples = 61;  // angles per figure curve

std::string format(const char* fmt, double a);
// "{s}" patterns: the names the pattern stands for (r and l, or itself).
std::vector<std::string> expand(std::string_view pattern);
bool matches(std::string_view pattern, const std::string& name);
int find_dof(const Model& m, const std::string& name);  // -1 when absent
bool spans(const Model& m, int muscle, int dof);
std::vector<int> muscles_spanning(const Model& m, int dof);
int anatomical_sign(const std::string& dof);          // x_anatomical = sign * q
std::string anatomical_name(const std::string& dof);  // e.g. "hip flexion"
double range_lower_deg(const Model& m, int dof);
double range_upper_deg(const Model& m, int dof);
// The middle kMidRangeFraction of a DoF's range, in deg.
std::pair<double, double> mid_range_deg(const Model& m, int dof);
std::vector<double> samples(double lo, double hi, int n);
// The DoF of `partner_pattern` on the same side as `dof` (the knee of a hip, ...).
std::string partner_dof(const std::string& dof, std::string_view partner_pattern);
void set_deg(const Model& m, Eigen::VectorXd& q, int dof, double deg);  // no-op for dof < 0
// The Riener & Edrich (1999) passive moment about `dof` (model coordinate, N m) at q, for the
// hip, knee and ankle flexion DoFs; NaN for other DoFs.
double riener_edrich_along_q(const Model& m, const Eigen::VectorXd& q, const std::string& dof);

// Where the Riener & Edrich formulas rest on measurement (deg, model coordinates) and the
// posture of the other leg joints that keeps the two-joint terms small.
struct PassiveCurveSetup {
  std::string_view dof;
  double lower_deg, upper_deg;  // measured region, model coordinates
  std::string_view other_dof;
  double other_deg;
};
inline constexpr PassiveCurveSetup kPassiveCurves[] = {
    {"hip_{s}_flex_ext", -90, 20, "knee_{s}_flex_ext", 90},  // hip -20...90 deg flexion, knee 90
    {"knee_{s}_flex_ext", 0, 120, "hip_{s}_flex_ext", 0},
    {"ankle_{s}_flex_ext", -30, 30, "knee_{s}_flex_ext", 90},
};

const PassiveCurveSetup* passive_setup_of(const std::string& dof);

// One strength reference on one side of a model (dof -1: the model lacks it).
struct StrengthCase {
  const StrengthReference* ref;
  std::string dof_name;
  int dof;
};

std::vector<StrengthCase> strength_cases(const Model& m);
// The published mean and SD at model angle q_deg of the DoF.
std::pair<double, double> reference_at(const StrengthCase& s, double q_deg);

// The figures' data of `allmin validate -o` (validation_curves.cpp).
void add_curves(const Model& m, Data& data, Report& report);

}  // namespace allmin::validation::detail
