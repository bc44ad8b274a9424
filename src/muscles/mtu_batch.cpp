#include "muscles/mtu_batch.hpp"

#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/mtu_equations.hpp"

#include <cmath>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace allmin {
namespace {

// Four doubles in one register (GCC/Clang vector extensions: arithmetic, comparisons and the
// lane-wise ?: compile to AVX instructions with -march=x86-64-v3, to SSE2 pairs without).
// A comparison gives a Mask, -1 (all bits) in the lanes where it holds, 0 elsewhere.
using Lanes = double __attribute__((vector_size(8 * kMtuLanes)));
using Mask = decltype(Lanes{} < Lanes{});  // 64-bit integer lanes

Lanes broadcast(double x) {
  return Lanes{} + x;
}
Lanes load(const double* x) {
  Lanes v;
  std::memcpy(&v, x, sizeof v);
  return v;
}
Lanes load(const std::vector<double>& x, int first) {
  return load(x.data() + first);
}
void store(const Lanes& v, double* x) {
  std::memcpy(x, &v, sizeof v);
}
Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
  return m ? a : b;
}
// std::max(x, 0.0): x unless x < 0 (a NaN stays NaN).
Lanes max0(const Lanes& x) {
  return x < 0 ? broadcast(0.0) : x;
}
Lanes abs(const Lanes& x) {
  Lanes y;
  for (int i = 0; i < kMtuLanes; ++i) y[i] = std::fabs(x[i]);
  return y;
}
Lanes sqrt(const Lanes& x) {
#if defined(__AVX__)
  static_assert(kMtuLanes == 4);
  return _mm256_sqrt_pd(x);
#else
  Lanes y;
  for (int i = 0; i < kMtuLanes; ++i) y[i] = std::sqrt(x[i]);
  return y;
#endif
}
// PowerLaw::operator() lane by lane, the same operations in the same order.
Lanes power(const PowerLaw& law, const Lanes& x) {
  Lanes y;
  if (law.general()) {
    for (int i = 0; i < kMtuLanes; ++i) y[i] = std::pow(x[i], law.exponent());
    return y;
  }
  y = law.half() ? sqrt(x) : broadcast(1.0);
  for (int i = 0; i < law.whole(); ++i) y *= x;
  return y;
}

}  // namespace

// The lane operations of the equations (mtu_equations.hpp): where the scalar code branches,
// the lanes compute both sides and select.
template <>
struct LaneOps<Lanes> {
  using Mask = allmin::Mask;
  static constexpr bool kInlineBalance = false;
  static Lanes broadcast(double x) { return allmin::broadcast(x); }
  template <class Then, class Otherwise>
  [[gnu::always_inline]] static Lanes if_else(const Mask& m, Then&& then, Otherwise&& otherwise) {
    const Lanes a = then(), b = otherwise();
    return m ? a : b;
  }
  // Always true: the lanes run every branch and select, in one block without jumps, so that
  // GCC fuses multiplies and adds as it did in the separate four-lane code (it only fuses
  // within a block); skipping the eccentric solve when no lane needs it would change that.
  static bool may_hold(const Mask&) { return true; }
  static Mask both(const Mask& a, const Mask& b) { return a & b; }
  static Mask either(const Mask& a, const Mask& b) { return a | b; }
  static Mask negate(const Mask& m) { return ~m; }
  static Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
    return allmin::select(m, a, b);
  }
  static Lanes max0(const Lanes& x) { return allmin::max0(x); }
  static Lanes abs(const Lanes& x) { return allmin::abs(x); }
  static Lanes sqrt(const Lanes& x) { return allmin::sqrt(x); }
  static Lanes power(const PowerLaw& law, const Lanes& x) { return allmin::power(law, x); }
  static Lanes pow(const Lanes& x, double y) {
    Lanes r;
    for (int i = 0; i < kMtuLanes; ++i) r[i] = std::pow(x[i], y);
    return r;
  }
};

namespace {

// The constants of MTUs first..first+3 in lanes; the exponents are those of `first` (the
// batched stage runs only when all MTUs share them).
[[gnu::always_inline]] inline MtuConstantsOf<Lanes> load_constants(const MtuConstantArrays& c,
                                                                   int first) {
  MtuConstantsOf<Lanes> l;
#define ALLMIN_X(name) l.name = load(c.name, first);
  ALLMIN_MTU_CONSTANTS(ALLMIN_X)
#undef ALLMIN_X
#define ALLMIN_X(name) l.name = c.name[first];
  ALLMIN_MTU_POWER_LAWS(ALLMIN_X)
#undef ALLMIN_X
  return l;
}

}  // namespace

void isometric_exponents_four(const MtuConstantArrays& c, int first, const double* l_CE,
                              double* exponent) {
  store(isometric_exponent_of(load_constants(c, first), load(l_CE)), exponent);
}

void activities_four(const ActivationParameters& p, const MtuConstantArrays& c, int first,
                     const double* gamma, const double* l_CE, double* a) {
  store(activity_of(p, load(gamma), load(l_CE) * load(c.inv_l_CEopt, first)), a);
}

void evaluate_four_mtus(const MtuConstantArrays& c, int first, const double* F_isom,
                        const double* l_CE, const double* l_MTU, const double* dl_MTU,
                        const double* a, MtuForces* out) {
  const MtuForcesOf<Lanes> f = mtu_forces_of(load_constants(c, first), load(F_isom), load(l_CE),
                                             load(l_MTU), load(dl_MTU), load(a));
  for (int i = 0; i < kMtuLanes; ++i) {
    MtuForces& o = out[i];
    o.F_MTU = f.F_MTU[i];
    o.dl_CE = f.dl_CE[i];
    o.F_SEE = f.F_SEE[i];
    o.F_PEE = f.F_PEE[i];
    o.F_CE = f.F_CE[i];
    o.F_SDE = f.F_SDE[i];
    o.F_isom = f.F_isom[i];
    o.branch = f.no_real_root[i] ? MtuBranch::no_real_root
               : f.eccentric[i]  ? MtuBranch::eccentric
                                 : MtuBranch::concentric;
  }
}

}  // namespace allmin
