// The lattice's dense products in AVX2 (lattice_columns.h). The functions below the target
// pragma are compiled for AVX2 and FMA, the rest of the build for the baseline x86-64 (as
// blade_row_avx2.cpp, and for the same reason).

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "sim_core/components/lattice_columns.h"

#include <cmath>
#include <utility>

namespace evtol {

#if !defined(__x86_64__)
void add_lattice_columns_avx2(const double*, const double*, long, int, std::span<const int>, const double*, double*,
                              double*) noexcept {}
void subtract_product_6_avx2(const double*, long, int, int, const double*, long, double*, long) noexcept {}
void add_columns_avx2(const double*, long, int, std::span<const int>, const double*, double*) noexcept {}
bool lu_factor_avx2(double*, long, int, int*) noexcept { return false; }
void semi_infinite_lines_avx2(const double*, const double*, const double*, int, const double*, const double*,
                              const double*, const double*, int, double, double, double, double, double*, double*,
                              double*) noexcept {}
void lu_solve_avx2(const double*, long, int, const int*, double*, long, int) noexcept {}
#else

#pragma GCC push_options
#pragma GCC target("avx2,fma")

void add_columns_avx2(const double* a, long ld, int rows, std::span<const int> columns, const double* x,
                      double* y) noexcept {
  int i = 0;
  for (; i + 16 <= rows; i += 16) {
    __m256d y0 = _mm256_loadu_pd(y + i), y1 = _mm256_loadu_pd(y + i + 4);
    __m256d y2 = _mm256_loadu_pd(y + i + 8), y3 = _mm256_loadu_pd(y + i + 12);
    for (const int j : columns) {
      const __m256d d = _mm256_broadcast_sd(x + j);
      const double* c = a + static_cast<long>(j) * ld + i;
      y0 = _mm256_fmadd_pd(_mm256_loadu_pd(c), d, y0);
      y1 = _mm256_fmadd_pd(_mm256_loadu_pd(c + 4), d, y1);
      y2 = _mm256_fmadd_pd(_mm256_loadu_pd(c + 8), d, y2);
      y3 = _mm256_fmadd_pd(_mm256_loadu_pd(c + 12), d, y3);
    }
    _mm256_storeu_pd(y + i, y0);
    _mm256_storeu_pd(y + i + 4, y1);
    _mm256_storeu_pd(y + i + 8, y2);
    _mm256_storeu_pd(y + i + 12, y3);
  }
  for (; i + 4 <= rows; i += 4) {
    __m256d v = _mm256_loadu_pd(y + i);
    for (const int j : columns) {
      v = _mm256_fmadd_pd(_mm256_loadu_pd(a + static_cast<long>(j) * ld + i), _mm256_broadcast_sd(x + j), v);
    }
    _mm256_storeu_pd(y + i, v);
  }
  for (; i < rows; ++i) {
    double v = y[i];
    for (const int j : columns) v = __builtin_fma(a[static_cast<long>(j) * ld + i], x[j], v);
    y[i] = v;
  }
}

// Each component through the one-matrix form: the same sums, in the same order, as one pass
// over both would form.
void add_lattice_columns_avx2(const double* w_n, const double* w_m, long ld, int rows, std::span<const int> columns,
                              const double* dgamma, double* v_n, double* v_m) noexcept {
  add_columns_avx2(w_n, ld, rows, columns, dgamma, v_n);
  add_columns_avx2(w_m, ld, rows, columns, dgamma, v_m);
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

namespace {

// y[0..n) -= x[0..n) f, four at a time, the tail by scalar fused multiply-adds.
inline void axpy_minus(double* y, const double* x, double f, int n) {
  const __m256d vf = _mm256_set1_pd(f);
  int i = 0;
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(y + i, _mm256_fnmadd_pd(_mm256_loadu_pd(x + i), vf, _mm256_loadu_pd(y + i)));
  for (; i < n; ++i) y[i] = __builtin_fma(-x[i], f, y[i]);
}

}  // namespace

bool lu_factor_avx2(double* c, long ldc, int k, int* pivots) noexcept {
  bool regular = true;
  for (int j = 0; j < k; ++j) {
    double* col = c + static_cast<long>(j) * ldc;
    int p = j;
    double biggest = std::abs(col[j]);
    for (int i = j + 1; i < k; ++i) {
      if (std::abs(col[i]) > biggest) {
        biggest = std::abs(col[i]);
        p = i;
      }
    }
    pivots[j] = p;
    if (biggest == 0.0) {  // as LAPACK's getrf: go on, U(j, j) = 0 (a solve then divides by it)
      regular = false;
      continue;
    }
    if (p != j) {
      for (int q = 0; q < k; ++q) std::swap(c[static_cast<long>(q) * ldc + j], c[static_cast<long>(q) * ldc + p]);
    }
    // The multipliers: the column below the pivot divided by it.
    const int below = k - j - 1;
    const __m256d pivot = _mm256_set1_pd(col[j]);
    int i = 0;
    for (; i + 4 <= below; i += 4) {
      _mm256_storeu_pd(col + j + 1 + i, _mm256_div_pd(_mm256_loadu_pd(col + j + 1 + i), pivot));
    }
    for (; i < below; ++i) col[j + 1 + i] /= col[j];
    // The trailing columns: a(i, q) -= l(i, j) u(j, q).
    for (int q = j + 1; q < k; ++q) {
      double* cq = c + static_cast<long>(q) * ldc;
      axpy_minus(cq + j + 1, col + j + 1, cq[j], below);
    }
  }
  return regular;
}

void lu_solve_avx2(const double* lu, long ldlu, int k, const int* pivots, double* b, long ldb, int m) noexcept {
  for (int r = 0; r < m; ++r) {
    double* x = b + static_cast<long>(r) * ldb;
    for (int j = 0; j < k; ++j) {
      if (pivots[j] != j) std::swap(x[j], x[pivots[j]]);
    }
    for (int j = 0; j < k; ++j) axpy_minus(x + j + 1, lu + static_cast<long>(j) * ldlu + j + 1, x[j], k - j - 1);
    for (int j = k - 1; j >= 0; --j) {
      const double* uj = lu + static_cast<long>(j) * ldlu;
      x[j] /= uj[j];
      axpy_minus(x, uj, x[j], j);
    }
  }
}

void semi_infinite_lines_avx2(const double* tx, const double* ty, const double* tz, int targets, const double* px,
                              const double* py, const double* pz, const double* strength, int lines, double ux,
                              double uy, double uz, double core2, double* vx, double* vy, double* vz) noexcept {
  const __m256d u_x = _mm256_set1_pd(ux), u_y = _mm256_set1_pd(uy), u_z = _mm256_set1_pd(uz);
  const __m256d core = _mm256_set1_pd(core2);
  constexpr double kInv4Pi = 0.25 / 3.14159265358979323846;
  for (int t = 0; t < targets; t += 4) {
    const __m256d qx = _mm256_loadu_pd(tx + t), qy = _mm256_loadu_pd(ty + t), qz = _mm256_loadu_pd(tz + t);
    __m256d sx = _mm256_setzero_pd(), sy = _mm256_setzero_pd(), sz = _mm256_setzero_pd();
    for (int i = 0; i < lines; ++i) {
      const __m256d rx = _mm256_sub_pd(qx, _mm256_broadcast_sd(px + i));
      const __m256d ry = _mm256_sub_pd(qy, _mm256_broadcast_sd(py + i));
      const __m256d rz = _mm256_sub_pd(qz, _mm256_broadcast_sd(pz + i));
      const __m256d n = _mm256_sqrt_pd(_mm256_fmadd_pd(rx, rx, _mm256_fmadd_pd(ry, ry, _mm256_mul_pd(rz, rz))));
      const __m256d ur = _mm256_fmadd_pd(u_x, rx, _mm256_fmadd_pd(u_y, ry, _mm256_mul_pd(u_z, rz)));
      const __m256d den = _mm256_mul_pd(n, _mm256_sub_pd(n, ur));
      // Not below the core (a NaN passes, as the scalar test lets it).
      const __m256d keep = _mm256_cmp_pd(den, core, _CMP_NLT_UQ);
      const __m256d f = _mm256_and_pd(keep, _mm256_div_pd(_mm256_set1_pd(strength[i] * kInv4Pi), den));
      sx = _mm256_fmadd_pd(f, _mm256_fmsub_pd(u_y, rz, _mm256_mul_pd(u_z, ry)), sx);
      sy = _mm256_fmadd_pd(f, _mm256_fmsub_pd(u_z, rx, _mm256_mul_pd(u_x, rz)), sy);
      sz = _mm256_fmadd_pd(f, _mm256_fmsub_pd(u_x, ry, _mm256_mul_pd(u_y, rx)), sz);
    }
    _mm256_storeu_pd(vx + t, sx);
    _mm256_storeu_pd(vy + t, sy);
    _mm256_storeu_pd(vz + t, sz);
  }
}

#pragma GCC pop_options
#endif  // __x86_64__

}  // namespace evtol
