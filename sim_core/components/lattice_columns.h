#pragma once
// The lattice's dense work in AVX2 (VortexLattice::evaluate and ground_image_velocities,
// vortex_lattice.h): column products, the capacitance's LU, the ground image's lines, the
// Kutta-Joukowski loads.
//
// The stalled-strip correction: what the circulations the section correction scaled change in
// the two induced-velocity components at a run of panels,
//   v_n[i] += sum_j W_n(r0 + i, j) dgamma_j,   v_m[i] += sum_j W_m(r0 + i, j) dgamma_j,
// over the scaled panels j only (dgamma is zero elsewhere), sixteen rows per pass with fused
// multiply-adds. The Eigen products (the scalar path, the fallback where the CPU has no AVX2
// and FMA) sum the same terms in another order and with separate roundings, so the two differ
// by rounding (tests/unit/lattice_columns_test.cpp states the bound); each is bit for bit the
// same from run to run.

#include <span>

namespace evtol {

// w_n, w_m: column-major with leading dimension ld, already offset to the run's first row.
// Only called where cpu_has_avx2_fma() (never off x86-64).
void add_lattice_columns_avx2(const double* w_n, const double* w_m, long ld, int rows, std::span<const int> columns,
                              const double* dgamma, double* v_n, double* v_m) noexcept;

// The same over one matrix: y[i] += sum_j a(i, j) x_j for the listed columns j, sixteen rows
// per pass. The lattice's other column products use it where AVX2 is on: the external field's
// part (A0^-1 r_ext over the panels the field reaches, B_S y_ext) and, at every evaluation,
// the q-parts (P6 q and its deflected form, n x 6; W_n and W_m's through the two-matrix form).
void add_columns_avx2(const double* a, long ld, int rows, std::span<const int> columns, const double* x,
                      double* y) noexcept;

// The deflection update (once per change of the controls): out -= a z for a (rows x k) and z
// (k x 6), out (rows x 6), all column-major with leading dimensions lda, ldz, ldo; eight rows
// by six columns in registers over the k terms, fused multiply-adds. Eigen's product (the
// scalar path) sums in blocks, so the two differ by rounding.
void subtract_product_6_avx2(const double* a, long lda, int rows, int k, const double* z, long ldz, double* out,
                             long ldo) noexcept;

// The wing's ground image (VortexLattice::ground_image_velocities): at each of `targets`
// points (tx, ty, tz; read in blocks of four, so the arrays hold a multiple of four), the
// velocity of `lines` semi-infinite vortex lines from (px, py, pz)_i along the unit (ux, uy, uz)
// with circulation strength_i,
//   v = sum_i strength_i (u x r) / (4 pi |r| (|r| - u . r)),  r = target - p_i,
// a line's term zero where |r| (|r| - u . r) < core2 (on the line or its extension; a NaN
// stays, as in the scalar semi_infinite). Writes v to (vx, vy, vz), also in blocks of four.
// The lines' terms are summed in order, each with other roundings than the scalar loop's.
void semi_infinite_lines_avx2(const double* tx, const double* ty, const double* tz, int targets, const double* px,
                              const double* py, const double* pz, const double* strength, int lines, double ux,
                              double uy, double uz, double core2, double* vx, double* vy, double* vz) noexcept;

// The deflection update's capacitance matrix, C = diag(cos d) + diag(sin d) G (k x k, k the
// control panels; vortex_lattice.h): LU with partial pivoting, P C = L U, right-looking
// (column by column: the pivot of largest magnitude, the first of equals as in Eigen's
// PartialPivLU, its row swapped whole, the column below it divided by it, the trailing
// columns updated with fused multiply-adds four rows at a time). In place in the
// column-major c (leading dimension ldc): L below the diagonal (unit diagonal not stored),
// U on and above; pivots[j] is the row swapped with row j at step j. Returns false where a
// pivot is zero (C singular): the factorisation goes on past it, as LAPACK's getrf does, and a
// solve gives non-finite values, as Eigen's does. Eigen's blocked LU forms the same
// factors with other roundings (tests/unit/lattice_columns_test.cpp states the bound).
bool lu_factor_avx2(double* c, long ldc, int k, int* pivots) noexcept;

// Solves C x = b in place for the m columns of b (column-major, leading dimension ldb) with
// lu_factor_avx2's factors: the row swaps, then L y = P b forward and U x = y backward, each
// column by column with fused multiply-adds.
void lu_solve_avx2(const double* lu, long ldlu, int k, const int* pivots, double* b, long ldb, int m) noexcept;

// The panels' bound vortices by component, each array padded to a multiple of four (the
// padding zero; any alignment): midpoints m, vectors l = b - a, normals n and their rates d
// (vortex_lattice.h).
struct BoundVortexArrays {
  const double *mx, *my, *mz, *lx, *ly, *lz, *nx, *ny, *nz, *dx, *dy, *dz;
};

// The Kutta-Joukowski loads (VortexLattice::evaluate), four panels at a time: at panel i with
// live[i] != 0,
//   v = (u0 - omega x m) + u_ext + v_n n + v_m d,   f = (rho gamma) (v x l),
// u_ext the external velocity (x, y, z per panel, as Vec3s are stored; or null); f written to
// panel_force (x, y, z per panel; zero where live[i] is 0), summed into force and, as m x f,
// into moment (force and moment are set, not added to). gamma, v_n, v_m and live hold n
// values. The scalar loop's terms, in other roundings (fused multiply-adds, the sums four
// ways, then across).
void kutta_joukowski_avx2(const BoundVortexArrays& b, int n, const double* u0, const double* omega, double rho,
                          const double* gamma, const double* v_n, const double* v_m, const double* live,
                          const double* u_ext, double* panel_force, double* force, double* moment) noexcept;

}  // namespace evtol
