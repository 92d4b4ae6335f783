// The lattice's dense products in AVX2 (lattice_columns.h). The functions below the target
// pragma are compiled for AVX2 and FMA, the rest of the build for the baseline x86-64 (as
// blade_row_avx2.cpp, and for the same reason).

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "sim_core/components/lattice_columns.h"

namespace evtol {

#if !defined(__x86_64__)
void add_lattice_columns_avx2(const double*, const double*, long, int, std::span<const int>, const double*, double*,
                              double*) noexcept {}
void subtract_product_6_avx2(const double*, long, int, int, const double*, long, double*, long) noexcept {}
#else

#pragma GCC push_options
#pragma GCC target("avx2,fma")

void add_lattice_columns_avx2(const double* w_n, const double* w_m, long ld, int rows, std::span<const int> columns,
                              const double* dgamma, double* v_n, double* v_m) noexcept {
  int i = 0;
  // Sixteen rows of both components in registers over all the columns, then the next sixteen.
  for (; i + 16 <= rows; i += 16) {
    __m256d n0 = _mm256_loadu_pd(v_n + i), n1 = _mm256_loadu_pd(v_n + i + 4);
    __m256d n2 = _mm256_loadu_pd(v_n + i + 8), n3 = _mm256_loadu_pd(v_n + i + 12);
    __m256d m0 = _mm256_loadu_pd(v_m + i), m1 = _mm256_loadu_pd(v_m + i + 4);
    __m256d m2 = _mm256_loadu_pd(v_m + i + 8), m3 = _mm256_loadu_pd(v_m + i + 12);
    for (const int j : columns) {
      const __m256d d = _mm256_broadcast_sd(dgamma + j);
      const double* cn = w_n + static_cast<long>(j) * ld + i;
      const double* cm = w_m + static_cast<long>(j) * ld + i;
      n0 = _mm256_fmadd_pd(_mm256_loadu_pd(cn), d, n0);
      n1 = _mm256_fmadd_pd(_mm256_loadu_pd(cn + 4), d, n1);
      n2 = _mm256_fmadd_pd(_mm256_loadu_pd(cn + 8), d, n2);
      n3 = _mm256_fmadd_pd(_mm256_loadu_pd(cn + 12), d, n3);
      m0 = _mm256_fmadd_pd(_mm256_loadu_pd(cm), d, m0);
      m1 = _mm256_fmadd_pd(_mm256_loadu_pd(cm + 4), d, m1);
      m2 = _mm256_fmadd_pd(_mm256_loadu_pd(cm + 8), d, m2);
      m3 = _mm256_fmadd_pd(_mm256_loadu_pd(cm + 12), d, m3);
    }
    _mm256_storeu_pd(v_n + i, n0);
    _mm256_storeu_pd(v_n + i + 4, n1);
    _mm256_storeu_pd(v_n + i + 8, n2);
    _mm256_storeu_pd(v_n + i + 12, n3);
    _mm256_storeu_pd(v_m + i, m0);
    _mm256_storeu_pd(v_m + i + 4, m1);
    _mm256_storeu_pd(v_m + i + 8, m2);
    _mm256_storeu_pd(v_m + i + 12, m3);
  }
  for (; i + 4 <= rows; i += 4) {
    __m256d n = _mm256_loadu_pd(v_n + i), m = _mm256_loadu_pd(v_m + i);
    for (const int j : columns) {
      const __m256d d = _mm256_broadcast_sd(dgamma + j);
      n = _mm256_fmadd_pd(_mm256_loadu_pd(w_n + static_cast<long>(j) * ld + i), d, n);
      m = _mm256_fmadd_pd(_mm256_loadu_pd(w_m + static_cast<long>(j) * ld + i), d, m);
    }
    _mm256_storeu_pd(v_n + i, n);
    _mm256_storeu_pd(v_m + i, m);
  }
  for (; i < rows; ++i) {
    double n = v_n[i], m = v_m[i];
    for (const int j : columns) {
      n = __builtin_fma(w_n[static_cast<long>(j) * ld + i], dgamma[j], n);
      m = __builtin_fma(w_m[static_cast<long>(j) * ld + i], dgamma[j], m);
    }
    v_n[i] = n;
    v_m[i] = m;
  }
}

void subtract_product_6_avx2(const double* a, long lda, int rows, int k, const double* z, long ldz, double* out,
                             long ldo) noexcept {
  int i = 0;
  for (; i + 8 <= rows; i += 8) {
    __m256d acc[6][2];
    for (int c = 0; c < 6; ++c) {
      acc[c][0] = _mm256_loadu_pd(out + c * ldo + i);
      acc[c][1] = _mm256_loadu_pd(out + c * ldo + i + 4);
    }
    for (int j = 0; j < k; ++j) {
      const double* col = a + static_cast<long>(j) * lda + i;
      const __m256d a0 = _mm256_loadu_pd(col), a1 = _mm256_loadu_pd(col + 4);
      for (int c = 0; c < 6; ++c) {
        const __m256d zc = _mm256_broadcast_sd(z + c * ldz + j);
        acc[c][0] = _mm256_fnmadd_pd(a0, zc, acc[c][0]);
        acc[c][1] = _mm256_fnmadd_pd(a1, zc, acc[c][1]);
      }
    }
    for (int c = 0; c < 6; ++c) {
      _mm256_storeu_pd(out + c * ldo + i, acc[c][0]);
      _mm256_storeu_pd(out + c * ldo + i + 4, acc[c][1]);
    }
  }
  for (; i < rows; ++i) {
    for (int c = 0; c < 6; ++c) {
      double s = out[c * ldo + i];
      for (int j = 0; j < k; ++j) s = __builtin_fma(-a[static_cast<long>(j) * lda + i], z[c * ldz + j], s);
      out[c * ldo + i] = s;
    }
  }
}

#pragma GCC pop_options
#endif  // __x86_64__

}  // namespace evtol
