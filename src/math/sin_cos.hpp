// sin and cos of many angles at once. With AVX2 and glibc's vector math library (libmvec,
// `ALLMIN_USE_LIBMVEC`), four angles per call (max error ~1.5 ulp measured against libm,
// glibc documents <= 4 ulp); otherwise one libm sincos per angle. The kinematics call this
// once for all joint angles: the scalar calls were ~40 % of the position stage.
#pragma once

namespace allmin {

// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. The arrays may be any length; no allocation.
void sin_cos(const double* x, int n, double* s, double* c);

}  // namespace allmin
