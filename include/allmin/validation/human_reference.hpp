// Published human reference data that `allmin validate` compares the model with: maximum
// isometric joint strength, passive joint moments, and the conventions that map each DoF of
// the bundled model onto the anatomical angles of the publications. Every row carries its
// citation (docs/validation.md lists them with how each number was confirmed).
//
// The reference subject is the adult man the bundled model stands for (docs/model.md §2):
// 78.0 kg, 1.774 m. Strength curves normalised by body weight times height (Anderson et al.
// 2007) are evaluated for him.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace allmin::validation {

inline constexpr double kSubjectMass = 78.0;      // kg, docs/model.md §2 (USAF 1967, 50th pct.)
inline constexpr double kSubjectStature = 1.774;  // m, the same survey
inline constexpr double kGravity = 9.81;          // m/s^2

// Anderson, Madigan & Nussbaum (2007), Table 3: T(theta) = C1 m g h cos(C2 (theta - C3)),
// theta in rad in the paper's convention (hip and knee flexion, ankle dorsiflexion positive).
struct AndersonCurve {
  double C1 = 0, C1_sd = 0, C2 = 0, C3 = 0;
  double torque(double theta) const;     // N m, the mean
  double torque_sd(double theta) const;  // N m, from the SD of C1
};

// StrengthReference::basis of data that are population means (others are plausibility bands).
inline constexpr std::string_view kPopulationMean = "population mean";

// One published strength value: the exertion of one muscle type about one DoF.
struct StrengthReference {
  std::string_view exertion;     // e.g. "hip extension"
  std::string_view dof;          // DoF name; "{s}" stands for the side, r and l
  std::string_view muscle_type;  // seed Table 4 abbreviation of the agonist
  int direction = 0;             // +1: the exertion drives the DoF positive, -1 negative
  // Where the value applies, in the model's coordinate (deg). For a curve (Anderson), the
  // published peak is used and clamped into the DoF's range by the check.
  double angle_deg = 0;
  std::optional<AndersonCurve> curve;      // when set, mean and sd follow from it at the angle
  double mean = 0, sd = 0;                 // N m (used when there is no curve)
  double band_low = 0.6, band_high = 1.6;  // accepted model/mean ratio
  std::string_view population;             // who was measured
  std::string_view source;                 // citation
  std::string_view basis;  // "population mean" or why the band is a plausibility band
};

std::span<const StrengthReference> strength_references();

// The anatomical reading of a DoF (pattern with "{s}"): x_anatomical = sign * q.
struct DofConvention {
  std::string_view dof;
  std::string_view positive_name;  // e.g. "hip flexion"
  int sign = 1;
};
std::span<const DofConvention> dof_conventions();

// Riener & Edrich (1999): passive elastic moments of hip, knee and ankle (N m) from the hip
// flexion, knee flexion and ankle plantarflexion angles (deg); each moment positive toward its
// own joint's positive angle.
struct LegAngles {
  double hip_flexion = 0, knee_flexion = 0, ankle_plantarflexion = 0;
};
double riener_edrich_hip(const LegAngles& a);
double riener_edrich_knee(const LegAngles& a);
double riener_edrich_ankle(const LegAngles& a);
inline constexpr std::string_view kRienerEdrich =
    "Riener R, Edrich T (1999) Identification of passive elastic joint moments in the lower "
    "extremities. J Biomech 32:539-544";

}  // namespace allmin::validation
