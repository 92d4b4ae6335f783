// The lattice's products in AVX2 (sim_core/components/lattice_columns.h: the stalled-strip
// correction's and the deflection update's, the capacitance's LU, the Kutta-Joukowski loads)
// against Eigen's (the scalar path): each product alone against a long-double sum, the LU
// against Eigen's, and the paper's wing and V-tail in stalled states with controls deflected,
// loads within 1e-12 of their scale, and bit for bit the same from run to run.

#include "sim_core/components/lattice_columns.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "sim_core/components/vortex_lattice.h"
#include "sim_core/config/lifting_surface_config.h"
#include "sim_core/math/cpu_features.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

TEST(LatticeColumns, EachRowIsTheSumOverTheScaledColumnsWithinItsRounding) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const long ld = 41;
  std::vector<double> w_n(static_cast<std::size_t>(ld * ld)), w_m(w_n.size()), dgamma(static_cast<std::size_t>(ld));
  for (double& x : w_n) x = u(rng);
  for (double& x : w_m) x = u(rng);
  for (double& x : dgamma) x = u(rng);
  // Every row count through the 16-, 4- and 1-row passes, from a row offset, over an
  // unordered subset of the columns and over none.
  std::vector<int> all(static_cast<std::size_t>(ld));
  for (int j = 0; j < ld; ++j) all[static_cast<std::size_t>(j)] = j;
  const std::vector<int> subset = {3, 0, 17, 40, 8, 9, 25};
  for (const std::vector<int>* cols : {&subset, static_cast<const std::vector<int>*>(&all)}) {
    for (int rows = 0; rows <= 37; ++rows) {
      const int r0 = 2;
      std::vector<double> v_n(static_cast<std::size_t>(rows), 0.5), v_m(static_cast<std::size_t>(rows), -0.25);
      add_lattice_columns_avx2(w_n.data() + r0, w_m.data() + r0, ld, rows, *cols, dgamma.data(), v_n.data(),
                               v_m.data());
      // The one-matrix form sums each row in the same order: the same bits.
      std::vector<double> y(static_cast<std::size_t>(rows), 0.5);
      add_columns_avx2(w_n.data() + r0, ld, rows, *cols, dgamma.data(), y.data());
      EXPECT_EQ(y, v_n) << rows;
      for (int i = 0; i < rows; ++i) {
        long double ref_n = 0.5L, ref_m = -0.25L, abs_n = 0.5L, abs_m = 0.25L;
        for (const int j : *cols) {
          const std::size_t at = static_cast<std::size_t>(j * ld + r0 + i);
          const long double t_n = static_cast<long double>(w_n[at]) * dgamma[static_cast<std::size_t>(j)];
          const long double t_m = static_cast<long double>(w_m[at]) * dgamma[static_cast<std::size_t>(j)];
          ref_n += t_n;
          ref_m += t_m;
          abs_n += std::abs(t_n);
          abs_m += std::abs(t_m);
        }
        // Fused multiply-adds: one rounding (half an ulp, 1.1e-16 relative) per column.
        const double per_term = 1.2e-16 * static_cast<double>(cols->size() + 1);
        EXPECT_NEAR(v_n[static_cast<std::size_t>(i)], static_cast<double>(ref_n), static_cast<double>(abs_n) * per_term)
            << rows << " " << i;
        EXPECT_NEAR(v_m[static_cast<std::size_t>(i)], static_cast<double>(ref_m), static_cast<double>(abs_m) * per_term)
            << rows << " " << i;
      }
    }
  }
  std::vector<double> v_n(4, 1.0), v_m(4, 2.0);
  add_lattice_columns_avx2(w_n.data(), w_m.data(), ld, 4, {}, dgamma.data(), v_n.data(), v_m.data());
  EXPECT_EQ(v_n, std::vector<double>(4, 1.0));
  EXPECT_EQ(v_m, std::vector<double>(4, 2.0));
}

TEST(LatticeColumns, TheDeflectionUpdatesProductIsTheSumWithinItsRounding) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int k : {0, 1, 5, 13}) {
    for (int rows = 0; rows <= 21; ++rows) {
      const long lda = rows + 3, ldz = k + 2, ldo = rows + 1;
      std::vector<double> a(static_cast<std::size_t>(lda * std::max(k, 1))), z(static_cast<std::size_t>(ldz * 6)),
          out(static_cast<std::size_t>(ldo * 6));
      for (double& x : a) x = u(rng);
      for (double& x : z) x = u(rng);
      for (double& x : out) x = u(rng);
      const std::vector<double> before = out;
      subtract_product_6_avx2(a.data(), lda, rows, k, z.data(), ldz, out.data(), ldo);
      for (int c = 0; c < 6; ++c) {
        for (int i = 0; i < rows; ++i) {
          long double ref = before[static_cast<std::size_t>(c * ldo + i)], abs_sum = std::abs(ref);
          for (int j = 0; j < k; ++j) {
            const long double t = static_cast<long double>(a[static_cast<std::size_t>(j * lda + i)]) *
                                  z[static_cast<std::size_t>(c * ldz + j)];
            ref -= t;
            abs_sum += std::abs(t);
          }
          EXPECT_NEAR(out[static_cast<std::size_t>(c * ldo + i)], static_cast<double>(ref),
                      static_cast<double>(abs_sum) * 1.2e-16 * (k + 1))
              << "k " << k << " rows " << rows << " (" << i << ", " << c << ")";
        }
        // Rows past `rows` are not touched.
        for (long i = rows; i < ldo; ++i) {
          EXPECT_EQ(out[static_cast<std::size_t>(c * ldo + i)], before[static_cast<std::size_t>(c * ldo + i)]);
        }
      }
    }
  }
}

TEST(LatticeColumns, TheCapacitancesLuSolvesAsEigensWithinItsRounding) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Matrices as the capacitance is, diag(cos d) + diag(sin d) G, and ones that need row swaps
  // at every step (a small diagonal under large off-diagonal terms); every size through the
  // four-row passes and their tails, k 0..41, seven right-hand sides as the update has.
  for (const bool swaps : {false, true}) {
    for (int k = 0; k <= 41; ++k) {
      const long ld = k + 3;  // a leading dimension larger than k
      Eigen::MatrixXd c(k, k);
      for (int r = 0; r < k; ++r) {
        const double d = 0.4 * u(rng), g_scale = swaps ? 5.0 : 0.8;
        for (int q = 0; q < k; ++q) c(r, q) = std::sin(d) * g_scale * u(rng) + (r == q ? (swaps ? 1e-3 : std::cos(d)) : 0.0);
      }
      const int m = 7;
      Eigen::MatrixXd b = Eigen::MatrixXd::NullaryExpr(k, m, [&] { return u(rng); });
      std::vector<double> lu(static_cast<std::size_t>(ld * std::max(k, 1)), 0.0), x(static_cast<std::size_t>(ld * m), 0.0);
      for (int q = 0; q < k; ++q) {
        for (int r = 0; r < k; ++r) lu[static_cast<std::size_t>(q * ld + r)] = c(r, q);
      }
      for (int q = 0; q < m; ++q) {
        for (int r = 0; r < k; ++r) x[static_cast<std::size_t>(q * ld + r)] = b(r, q);
      }
      std::vector<int> pivots(static_cast<std::size_t>(k), -1);
      ASSERT_TRUE(lu_factor_avx2(lu.data(), ld, k, pivots.data())) << k;
      lu_solve_avx2(lu.data(), ld, k, pivots.data(), x.data(), ld, m);
      if (k == 0) continue;
      const Eigen::PartialPivLU<Eigen::MatrixXd> eigen(c);
      const Eigen::MatrixXd x_e = eigen.solve(b);
      // The same pivots as Eigen's: (P C)'s row r is C's row of_row[r].
      std::vector<int> of_row(static_cast<std::size_t>(k));
      for (int r = 0; r < k; ++r) of_row[static_cast<std::size_t>(r)] = r;
      for (int j = 0; j < k; ++j) std::swap(of_row[static_cast<std::size_t>(j)], of_row[static_cast<std::size_t>(pivots[static_cast<std::size_t>(j)])]);
      Eigen::MatrixXd p = Eigen::MatrixXd::Zero(k, k);
      for (int r = 0; r < k; ++r) p(r, of_row[static_cast<std::size_t>(r)]) = 1.0;
      EXPECT_EQ(p, eigen.permutationP().toDenseMatrix().cast<double>()) << k << (swaps ? " swaps" : "");
      // Backward stable as partial pivoting is: the residual within k ulps of |C| |x|, and the
      // solution within the condition number's reach of Eigen's.
      const double cond = c.norm() * c.inverse().norm();
      for (int q = 0; q < m; ++q) {
        Eigen::VectorXd xq(k);
        for (int r = 0; r < k; ++r) xq[r] = x[static_cast<std::size_t>(q * ld + r)];
        const double scale = (c.cwiseAbs() * xq.cwiseAbs()).maxCoeff() + b.col(q).cwiseAbs().maxCoeff();
        EXPECT_LE((c * xq - b.col(q)).cwiseAbs().maxCoeff(), 4.0 * k * 1.1e-16 * scale) << k << " " << q;
        EXPECT_LE((xq - x_e.col(q)).cwiseAbs().maxCoeff(), 8.0 * k * 1.1e-16 * cond * x_e.col(q).cwiseAbs().maxCoeff())
            << k << " " << q;
      }
      // The padding below each column is untouched.
      for (int q = 0; q < m; ++q) {
        for (long r = k; r < ld; ++r) EXPECT_EQ(x[static_cast<std::size_t>(q * ld + r)], 0.0);
      }
    }
  }
  // A singular matrix is reported, and the factorisation goes on past it.
  std::vector<double> singular = {1.0, 2.0, 2.0, 4.0};
  std::vector<int> pivots(2);
  EXPECT_FALSE(lu_factor_avx2(singular.data(), 2, 2, pivots.data()));
}

// The paper's wing and V-tail, on the AVX2 path or Eigen's and the scalar loops.
VortexLattice columns_test_paper_lattice(bool avx2) {
  VortexLattice vl(load_lifting_surfaces_file(std::string(EVTOL_SOURCE_DIR) + "/config/wings/paper_wing_vtail.yaml"));
  vl.use_avx2_products(avx2);
  return vl;
}

struct WingState {
  const char* name;
  Vec3 air_mps, omega_radps;
  double deflection_rad[4];
  bool external;
};

// States with strips past the section's stall (scaled) and still under weight 1 (their
// lattice force formed): a slow wing at high angles, a rolling and yawing one, deflected
// controls, a slipstream-like external field over part of the span.
const WingState kStates[] = {
    {"alpha 10 deg, 30 m/s", -30.0 * Vec3(std::cos(0.175), 0.0, std::sin(0.175)), Vec3::Zero(), {0, 0, 0, 0}, false},
    {"alpha 12 deg, controls", -25.0 * Vec3(std::cos(0.21), 0.0, std::sin(0.21)), Vec3::Zero(), {0.2, -0.2, 0.1, 0.1},
     false},
    {"alpha 9 deg, rolling, sideslip", Vec3(-35.0, -3.0, -5.5), Vec3(0.4, 0.1, -0.2), {0.1, 0.0, -0.15, 0.05}, false},
    {"alpha 11 deg, external field", -28.0 * Vec3(std::cos(0.19), 0.0, std::sin(0.19)), Vec3(0.0, 0.05, 0.0),
     {0.05, 0.05, 0.0, 0.0}, true},
};

TEST(LatticeColumns, ThePaperWingsLoadsMatchTheEigenProductsInStalledStates) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  const VortexLattice avx2 = columns_test_paper_lattice(true), eigen = columns_test_paper_lattice(false);
  ASSERT_EQ(avx2.control_count(), 4);
  const int n = avx2.panel_count();
  std::vector<Vec3> external(static_cast<std::size_t>(n), Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    const Vec3& p = avx2.panels()[static_cast<std::size_t>(i)].control_point;
    if (std::abs(p.y()) > 1.0 && std::abs(p.y()) < 3.0) external[static_cast<std::size_t>(i)] = Vec3(-8.0, 0.0, 1.5);
  }
  int stalled_states = 0;
  for (const WingState& s : kStates) {
    VortexLatticeInput in;
    in.vel_air_body_mps = s.air_mps;
    in.omega_body_radps = s.omega_radps;
    in.density_kgpm3 = 1.225;
    in.deflection_rad = s.deflection_rad;
    if (s.external) in.vel_external_body_mps = external;
    auto ws_a = avx2.make_workspace(), ws_e = eigen.make_workspace();
    auto out_a = avx2.make_output(), out_e = eigen.make_output();
    avx2.evaluate(in, ws_a, out_a);
    eigen.evaluate(in, ws_e, out_e);
    // The deflection update's products reach the circulations, by rounding.
    EXPECT_LE((out_a.gamma - out_e.gamma).cwiseAbs().maxCoeff(), 1e-13 * out_e.gamma.cwiseAbs().maxCoeff()) << s.name;
    int scaled = 0, lattice_strips = 0;
    for (std::size_t si = 0; si < avx2.strips().size(); ++si) {
      const VortexStrip& st = avx2.strips()[si];
      double sum = 0.0;
      for (int q = 0; q < st.panel_count; ++q) sum += out_a.gamma[st.first_panel + q];
      if (ws_a.strip_flow[si].weight < 1.0) ++lattice_strips;
      const double speed = ws_a.strip_flow[si].u_full.norm();
      const double cl_pot = 2.0 * sum / (speed * st.chord_m);
      if (std::abs(cl_pot - 2.0 * kPi * out_a.strip_alpha_e_rad[si]) > 1e-9 * std::abs(cl_pot)) ++scaled;
    }
    const double q_s = 0.5 * 1.225 * s.air_mps.squaredNorm() * 12.0;  // dynamic pressure x (wing + tail) area
    const double scale = std::max(q_s, out_e.force_body_n.norm());
    EXPECT_NEAR((out_a.force_body_n - out_e.force_body_n).norm(), 0.0, 1e-12 * scale) << s.name;
    EXPECT_NEAR((out_a.moment_body_nm - out_e.moment_body_nm).norm(), 0.0, 1e-12 * scale * 10.0) << s.name;
    double panel_diff = 0.0;
    for (int i = 0; i < n; ++i) {
      panel_diff = std::max(panel_diff, (out_a.panel_force_body_n[static_cast<std::size_t>(i)] -
                                         out_e.panel_force_body_n[static_cast<std::size_t>(i)]).norm());
    }
    EXPECT_LT(panel_diff, 1e-12 * scale) << s.name;
    std::printf("%s: %d strips scaled, %d in the lattice; force %.1f N, |AVX2 - Eigen| %.2e N\n", s.name, scaled,
                lattice_strips, out_e.force_body_n.norm(), (out_a.force_body_n - out_e.force_body_n).norm());
    if (scaled > 0 && lattice_strips > 0) ++stalled_states;

    // One lattice switched between the paths, one workspace: each evaluation is its path's
    // (the kept factors are the path's own).
    VortexLattice both = avx2;
    auto ws_s = both.make_workspace();
    auto out_s = both.make_output();
    both.evaluate(in, ws_s, out_s);
    both.use_avx2_products(false);
    both.evaluate(in, ws_s, out_s);
    EXPECT_EQ(out_s.force_body_n, out_e.force_body_n) << s.name;
    both.use_avx2_products(true);
    both.evaluate(in, ws_s, out_s);
    EXPECT_EQ(out_s.force_body_n, out_a.force_body_n) << s.name;

    // The same evaluation again: the same bits.
    auto ws_b = avx2.make_workspace();
    auto out_b = avx2.make_output();
    avx2.evaluate(in, ws_b, out_b);
    EXPECT_EQ(out_b.force_body_n, out_a.force_body_n) << s.name;
    EXPECT_EQ(out_b.moment_body_nm, out_a.moment_body_nm) << s.name;
  }
  // The states do exercise the products.
  EXPECT_EQ(stalled_states, 4);
}

// The kernel alone against the formula in long double, n = 0 to 9 (every tail), random
// panels, some not live with NaNs in their inputs (their force exactly zero), with and
// without an external velocity.
TEST(LatticeColumns, TheKuttaJoukowskiKernelIsTheFormulaAtEveryTail) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int n = 0; n <= 9; ++n) {
    for (const bool with_ext : {false, true}) {
      const int padded = (n + 3) / 4 * 4;
      std::vector<double> comp[12];
      for (auto& c : comp) {
        c.assign(static_cast<std::size_t>(padded), 0.0);
        for (int i = 0; i < n; ++i) c[static_cast<std::size_t>(i)] = 2.0 * u(rng);
      }
      std::vector<double> gamma(n), v_n(n), v_m(n), live(n), ext(3 * static_cast<std::size_t>(n)), force(3 * n);
      for (int i = 0; i < n; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        live[iu] = u(rng) > -0.3 ? 1.0 : 0.0;
        gamma[iu] = live[iu] != 0.0 ? 5.0 * u(rng) : nan;
        v_n[iu] = live[iu] != 0.0 ? 3.0 * u(rng) : nan;
        v_m[iu] = 3.0 * u(rng);
        for (int c = 0; c < 3; ++c) ext[3 * iu + c] = live[iu] != 0.0 ? 4.0 * u(rng) : nan;
      }
      const double u0[3] = {-30.0, 1.5, -2.0}, omega[3] = {0.2, -0.3, 0.1}, rho = 1.2;
      const BoundVortexArrays b{comp[0].data(), comp[1].data(), comp[2].data(),  comp[3].data(),
                                comp[4].data(), comp[5].data(), comp[6].data(),  comp[7].data(),
                                comp[8].data(), comp[9].data(), comp[10].data(), comp[11].data()};
      double f_sum[3], m_sum[3];
      kutta_joukowski_avx2(b, n, u0, omega, rho, gamma.data(), v_n.data(), v_m.data(), live.data(),
                           with_ext ? ext.data() : nullptr, force.data(), f_sum, m_sum);
      long double fs[3] = {}, ms[3] = {};
      for (int i = 0; i < n; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        const std::string what = std::to_string(n) + " panels, panel " + std::to_string(i);
        if (live[iu] == 0.0) {
          for (int c = 0; c < 3; ++c) EXPECT_EQ(force[3 * iu + c], 0.0) << what;
          continue;
        }
        long double m[3], l[3], nn[3], d[3], v[3];
        for (int c = 0; c < 3; ++c) {
          m[c] = comp[c][iu];
          l[c] = comp[3 + c][iu];
          nn[c] = comp[6 + c][iu];
          d[c] = comp[9 + c][iu];
        }
        // u0 - omega x m + ext + v_n n + v_m d
        const long double wxm[3] = {omega[1] * m[2] - omega[2] * m[1], omega[2] * m[0] - omega[0] * m[2],
                                    omega[0] * m[1] - omega[1] * m[0]};
        for (int c = 0; c < 3; ++c) {
          v[c] = u0[c] - wxm[c] + (with_ext ? ext[3 * iu + c] : 0.0) + v_n[iu] * nn[c] + v_m[iu] * d[c];
        }
        const long double s = static_cast<long double>(rho) * gamma[iu];
        const long double f[3] = {s * (v[1] * l[2] - v[2] * l[1]), s * (v[2] * l[0] - v[0] * l[2]),
                                  s * (v[0] * l[1] - v[1] * l[0])};
        const long double mf[3] = {m[1] * f[2] - m[2] * f[1], m[2] * f[0] - m[0] * f[2], m[0] * f[1] - m[1] * f[0]};
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(force[3 * iu + c], static_cast<double>(f[c]), 1e-12 * 1e4) << what << " component " << c;
          fs[c] += f[c];
          ms[c] += mf[c];
        }
      }
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(f_sum[c], static_cast<double>(fs[c]), 1e-11 * 1e4) << n << " panels, force " << c;
        EXPECT_NEAR(m_sum[c], static_cast<double>(ms[c]), 1e-11 * 1e4) << n << " panels, moment " << c;
      }
    }
  }
}

// The Kutta-Joukowski loads, four panels at a time, against the scalar loop: attached and
// stalled wings (strips past the blend in plain strip theory: zero lattice force), rotating,
// with an external field and a wind gradient, and a lattice whose panel count is no multiple
// of four (the last panels through padded copies).
TEST(LatticeColumns, TheKuttaJoukowskiLoadsMatchTheScalarLoop) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  LiftingSurfaceParams odd;
  odd.name = "odd";
  odd.root_chord_m = 1.2;
  odd.span_m = 7.0;
  odd.panels_spanwise = 7;
  odd.panels_chordwise = 3;
  // (The odd lattice has no section tables: its strips stay in the lattice.)
  const bool paper[] = {true, false};
  for (const bool is_paper : paper) {
    const VortexLattice base = is_paper ? columns_test_paper_lattice(true) : VortexLattice({odd});
    VortexLattice avx2 = base, scalar = base;
    avx2.use_avx2_products(true);
    scalar.use_avx2_products(false);
    const int n = base.panel_count();
    std::vector<Vec3> external(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const Vec3& p = base.panels()[static_cast<std::size_t>(i)].control_point;
      external[static_cast<std::size_t>(i)] = Vec3(-6.0 * std::cos(p.y()), 0.3 * p.y(), 1.5 * std::sin(2.0 * p.y()));
    }
    std::vector<double> deflections(static_cast<std::size_t>(base.control_count()), 0.05);
    int total_zero = 0;  // panels of strips out of the lattice (in plain strip theory)
    for (const double alpha : {0.05, 0.2, 0.5}) {
      for (int variant = 0; variant < 4; ++variant) {
        VortexLatticeInput in;
        in.vel_air_body_mps = -40.0 * Vec3(std::cos(alpha), 0.02, std::sin(alpha));
        in.omega_body_radps = variant > 0 ? Vec3(0.3, -0.1, 0.2) : Vec3::Zero();
        in.density_kgpm3 = 1.1;
        in.deflection_rad = deflections;
        if (variant >= 2) in.vel_external_body_mps = external;
        if (variant == 3) in.wind_gradient_body_per_s << 0.01, 0.2, 0.0, -0.05, 0.0, 0.1, 0.0, 0.3, -0.02;
        auto ws_a = avx2.make_workspace(), ws_s = scalar.make_workspace();
        auto out_a = avx2.make_output(), out_s = scalar.make_output();
        avx2.evaluate(in, ws_a, out_a);
        scalar.evaluate(in, ws_s, out_s);
        const double scale = std::max(1.0, out_s.force_body_n.norm());
        const std::string what = std::to_string(n) + " panels, alpha " + std::to_string(alpha) + ", variant " +
                                 std::to_string(variant);
        EXPECT_LT((out_a.force_body_n - out_s.force_body_n).norm(), 1e-12 * scale) << what;
        EXPECT_LT((out_a.moment_body_nm - out_s.moment_body_nm).norm(), 1e-11 * scale) << what;
        int zero_panels = 0;
        for (int i = 0; i < n; ++i) {
          const auto iu = static_cast<std::size_t>(i);
          EXPECT_LT((out_a.panel_force_body_n[iu] - out_s.panel_force_body_n[iu]).norm(), 1e-12 * scale) << what << i;
          if (out_s.panel_force_body_n[iu] == Vec3::Zero()) {
            ++zero_panels;
            EXPECT_EQ(out_a.panel_force_body_n[iu], Vec3::Zero()) << what << i;
          }
        }
        total_zero += zero_panels;
      }
    }
    if (is_paper) {
      EXPECT_GT(total_zero, 0) << "no state put a strip out of the lattice";
    }
  }
}

TEST(LatticeColumns, TheGroundImageMatchesTheScalarLinesWithinRounding) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  const VortexLattice avx2 = columns_test_paper_lattice(true), scalar = columns_test_paper_lattice(false);
  const int n = avx2.panel_count();
  VortexLatticeInput in;
  in.vel_air_body_mps = Vec3(-30.0, 1.0, -3.0);
  in.density_kgpm3 = 1.225;
  const std::vector<double> deflection_rad = {0.1, -0.1, 0.05, 0.0};
  in.deflection_rad = deflection_rad;
  auto ws = avx2.make_workspace();
  auto out = avx2.make_output();
  avx2.evaluate(in, ws, out);
  // Level, pitched and banked, from the gear's height to a span above the ground; weights as
  // the aircraft's blend gives them.
  for (const auto& [n_down, height, weight] :
       {std::tuple{Vec3(0.0, 0.0, 1.0), 2.0, 1.0}, std::tuple{Vec3(0.0, 0.0, 1.0), 0.9, 1.0},
        std::tuple{Vec3(-std::sin(0.2), 0.0, std::cos(0.2)), 3.0, 0.8},
        std::tuple{Vec3(0.0, std::sin(0.3), std::cos(0.3)), 6.0, 0.3}}) {
    std::vector<Vec3> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(n));
    avx2.ground_image_velocities(out.gamma, n_down, height, weight, a);
    scalar.ground_image_velocities(out.gamma, n_down, height, weight, b);
    avx2.ground_image_velocities(out.gamma, n_down, height, weight, c);
    double biggest = 0.0, diff = 0.0;
    for (int i = 0; i < n; ++i) {
      biggest = std::max(biggest, b[static_cast<std::size_t>(i)].norm());
      diff = std::max(diff, (a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(i)]).norm());
      EXPECT_EQ(a[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(i)]) << "repeatable, panel " << i;
    }
    EXPECT_GT(biggest, 0.01) << "the image induces (m/s), height " << height;
    EXPECT_LE(diff, 1e-13 * biggest) << height;
  }
}

TEST(LatticeColumns, AskingForAvx2WithoutItIsRefused) {
  VortexLattice vl(load_lifting_surfaces_file(std::string(EVTOL_SOURCE_DIR) + "/config/wings/paper_wing_vtail.yaml"));
  EXPECT_EQ(vl.avx2_products(), cpu_has_avx2_fma());
  vl.use_avx2_products(false);
  EXPECT_FALSE(vl.avx2_products());
  if (cpu_has_avx2_fma()) {
    vl.use_avx2_products(true);
    EXPECT_TRUE(vl.avx2_products());
  } else {
    EXPECT_THROW(vl.use_avx2_products(true), std::invalid_argument);
  }
}

}  // namespace
}  // namespace evtol
