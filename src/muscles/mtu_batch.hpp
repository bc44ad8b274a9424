// Four MTUs per instruction: the element laws, the force balance and the activity of
// muscles/mtu.hpp and muscles/activation.hpp on four lanes at once (an AVX2 register with
// -march=x86-64-v3), from the structure-of-arrays constants Model::muscle_constants.
//
// The MTU equations are the scalar ones: one template (muscles/mtu_equations.hpp) instantiated
// for double and for four lanes; where the scalar code branches, the lanes compute both sides
// and select. The results can still differ from the scalar ones by rounding: GCC may fuse a
// multiply and an add (FMA) in one instantiation and not in the other, as the vector and the
// scalar code are optimised separately. tests/muscles/mtu_batch_test.cpp compares the two.
#pragma once

#include "allmin/model/model.hpp"
#include "allmin/muscles/mtu.hpp"

namespace allmin {

constexpr int kMtuLanes = 4;

// exponent[i] = isometric_exponent(MTU first + i, l_CE[i]) for i < 4.
void isometric_exponents_four(const MtuConstantArrays& c, int first, const double* l_CE,
                              double* exponent);

// a[i] = activity_relative(p, gamma[i], l_CE[i] / l_CEopt of MTU first + i) for i < 4.
void activities_four(const ActivationParameters& p, const MtuConstantArrays& c, int first,
                     const double* gamma, const double* l_CE, double* a);

// out[i] = evaluate_mtu_given_isometric(MTU first + i, F_isom[i], l_CE[i], l_MTU[i],
// dl_MTU[i], a[i]) for i < 4.
void evaluate_four_mtus(const MtuConstantArrays& c, int first, const double* F_isom,
                        const double* l_CE, const double* l_MTU, const double* dl_MTU,
                        const double* a, MtuForces* out);

}  // namespace allmin
