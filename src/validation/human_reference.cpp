#include "allmin/validation/human_reference.hpp"

#include <array>
#include <cmath>

namespace allmin::validation {

double AndersonCurve::torque(double theta) const {
  return C1 * kSubjectMass * kGravity * kSubjectStature * std::cos(C2 * (theta - C3));
}

double AndersonCurve::torque_sd(double theta) const {
  return C1_sd * kSubjectMass * kGravity * kSubjectStature * std::cos(C2 * (theta - C3));
}

namespace {

constexpr std::string_view kAnderson =
    "Anderson DE, Madigan ML, Nussbaum MA (2007) Maximum voluntary joint torque as a function of "
    "joint angle and angular velocity: model development and application to the lower limb. "
    "J Biomech 40:3105-3113, Table 3";
constexpr std::string_view kAndersonYoungMen = "young men, 18-25 y";
constexpr std::string_view kFice =
    "Fice JB, Siegmund GP, Blouin JS (2014) Prediction of three-dimensional maximum isometric "
    "neck strength. Ann Biomed Eng, doi 10.1007/s10439-014-1046-0";
constexpr std::string_view kElOuaaid =
    "El Ouaaid Z, Shirazi-Adl A, Plamondon A, Lariviere C (2013) Trunk strength, muscle activity "
    "and spinal loads in maximum isometric flexion and extension exertions. J Biomech 46";
constexpr std::string_view kElOuaaidMen = "12 men, semi-seated, upright";
constexpr std::string_view kTrunkBasis =
    "plausibility band: the per-subject means were read in a secondary transcription; the RBDL "
    "gymnast (212 and 275 N m) and Chaffin et al. 1999 (288 N m at 20 deg) lie inside";
constexpr std::string_view kBendBasis =
    "plausibility band: no published lateral-bending torque was read; centred on the trunk "
    "flexion mean of the same study";
constexpr std::string_view kHolzbaur =
    "Holzbaur KRS, Delp SL, Gold GE, Murray WM (2007) Moment-generating capacity of upper limb "
    "muscles in healthy adults. J Biomech 40:742-749";
constexpr std::string_view kHolzbaurMen = "5 men of 10 young adults, elbow 90 deg";
constexpr std::string_view kElbowBasis =
    "plausibility band: the men's means were read in a secondary transcription; Amis et al. 1980 "
    "and Buchanan's curves (70-75 and 50-52 N m at 90 deg) lie inside";
constexpr std::string_view kOtis =
    "Otis JC, Warren RF, Backus SI, Santner TJ, Mabrey JD (1990) Torque production in the "
    "shoulder of the normal young adult male. Am J Sports Med 18:119-123";
constexpr std::string_view kOtisMen = "young men, arm at the side";
constexpr std::string_view kShoulderBasis =
    "plausibility band: values read in a transcription (DAS3 arm model code), citation not "
    "confirmed; 26 young men of an independent study: 89.9 N m flexion at 0 deg";
constexpr std::string_view kGarner =
    "Garner BA, Pandy MG (2003) Estimation of musculotendon properties in the human upper limb. "
    "Ann Biomed Eng 31:207-220";
constexpr std::string_view kGarnerSubject = "one male subject, arm at the side";
constexpr std::string_view kGarnerBasis =
    "plausibility band: the curve was read in a transcription (DAS3 arm model code); the RBDL "
    "gymnast's 127 N m is an upper bound";
constexpr std::string_view kHolzbaurAdduction = "10 young adults (5 men, 5 women)";
constexpr std::string_view kAdductionBasis =
    "plausibility band on the confirmed mean of men and women; the men's mean (93.7 N m, "
    "secondary transcription) lies inside; posture 30 deg abduction assumed";
constexpr std::string_view kSugimoto =
    "Sugimoto D, Mattacola CG, Mullineaux DR, Palmer TG, Hewett TE (2014) Comparison of "
    "isokinetic hip abduction and adduction peak torques and ratio between sexes. Clin J Sport "
    "Med 24:422-428";
constexpr std::string_view kSugimotoMen = "16 male athletes, 1.29 +/- 0.24 N m/kg at 60 deg/s";
constexpr std::string_view kAbductionBasis =
    "plausibility band: isokinetic concentric, a lower bound of isometric strength";
constexpr std::string_view kHipAdductionRatio =
    "Sugimoto et al. (2014) abduction x 1.49 +/- 0.20, the isometric adduction/abduction ratio "
    "at 0 deg of 12 men (Int J Sports Phys Ther 2020, PMC7015023)";
constexpr std::string_view kAdductionRatioBasis =
    "plausibility band: derived from a ratio and an isokinetic abduction value";
constexpr std::string_view kFiceMen = "9 men, 29 +/- 9 y, head neutral";
constexpr std::string_view kPopulation = kPopulationMean;

// Young men of Anderson et al. (2007), Table 3 (C1 mean and SD, C2, C3 in rad).
constexpr AndersonCurve kHipExtension{0.161, 0.049, 0.958, 0.932};
constexpr AndersonCurve kHipFlexion{0.113, 0.025, 0.738, -0.214};
constexpr AndersonCurve kKneeExtension{0.163, 0.040, 1.258, 1.133};
constexpr AndersonCurve kKneeFlexion{0.087, 0.015, 0.869, 0.522};
constexpr AndersonCurve kPlantarflexion{0.095, 0.022, 1.391, 0.408};
constexpr AndersonCurve kDorsiflexion{0.033, 0.005, 1.51, -0.187};

constexpr double kRadToDeg = 57.29577951308232;

// Peak angles in model coordinates: hip q = -flexion, knee q = flexion, ankle q =
// -dorsiflexion (dof_conventions below).
const std::array kStrength = {
    StrengthReference{"hip extension", "hip_{s}_flex_ext", "HE", +1, -kHipExtension.C3* kRadToDeg,
                      kHipExtension, 0, 0, 0.6, 1.6, kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"hip flexion", "hip_{s}_flex_ext", "HF", -1, -kHipFlexion.C3* kRadToDeg,
                      kHipFlexion, 0, 0, 0.6, 1.6, kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"knee extension", "knee_{s}_flex_ext", "KE", -1, kKneeExtension.C3* kRadToDeg,
                      kKneeExtension, 0, 0, 0.6, 1.6, kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"knee flexion", "knee_{s}_flex_ext", "KF", +1, kKneeFlexion.C3* kRadToDeg,
                      kKneeFlexion, 0, 0, 0.6, 1.6, kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"ankle plantarflexion", "ankle_{s}_flex_ext", "FF", +1,
                      -kPlantarflexion.C3* kRadToDeg, kPlantarflexion, 0, 0, 0.6, 1.6,
                      kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"ankle dorsiflexion", "ankle_{s}_flex_ext", "FE", -1,
                      -kDorsiflexion.C3* kRadToDeg, kDorsiflexion, 0, 0, 0.6, 1.6,
                      kAndersonYoungMen, kAnderson, kPopulation},
    StrengthReference{"neck flexion", "cervical_flex_ext", "CSF", +1, 0, std::nullopt, 30, 6, 0.6,
                      1.6, kFiceMen, kFice, kPopulation},
    StrengthReference{"neck extension", "cervical_flex_ext", "CSE", -1, 0, std::nullopt, 51, 11,
                      0.6, 1.6, kFiceMen, kFice, kPopulation},
    StrengthReference{"neck bending left", "cervical_bend", "CSSBL", +1, 0, std::nullopt, 32, 9,
                      0.6, 1.6, kFiceMen, kFice, kPopulation},
    StrengthReference{"neck bending right", "cervical_bend", "CSSBR", -1, 0, std::nullopt, 32, 9,
                      0.6, 1.6, kFiceMen, kFice, kPopulation},
    StrengthReference{"trunk flexion", "lumbar_flex_ext", "LSF", +1, 0, std::nullopt, 151.1, 37.3,
                      0.6, 1.6, kElOuaaidMen, kElOuaaid, kTrunkBasis},
    StrengthReference{"trunk extension", "lumbar_flex_ext", "LSE", -1, 0, std::nullopt, 242.4, 64.2,
                      0.6, 1.6, kElOuaaidMen, kElOuaaid, kTrunkBasis},
    StrengthReference{"trunk bending left", "lumbar_bend", "LSSBL", +1, 0, std::nullopt, 151.1, 0,
                      0.6, 1.6, kElOuaaidMen, kElOuaaid, kBendBasis},
    StrengthReference{"trunk bending right", "lumbar_bend", "LSSBR", -1, 0, std::nullopt, 151.1, 0,
                      0.6, 1.6, kElOuaaidMen, kElOuaaid, kBendBasis},
    StrengthReference{"elbow flexion", "elbow_{s}_flex_ext", "EF", -1, -90, std::nullopt, 79.5, 8.1,
                      0.6, 1.6, kHolzbaurMen, kHolzbaur, kElbowBasis},
    StrengthReference{"elbow extension", "elbow_{s}_flex_ext", "EE", +1, -90, std::nullopt, 60.5,
                      6.2, 0.6, 1.6, kHolzbaurMen, kHolzbaur, kElbowBasis},
    StrengthReference{"shoulder flexion", "shoulder_{s}_flex_ext", "SF", -1, 0, std::nullopt, 93.8,
                      0, 0.6, 1.6, kOtisMen, kOtis, kShoulderBasis},
    StrengthReference{"shoulder extension", "shoulder_{s}_flex_ext", "SE", +1, 0, std::nullopt, 75,
                      0, 0.6, 1.6, kGarnerSubject, kGarner, kGarnerBasis},
    StrengthReference{"shoulder abduction", "shoulder_{s}_abd_add", "SAbd", +1, 0, std::nullopt,
                      71.4, 0, 0.6, 1.6, kOtisMen, kOtis, kShoulderBasis},
    StrengthReference{"shoulder adduction", "shoulder_{s}_abd_add", "SAdd", -1, 30, std::nullopt,
                      67.9, 28.4, 0.6, 1.6, kHolzbaurAdduction, kHolzbaur, kAdductionBasis},
    StrengthReference{"hip abduction", "hip_{s}_abd_add", "HAbd", +1, 0, std::nullopt, 100.6, 18.7,
                      0.6, 1.6, kSugimotoMen, kSugimoto, kAbductionBasis},
    StrengthReference{"hip adduction", "hip_{s}_abd_add", "HAdd", -1, 0, std::nullopt, 149.9, 0,
                      0.6, 1.6, "derived", kHipAdductionRatio, kAdductionRatioBasis},
};

const std::array kConventions = {
    DofConvention{"hip_{s}_flex_ext", "hip flexion", -1},
    DofConvention{"hip_{s}_abd_add", "hip abduction", +1},
    DofConvention{"knee_{s}_flex_ext", "knee flexion", +1},
    DofConvention{"ankle_{s}_flex_ext", "ankle dorsiflexion", -1},
    DofConvention{"shoulder_{s}_flex_ext", "shoulder flexion", -1},
    DofConvention{"shoulder_{s}_abd_add", "shoulder abduction", +1},
    DofConvention{"elbow_{s}_flex_ext", "elbow flexion", -1},
    DofConvention{"wrist_{s}_flex_ext", "wrist extension", +1},
    DofConvention{"lumbar_flex_ext", "trunk flexion", +1},
    DofConvention{"lumbar_bend", "trunk bending left", +1},
    DofConvention{"cervical_flex_ext", "neck flexion", +1},
    DofConvention{"cervical_bend", "neck bending left", +1},
};

}  // namespace

std::span<const StrengthReference> strength_references() {
  return kStrength;
}

std::span<const DofConvention> dof_conventions() {
  return kConventions;
}

// The published formulas (angles in deg), as Riener & Edrich (1999) give them.
double riener_edrich_hip(const LegAngles& a) {
  const double h = a.hip_flexion, k = a.knee_flexion;
  return std::exp(1.4655 - 0.0034 * k - 0.0750 * h) - std::exp(1.3403 - 0.0226 * k + 0.0305 * h) +
         8.072;
}

double riener_edrich_knee(const LegAngles& a) {
  const double h = a.hip_flexion, k = a.knee_flexion, p = a.ankle_plantarflexion;
  return std::exp(1.800 - 0.0460 * p - 0.0352 * k + 0.0217 * h) -
         std::exp(-3.971 - 0.0004 * p + 0.0495 * k - 0.0128 * h) - 4.820 +
         std::exp(2.220 - 0.150 * k);
}

double riener_edrich_ankle(const LegAngles& a) {
  const double k = a.knee_flexion, p = a.ankle_plantarflexion;
  return std::exp(2.1016 - 0.0843 * p - 0.0176 * k) - std::exp(-7.9763 + 0.1949 * p + 0.0008 * k) -
         1.792;
}

}  // namespace allmin::validation
