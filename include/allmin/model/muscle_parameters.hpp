// The one list of the 19 per-muscle parameters of the Haeufle et al. (2014) muscle-tendon unit
// (an X-macro, as MuJoCo's mjxmacro.h). The parameter struct, the model's structure-of-arrays
// store, the model-file parser and compiler, the Python binding and the table in
// docs/model-format.md (checked by tests/model/muscle_parameters_test.cpp) all follow it.
//
// X(name, group, unit, range, meaning):
//   name     the model file's key and the C++ field name;
//   group    specific: given per muscle (seed Table 4), nonspecific: in `muscle_parameters`
//            (seed Table 5 / reference sheet), overridable per muscle;
//   unit     "" for dimensionless;
//   range    positive, or non_negative (may be 0);
//   meaning  one line for the documentation.
#pragma once

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <vector>

#define ALLMIN_MUSCLE_PARAMETERS(X)                                                          \
  X(F_max, specific, "N", positive, "maximum isometric force")                               \
  X(l_CEopt, specific, "m", positive, "optimal CE length")                                   \
  X(dW_asc, specific, "", positive, "width ΔW_asc of the ascending force-length branch")     \
  X(l_SEE0, specific, "m", positive, "SEE rest length")                                      \
  X(dW_des, nonspecific, "", positive, "width ΔW_des of the descending force-length branch") \
  X(nu_des, nonspecific, "", positive, "exponent of the descending force-length branch")     \
  X(nu_asc, nonspecific, "", positive, "exponent of the ascending force-length branch")      \
  X(A_rel0, nonspecific, "", positive, "Hill parameter A_rel,0, relative to F_max")          \
  X(B_rel0, nonspecific, "1/s", positive, "Hill parameter B_rel,0")                          \
  X(S_e, nonspecific, "", positive, "slope factor S_e of the eccentric hyperbola")           \
  X(F_e, nonspecific, "", positive, "eccentric force enhancement (must exceed 1)")           \
  X(L_PEE0, nonspecific, "", positive, "PEE rest length as a fraction of l_CEopt")           \
  X(nu_PEE, nonspecific, "", positive, "PEE exponent")                                       \
  X(F_PEE, nonspecific, "", positive,                                                        \
    "PEE force at l_CE = (1 + ΔW_des) l_CEopt, a fraction of F_max")                         \
  X(dU_SEEnll, nonspecific, "", positive,                                                    \
    "relative SEE stretch ΔU_SEEnll where the nonlinear part ends")                          \
  X(dU_SEEl, nonspecific, "", positive,                                                      \
    "relative SEE stretch ΔU_SEEl per ΔF_SEE0 in the linear part")                           \
  X(dF_SEE0, nonspecific, "", positive,                                                      \
    "SEE force ΔF_SEE0 where the linear part starts, a fraction of F_max")                   \
  X(D_SE, nonspecific, "", positive, "dimensionless serial damping D_SE")                    \
  X(R_SE, nonspecific, "", non_negative, "force-independent share of the serial damping (<= 1)")

namespace allmin {

// All parameters of one muscle-tendon unit after applying overrides.
struct MuscleParameters {
#define ALLMIN_X(name, group, unit, range, meaning) double name = 0;
  ALLMIN_MUSCLE_PARAMETERS(ALLMIN_X)
#undef ALLMIN_X
};

// The parameters of all MTUs, one array per parameter (Model::muscle_params), in muscle order.
struct MuscleParameterArrays {
#define ALLMIN_X(name, group, unit, range, meaning) std::vector<double> name;
  ALLMIN_MUSCLE_PARAMETERS(ALLMIN_X)
#undef ALLMIN_X

  int size() const {
    return static_cast<int>(F_max.size());
  }
  // The parameters of MTU m, gathered (a copy).
  MuscleParameters operator[](int m) const {
    MuscleParameters p;
#define ALLMIN_X(name, group, unit, range, meaning) p.name = name[m];
    ALLMIN_MUSCLE_PARAMETERS(ALLMIN_X)
#undef ALLMIN_X
    return p;
  }
  void push_back(const MuscleParameters& p) {
#define ALLMIN_X(name, group, unit, range, meaning) name.push_back(p.name);
    ALLMIN_MUSCLE_PARAMETERS(ALLMIN_X)
#undef ALLMIN_X
  }
};

enum class MuscleParameterGroup { specific, nonspecific };
enum class MuscleParameterRange { positive, non_negative };

// One row of the list, for code that loops over the parameters by name.
struct MuscleParameterInfo {
  std::string_view name;
  MuscleParameterGroup group;
  std::string_view unit;
  MuscleParameterRange range;
  std::string_view meaning;
  double MuscleParameters::*field;
  std::vector<double> MuscleParameterArrays::*array;
};

inline constexpr MuscleParameterInfo kMuscleParameters[] = {
#define ALLMIN_X(name, group, unit, range, meaning) \
  {#name,                                           \
   MuscleParameterGroup::group,                     \
   unit,                                            \
   MuscleParameterRange::range,                     \
   meaning,                                         \
   &MuscleParameters::name,                         \
   &MuscleParameterArrays::name},
    ALLMIN_MUSCLE_PARAMETERS(ALLMIN_X)
#undef ALLMIN_X
};
inline constexpr std::size_t kMuscleParameterCount = std::size(kMuscleParameters);

// The row of the named parameter; the name must be one of the list.
constexpr const MuscleParameterInfo& muscle_parameter(std::string_view name) {
  for (const MuscleParameterInfo& p : kMuscleParameters) {
    if (p.name == name) return p;
  }
  throw std::invalid_argument("unknown muscle parameter");
}

}  // namespace allmin
