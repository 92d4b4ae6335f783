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
void kutta_joukowski_avx2(const BoundVortexArrays&, int, const double*, const double*, double, const double*,
                          const double*, const double*, const double*, const double*, double*, double*,
                          double*) noexcept {}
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

namespace {

// Four Vec3s as stored (x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3) to their components.
inline void vec3s_to_components(const double* p, __m256d& x, __m256d& y, __m256d& z) {
  const __m256d l0 = _mm256_loadu_pd(p), l1 = _mm256_loadu_pd(p + 4), l2 = _mm256_loadu_pd(p + 8);
  x = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(l0, l1, 0b0100), l2, 0b0010), 0x6C);
  y = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(l0, l1, 0b1001), l2, 0b0100), 0xB1);
  z = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(l0, l1, 0b0010), l2, 0b1001), 0xC6);
}

// The inverse: components to four Vec3s as stored.
inline void components_to_vec3s(__m256d x, __m256d y, __m256d z, double* p) {
  const __m256d bx = _mm256_permute4x64_pd(x, 0x6C), dy = _mm256_permute4x64_pd(y, 0xB1);
  const __m256d fz = _mm256_permute4x64_pd(z, 0xC6);
  _mm256_storeu_pd(p, _mm256_blend_pd(_mm256_blend_pd(bx, dy, 0b0010), fz, 0b0100));
  _mm256_storeu_pd(p + 4, _mm256_blend_pd(_mm256_blend_pd(dy, fz, 0b0010), bx, 0b0100));
  _mm256_storeu_pd(p + 8, _mm256_blend_pd(_mm256_blend_pd(fz, bx, 0b0010), dy, 0b0100));
}

inline double sum_lanes(__m256d v) {
  const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

}  // namespace

void kutta_joukowski_avx2(const BoundVortexArrays& b, int n, const double* u0, const double* omega, double rho,
                          const double* gamma, const double* v_n, const double* v_m, const double* live,
                          const double* u_ext, double* panel_force, double* force, double* moment) noexcept {
  const __m256d u0x = _mm256_set1_pd(u0[0]), u0y = _mm256_set1_pd(u0[1]), u0z = _mm256_set1_pd(u0[2]);
  const __m256d wx = _mm256_set1_pd(omega[0]), wy = _mm256_set1_pd(omega[1]), wz = _mm256_set1_pd(omega[2]);
  const __m256d rho_v = _mm256_set1_pd(rho), zero = _mm256_setzero_pd();
  __m256d sfx = zero, sfy = zero, sfz = zero, smx = zero, smy = zero, smz = zero;
  // Four panels from i: their per-panel values from g, vn, vm, lv, ext (n values each, or
  // stack copies for the last, part-filled four), the force to out.
  const auto four = [&](int i, const double* g, const double* vn, const double* vm, const double* lv,
                        const double* ext, double* out) {
    const __m256d mx = _mm256_loadu_pd(b.mx + i), my = _mm256_loadu_pd(b.my + i), mz = _mm256_loadu_pd(b.mz + i);
    // u0 - omega x m
    __m256d vx = _mm256_sub_pd(u0x, _mm256_fmsub_pd(wy, mz, _mm256_mul_pd(wz, my)));
    __m256d vy = _mm256_sub_pd(u0y, _mm256_fmsub_pd(wz, mx, _mm256_mul_pd(wx, mz)));
    __m256d vz = _mm256_sub_pd(u0z, _mm256_fmsub_pd(wx, my, _mm256_mul_pd(wy, mx)));
    if (ext != nullptr) {
      __m256d ex, ey, ez;
      vec3s_to_components(ext, ex, ey, ez);
      vx = _mm256_add_pd(vx, ex);
      vy = _mm256_add_pd(vy, ey);
      vz = _mm256_add_pd(vz, ez);
    }
    const __m256d an = _mm256_loadu_pd(vn), am = _mm256_loadu_pd(vm);
    vx = _mm256_fmadd_pd(am, _mm256_loadu_pd(b.dx + i), _mm256_fmadd_pd(an, _mm256_loadu_pd(b.nx + i), vx));
    vy = _mm256_fmadd_pd(am, _mm256_loadu_pd(b.dy + i), _mm256_fmadd_pd(an, _mm256_loadu_pd(b.ny + i), vy));
    vz = _mm256_fmadd_pd(am, _mm256_loadu_pd(b.dz + i), _mm256_fmadd_pd(an, _mm256_loadu_pd(b.nz + i), vz));
    const __m256d lx = _mm256_loadu_pd(b.lx + i), ly = _mm256_loadu_pd(b.ly + i), lz = _mm256_loadu_pd(b.lz + i);
    // (rho gamma) (v x l), exactly zero where the panel's strip is out of the lattice
    const __m256d on = _mm256_cmp_pd(_mm256_loadu_pd(lv), zero, _CMP_NEQ_UQ);
    const __m256d s = _mm256_mul_pd(rho_v, _mm256_loadu_pd(g));
    const __m256d fx = _mm256_and_pd(on, _mm256_mul_pd(s, _mm256_fmsub_pd(vy, lz, _mm256_mul_pd(vz, ly))));
    const __m256d fy = _mm256_and_pd(on, _mm256_mul_pd(s, _mm256_fmsub_pd(vz, lx, _mm256_mul_pd(vx, lz))));
    const __m256d fz = _mm256_and_pd(on, _mm256_mul_pd(s, _mm256_fmsub_pd(vx, ly, _mm256_mul_pd(vy, lx))));
    components_to_vec3s(fx, fy, fz, out);
    sfx = _mm256_add_pd(sfx, fx);
    sfy = _mm256_add_pd(sfy, fy);
    sfz = _mm256_add_pd(sfz, fz);
    smx = _mm256_add_pd(smx, _mm256_fmsub_pd(my, fz, _mm256_mul_pd(mz, fy)));
    smy = _mm256_add_pd(smy, _mm256_fmsub_pd(mz, fx, _mm256_mul_pd(mx, fz)));
    smz = _mm256_add_pd(smz, _mm256_fmsub_pd(mx, fy, _mm256_mul_pd(my, fx)));
  };
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    four(i, gamma + i, v_n + i, v_m + i, live + i, u_ext != nullptr ? u_ext + 3 * i : nullptr, panel_force + 3 * i);
  }
  if (i < n) {  // the last panels, through zero-padded copies
    const int rest = n - i;
    alignas(32) double g[4] = {}, vn[4] = {}, vm[4] = {}, lv[4] = {}, ext[12] = {}, out[12];
    for (int r = 0; r < rest; ++r) {
      g[r] = gamma[i + r];
      vn[r] = v_n[i + r];
      vm[r] = v_m[i + r];
      lv[r] = live[i + r];
      for (int c = 0; c < 3 && u_ext != nullptr; ++c) ext[3 * r + c] = u_ext[3 * (i + r) + c];
    }
    four(i, g, vn, vm, lv, u_ext != nullptr ? ext : nullptr, out);
    for (int r = 0; r < 3 * rest; ++r) panel_force[3 * i + r] = out[r];
  }
  force[0] = sum_lanes(sfx);
  force[1] = sum_lanes(sfy);
  force[2] = sum_lanes(sfz);
  moment[0] = sum_lanes(smx);
  moment[1] = sum_lanes(smy);
  moment[2] = sum_lanes(smz);
}

#pragma GCC pop_options
#endif  // __x86_64__

}  // namespace evtol
