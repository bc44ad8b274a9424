// Elementary functions of many arguments at once. With AVX2 and glibc's vector math library
// (libmvec, `ALLMIN_USE_LIBMVEC`) four arguments per call (errors of ~1.5 ulp measured
// against libm; glibc documents <= 4 ulp); otherwise one libm call per argument. The stages
// gather their arguments first: the scalar calls were ~40 % of the kinematics' position stage
// (sin, cos) and ~20 % of the MTU stage (exp).
#pragma once

namespace allmin {

// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. Any n; no allocation.
void sin_cos(const double* x, int n, double* s, double* c);

// y[i] = exp(x[i]) for i < n; y may be x. Any n; no allocation.
void exp_all(const double* x, int n, double* y);

}  // namespace allmin
