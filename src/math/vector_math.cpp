#include "math/vector_math.hpp"

#include <cmath>

#ifdef ALLMIN_USE_LIBMVEC
#include <immintrin.h>
// glibc's libmvec, x86-64 vector ABI 'd' (AVX2), four doubles per call.
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
extern "C" __m256d _ZGVdN4v_exp(__m256d);
#endif

namespace allmin {

#ifdef ALLMIN_USE_LIBMVEC
namespace {

// Applies the 4-wide `f` to x[0..n), padding the last group with zeros.
template <class F>
void apply4(F&& f, const double* x, int n) {
  int i = 0;
  for (; i + 4 <= n; i += 4) f(_mm256_loadu_pd(x + i), i, 4);
  if (i < n) {
    alignas(32) double in[4] = {0, 0, 0, 0};
    for (int k = 0; i + k < n; ++k) in[k] = x[i + k];
    f(_mm256_load_pd(in), i, n - i);
  }
}

void store(double* out, __m256d v, int count) {
  alignas(32) double tmp[4];
  _mm256_store_pd(tmp, v);
  for (int k = 0; k < count; ++k) out[k] = tmp[k];
}

}  // namespace

void sin_cos(const double* x, int n, double* s, double* c) {
  apply4(
      [&](__m256d v, int i, int count) {
        store(s + i, _ZGVdN4v_sin(v), count);
        store(c + i, _ZGVdN4v_cos(v), count);
      },
      x, n);
}

void exp_all(const double* x, int n, double* y) {
  apply4([&](__m256d v, int i, int count) { store(y + i, _ZGVdN4v_exp(v), count); }, x, n);
}

#else

void sin_cos(const double* x, int n, double* s, double* c) {
  for (int i = 0; i < n; ++i) ::sincos(x[i], &s[i], &c[i]);
}

void exp_all(const double* x, int n, double* y) {
  for (int i = 0; i < n; ++i) y[i] = std::exp(x[i]);
}

#endif

}  // namespace allmin
