#include "math/sin_cos.hpp"

#include <cmath>

#ifdef ALLMIN_USE_LIBMVEC
#include <immintrin.h>
// glibc's libmvec, x86-64 vector ABI 'd' (AVX2), four doubles per call.
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace allmin {

void sin_cos(const double* x, int n, double* s, double* c) {
  int i = 0;
#ifdef ALLMIN_USE_LIBMVEC
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    _mm256_storeu_pd(s + i, _ZGVdN4v_sin(v));
    _mm256_storeu_pd(c + i, _ZGVdN4v_cos(v));
  }
  if (i < n) {
    alignas(32) double in[4] = {0, 0, 0, 0}, out_s[4], out_c[4];
    for (int k = 0; i + k < n; ++k) in[k] = x[i + k];
    const __m256d v = _mm256_load_pd(in);
    _mm256_store_pd(out_s, _ZGVdN4v_sin(v));
    _mm256_store_pd(out_c, _ZGVdN4v_cos(v));
    for (int k = 0; i + k < n; ++k) s[i + k] = out_s[k], c[i + k] = out_c[k];
    return;
  }
#endif
  for (; i < n; ++i) ::sincos(x[i], &s[i], &c[i]);
}

}  // namespace allmin
