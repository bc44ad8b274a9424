// The operations in which one MTU (double) and four MTUs in lanes (muscles/mtu_batch.cpp)
// differ, for the equations written once as templates (muscles/mtu_equations.hpp,
// muscles/activation.hpp). A comparison gives a bool or a lane mask; `if_else(mask, then,
// otherwise)` evaluates only the chosen side for double (a branch, as the scalar code always
// did) and both sides with a lane-wise select for lanes; `if (may_hold(mask))` skips code for
// double where the mask is false, and never for lanes (their code has no jumps).
#pragma once

#include <cmath>

#include "allmin/model/mtu_constants.hpp"

namespace allmin {

template <class T>
struct LaneOps;

// Specialised for double here, for the lane type in mtu_batch.cpp.
template <>
struct LaneOps<double> {
  using Mask = bool;
  static constexpr bool kInlineBalance = true;
  static double broadcast(double x) { return x; }
  template <class Then, class Otherwise>
  [[gnu::always_inline]] static double if_else(bool m, Then&& then, Otherwise&& otherwise) {
    return m ? static_cast<double>(then()) : static_cast<double>(otherwise());
  }
  static bool may_hold(bool m) { return m; }
  static bool both(bool a, bool b) { return a && b; }
  static bool either(bool a, bool b) { return a || b; }
  static bool negate(bool m) { return !m; }
  static double select(bool m, double a, double b) { return m ? a : b; }
  static double max0(double x) { return x < 0 ? 0.0 : x; }
  static double abs(double x) { return std::abs(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double power(const PowerLaw& law, double x) { return law(x); }
  static double pow(double x, double y) { return std::pow(x, y); }
};

}  // namespace allmin
