// `allmin validate`: the model's side of every comparison with people (human_reference.hpp)
// and the checks that keep the model within the accepted bands.
//
// Every quantity is static: muscles in equilibrium (dl_MTU = dl_CE = 0, muscles/equilibrium.hpp)
// at a posture, with the other DoFs at zero. "Relaxed" means every MTU at activity 0.01;
// "strength" means one muscle type at a = 1 on the DoF, every other MTU at 0.01, and reports the
// net generalized muscle force on that DoF in the exertion's direction. Passive joint moments
// are the generalized muscle forces at a = 0.01 plus the joint-limit elements (seed eq. 2).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "allmin/model/data.hpp"
#include "allmin/validation/human_reference.hpp"

namespace allmin::validation {

inline constexpr double kRelaxedActivity = 0.01;
inline constexpr double kFullActivity = 1.0;

// The bands of the checks (issue "Physiology", docs/validation.md).
inline constexpr double kMaxPassiveMomentInPosture = 15.0;  // N m, sitting and standing
inline constexpr double kMaxPassiveForceInPosture = 0.1;    // F_PEE / F_max
inline constexpr double kMaxPassiveForceInMidRange = 0.3;   // F_PEE / F_max
inline constexpr double kMidRangeFraction = 0.8;            // middle 80 % of each range
inline constexpr double kMaxPassiveCurveDeviation = 15.0;   // N m, against Riener & Edrich

// Muscles in static equilibrium at posture q with the given activities (nmuscle), written into
// data: muscle_length, muscle_moment_arm, muscle_lce, muscle_force (F_MTU = F_SEE),
// muscle_generalized_force. pee (nmuscle) receives F_PEE.
void static_muscles(const Model& model, Data& data, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& activity, Eigen::VectorXd& pee);

// Net passive generalized force (muscles at a = 0.01 and joint limits) at q, nv entries; with
// pee, also each MTU's F_PEE (data holds the muscles' static state as after static_muscles).
Eigen::VectorXd passive_generalized_forces(const Model& model, Data& data, const Eigen::VectorXd& q,
                                           Eigen::VectorXd* pee = nullptr);

// Strength of muscle type `type` about `dof` in direction `direction` (+1/-1) at q: the net
// generalized muscle force on dof times direction, N m.
struct Strength {
  double torque = 0;         // N m, in the exertion's direction
  double agonist_lce = 0;    // l_CE / l_CEopt of the first agonist
  double agonist_force = 0;  // F_MTU / F_max of the first agonist
  int agonists = 0;          // MTUs of the type that span the DoF
};
Strength isometric_strength(const Model& model, Data& data, const Eigen::VectorXd& q, int dof,
                            const std::string& type, int direction);

// Index of DoF `dof` in q (a free root's quaternion takes one entry more than its velocity).
int q_index(const Model& model, int dof);

enum class CheckStatus { pass, fail, skipped };

struct Check {
  std::string name;      // e.g. "strength/hip_r_flex_ext/hip extension"
  std::string group;     // strength, passive_moment, passive_force, operating_range, ...
  double value = 0;      // the model's value
  std::string unit;      // "N m", "F/F_max", "cm"
  double reference = 0;  // published mean (NaN when there is none)
  double reference_sd = 0;
  double band_low = 0, band_high = 0;  // accepted interval of value
  std::string source;                  // citation
  std::string detail;                  // where, which muscle, the angle used, ...
  CheckStatus status = CheckStatus::pass;
  // Strength checks only: what the calibration tool needs to reproduce them.
  std::string dof, muscle_type;
  int direction = 0;
  double angle_deg = 0;
};

// A curve for the figures of `allmin validate -o DIR`.
struct Curve {
  std::string joint, dof, kind;  // kind: "strength" or "passive"
  std::string label, x_label, y_label;
  std::vector<double> x, model, reference, reference_sd;  // reference empty when none
  std::string reference_label;
  struct Point {
    double x = 0, mean = 0, sd = 0;
    std::string label;
  };
  std::vector<Point> points;
  double band_low = 0, band_high = 0;  // 0, 0: none
};

struct Report {
  std::vector<Check> checks;
  std::vector<Curve> curves;
  bool passed() const;
};

// Every check on `model`; curves too when with_curves.
Report validate(const Model& model, bool with_curves);

std::string_view to_string(CheckStatus status);

}  // namespace allmin::validation
