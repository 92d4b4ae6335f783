// The frozen turbulence field (environment/turbulence_field.h) against the theory of
// homogeneous isotropic turbulence: the spectrum tensor integrates to MIL-F-8785C's
// one-dimensional forms; a drawn field has the intensities and the longitudinal and
// transverse correlation functions f(r), g(r) of its form (Dryden: f = exp(-r/L),
// von Karman: Bessel-K forms, von Karman 1948; Hinze, Turbulence, eq. 3-98), along the
// flight path and across it; a point on a rotating blade sees the correlation of the
// separation it sweeps (rotationally sampled turbulence, Connell 1982).

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/environment/isotropic_spectrum.h"
#include "sim_core/environment/turbulence_field.h"
#include "sim_core/math/gauss_legendre.h"

namespace evtol {
namespace {

constexpr double kA = 1.339;

// 8785C's one-dimensional spectra (turbulence_point.h), two-sided in k (half the one-sided).
double spectrum_8785c(TurbulenceForm form, bool longitudinal, double L, double k) {
  if (form == TurbulenceForm::kDryden) {
    const double x2 = (L * k) * (L * k);
    return longitudinal ? (L / std::numbers::pi) / (1.0 + x2)
                        : (L / (2.0 * std::numbers::pi)) * (1.0 + 3.0 * x2) / ((1.0 + x2) * (1.0 + x2));
  }
  const double x2 = (kA * L * k) * (kA * L * k);
  return longitudinal ? (L / std::numbers::pi) / std::pow(1.0 + x2, 5.0 / 6.0)
                      : (L / (2.0 * std::numbers::pi)) * (1.0 + 8.0 / 3.0 * x2) / std::pow(1.0 + x2, 11.0 / 6.0);
}

// Longitudinal and transverse correlation functions of unit intensity.
double f_corr(TurbulenceForm form, double L, double r) {
  if (r == 0.0) return 1.0;
  if (form == TurbulenceForm::kDryden) return std::exp(-r / L);
  const double xi = r / (kA * L);
  return std::pow(2.0, 2.0 / 3.0) / std::tgamma(1.0 / 3.0) * std::pow(xi, 1.0 / 3.0) * std::cyl_bessel_k(1.0 / 3.0, xi);
}
double g_corr(TurbulenceForm form, double L, double r) {
  if (r == 0.0) return 1.0;
  if (form == TurbulenceForm::kDryden) return std::exp(-r / L) * (1.0 - 0.5 * r / L);
  const double xi = r / (kA * L);
  return std::pow(2.0, 2.0 / 3.0) / std::tgamma(1.0 / 3.0) * std::pow(xi, 1.0 / 3.0) *
         (std::cyl_bessel_k(1.0 / 3.0, xi) - 0.5 * xi * std::cyl_bessel_k(2.0 / 3.0, xi));
}

class FormTest : public ::testing::TestWithParam<TurbulenceForm> {};

// The tensor's diagonal over the whole lateral plane (polar, log-radial) against the
// one-dimensional forms, from k1 L = 0.01 to 100: the 3-D spectrum is 8785C's.
TEST_P(FormTest, SpectrumTensorIntegratesToThe8785COneDimensionalForms) {
  const TurbulenceForm form = GetParam();
  const double L = 30.0;
  const GaussLegendre gt(16), gr(8);
  for (double k1L : {0.01, 0.1, 0.5, 1.0, 3.0, 10.0, 100.0}) {
    const double k1 = k1L / L;
    for (int i = 0; i < 3; ++i) {
      double sum = 0.0;
      for (int panel = 0; panel < 60; ++panel) {  // rho from 1e-6 / L to 1e6 / L
        const double r0 = std::pow(10.0, -6.0 + 0.2 * panel) / L, r1 = std::pow(10.0, -6.0 + 0.2 * (panel + 1)) / L;
        sum += gr.integrate(r0, r1, [&](double rho) {
          return rho * gt.integrate(0.0, 2.0 * std::numbers::pi, [&](double th) {
                   return isotropic_spectrum_diagonal(form, L, 1.0,
                                                      Eigen::Vector3d(k1, rho * std::cos(th), rho * std::sin(th)), i);
                 });
        });
      }
      const double expected = spectrum_8785c(form, i == 0, L, k1);
      EXPECT_NEAR(sum / expected, 1.0, 2e-3) << "k1 L " << k1L << " component " << i;
    }
  }
}

TurbulenceFieldParams isotropic_params(TurbulenceForm form, double L, std::uint64_t seed) {
  TurbulenceFieldParams p;
  p.form = form;
  p.scales = {L, L, L, 1.0, 1.0, 1.0};
  p.cells = {1024, 64, 64};
  p.spacing_m = 0.5;
  p.line_cells = 1 << 17;
  p.seed = seed;
  return p;
}

// A path mostly along x that drifts across the periodic box, so a run of it samples the
// whole volume, not one line of it over and over.
const Vec3 kPath = Vec3(1.0, 0.131, 0.0713).normalized();

// Covariance of component i between points p and p + sep over n points p along kPath
// spaced by step.
double covariance(const FrozenTurbulenceField& f, int i, const Vec3& start, const Vec3& sep, double step, int n) {
  double s = 0.0, m0 = 0.0, m1 = 0.0;
  for (int j = 0; j < n; ++j) {
    const Vec3 p = start + j * step * kPath;
    const double a = f.velocity_box_mps(p)(i), b = f.velocity_box_mps(p + sep)(i);
    s += a * b;
    m0 += a;
    m1 += b;
  }
  return s / n - (m0 / n) * (m1 / n);
}

// A drawn field: each variance as 8785C's sigma^2 times the part a trilinear read sees
// (the grid's part less the interpolation's loss at Nyquist), and beyond two cells the
// correlations along the path (u: f, v and w: g) and across it (u across y: g, w down z:
// f) within 0.06 of sigma^2: one seed's scatter about the ensemble is +-0.03 (std 0.025
// over seeds 1-5 of this box, 512 x 32 x 32 m with L = 8 m).
TEST_P(FormTest, DrawnFieldHasTheIsotropicCorrelations) {
  const TurbulenceForm form = GetParam();
  const double L = 8.0;
  const FrozenTurbulenceField f(isotropic_params(form, L, 3));
  const Vec3 frac = f.represented_fraction();
  const Vec3 start(0.13, 0.37, 0.71);
  const double step = 1.7;
  const int n = static_cast<int>((1 << 17) * 0.5 / step);  // the whole line (65.5 km) once
  for (int i = 0; i < 3; ++i) {
    // The grid holds all but the energy beyond its Nyquist cube: less than beyond the
    // inscribed sphere k_N = pi / d, more than beyond the circumscribed one sqrt(3) k_N,
    // int_kN^inf E dk / (3/2 sigma^2) with E's tail
    // (8 / pi) sigma^2 L^-1 k^-2 (Dryden) or (3/2) sigma^2 (a L) x^-5/3 / I (von Karman).
    const double kn = std::numbers::pi / 0.5;
    const double vk_i = std::tgamma(2.5) * std::tgamma(1.0 / 3.0) / (2.0 * std::tgamma(17.0 / 6.0));
    const double beyond = form == TurbulenceForm::kDryden ? 16.0 / (3.0 * std::numbers::pi) / (L * kn)
                                                          : 1.5 * std::pow(kA * L * kn, -2.0 / 3.0) / vk_i;
    EXPECT_GT(frac(i), 1.0 - beyond) << i;
    const double outer = form == TurbulenceForm::kDryden ? 1.0 / std::sqrt(3.0) : std::pow(3.0, -1.0 / 3.0);
    EXPECT_LT(frac(i), 1.0 - outer * beyond) << i;
    EXPECT_LT(f.read_fraction()(i), frac(i)) << i;
    EXPECT_NEAR(covariance(f, i, start, Vec3::Zero(), step, n), f.read_fraction()(i), 0.06) << "variance of " << i;
  }
  for (double r : {1.0, 2.0, 4.0, 8.0, 16.0}) {
    const Vec3 along(r, 0.0, 0.0);
    EXPECT_NEAR(covariance(f, 0, start, along, step, n), f_corr(form, L, r), 0.06) << "u along x at " << r;
    EXPECT_NEAR(covariance(f, 2, start, along, step, n), g_corr(form, L, r), 0.06) << "w along x at " << r;
  }
  for (double r : {1.0, 2.0, 4.0}) {  // across, within an eighth of the box's width
    EXPECT_NEAR(covariance(f, 0, start, Vec3(0.0, r, 0.0), step, n), g_corr(form, L, r), 0.06) << "u across y at " << r;
    EXPECT_NEAR(covariance(f, 2, start, Vec3(0.0, 0.0, r), step, n), f_corr(form, L, r), 0.06) << "w down z at " << r;
  }
}

// A point on a blade of radius r turning at Omega in the plane across the mean flow V:
// (along kPath) the axial component's autocorrelation is the isotropic one at the separation it sweeps,
//   R(tau) = (f(s) - g(s)) (V tau)^2 / s^2 + g(s),  s^2 = (V tau)^2 + 4 r^2 sin^2(Omega tau / 2)
// so it dips at half a turn and recovers at a whole one (the 1P peak of the rotationally
// sampled spectrum), where a point at the hub decays monotonically.
TEST_P(FormTest, ABladeSeesTheRotationallySampledCorrelation) {
  const TurbulenceForm form = GetParam();
  const double L = 8.0, V = 5.0, r = 1.5, omega = 2.0 * std::numbers::pi * 5.0;  // 5 turns a second
  const FrozenTurbulenceField f(isotropic_params(form, L, 11));
  const double T = 2.0 * std::numbers::pi / omega, dt = T / 16.0;
  const Vec3 e1 = kPath.cross(Vec3::UnitZ()).normalized(), e2 = kPath.cross(e1);  // the disc's plane
  const int n = static_cast<int>((1 << 17) * 0.5 / V / dt);  // the whole line once
  std::vector<double> u(static_cast<std::size_t>(n));
  double mean = 0.0;
  for (int j = 0; j < n; ++j) {
    const double t = j * dt;
    u[static_cast<std::size_t>(j)] =
        f.velocity_box_mps(V * t * kPath + r * (std::cos(omega * t) * e1 + std::sin(omega * t) * e2)).dot(kPath);
    mean += u[static_cast<std::size_t>(j)] / n;
  }
  auto measured = [&](int lag) {
    double s = 0.0;
    for (int j = 0; j + lag < n; ++j) s += (u[static_cast<std::size_t>(j)] - mean) * (u[static_cast<std::size_t>(j + lag)] - mean);
    return s / (n - lag);
  };
  auto theory = [&](double tau) {
    const double sx = V * tau, sl = 2.0 * r * std::sin(0.5 * omega * tau);
    const double s = std::hypot(sx, sl);
    if (s == 0.0) return 1.0;
    return (f_corr(form, L, s) - g_corr(form, L, s)) * sx * sx / (s * s) + g_corr(form, L, s);
  };
  EXPECT_NEAR(measured(0), f.read_fraction().x(), 0.06);
  for (int lag = 2; lag <= 32; lag += 2) {  // 1.15 m apart and more
    EXPECT_NEAR(measured(lag), theory(lag * dt), 0.06) << "lag " << lag * dt << " s";
  }
  EXPECT_GT(measured(16) - measured(8), 0.08) << "recovers after a turn";
}

INSTANTIATE_TEST_SUITE_P(Forms, FormTest, ::testing::Values(TurbulenceForm::kDryden, TurbulenceForm::kVonKarman),
                         [](const ::testing::TestParamInfo<TurbulenceForm>& param_info) { return param_info.param == TurbulenceForm::kDryden ? "Dryden" : "VonKarman"; });

// Low altitude: each component with its own length (L_u = L_v != L_w) keeps its own
// correlation along the path.
TEST(TurbulenceField, EachComponentKeepsItsOwnLength) {
  TurbulenceFieldParams p = isotropic_params(TurbulenceForm::kDryden, 8.0, 5);
  p.scales = {16.0, 16.0, 6.0, 1.5, 1.5, 1.0};
  const FrozenTurbulenceField f(p);
  const Vec3 start(0.1, 0.2, 0.3);
  const int n = static_cast<int>((1 << 17) * 0.5 / 1.7);
  for (double r : {2.0, 6.0, 12.0}) {
    EXPECT_NEAR(covariance(f, 0, start, Vec3(r, 0, 0), 1.7, n) / (1.5 * 1.5), f_corr(p.form, 16.0, r), 0.05) << r;
    EXPECT_NEAR(covariance(f, 2, start, Vec3(r, 0, 0), 1.7, n), g_corr(p.form, 6.0, r), 0.05) << r;
  }
}

// Eddies far larger than the box (L = 200 m in a box 256 x 32 x 32 m): the line carries
// them, so the correlation along the path is still f(r) out to several L.
TEST(TurbulenceField, EddiesLargerThanTheBoxAreKept) {
  TurbulenceFieldParams p = isotropic_params(TurbulenceForm::kDryden, 200.0, 2);
  p.cells = {256, 32, 32};
  p.spacing_m = 1.0;
  p.line_cells = 1 << 20;  // 1049 km, about 5000 L
  const FrozenTurbulenceField f(p);
  const int n = static_cast<int>((1 << 20) / 20.0);
  const Vec3 start(0.4, 0.3, 0.2);
  EXPECT_NEAR(covariance(f, 0, start, Vec3::Zero(), 20.0, n), f.read_fraction().x(), 0.06);
  for (double r : {50.0, 200.0, 600.0}) {
    EXPECT_NEAR(covariance(f, 0, start, Vec3(r, 0, 0), 20.0, n), f_corr(p.form, 200.0, r), 0.06) << r;
  }
}

TEST(TurbulenceField, SameSeedSameFieldAndOtherSeedAnother) {
  TurbulenceFieldParams p = isotropic_params(TurbulenceForm::kVonKarman, 8.0, 9);
  p.cells = {64, 8, 8};
  p.line_cells = 256;
  const FrozenTurbulenceField a(p), b(p);
  p.seed = 10;
  const FrozenTurbulenceField c(p);
  const Vec3 x(3.3, -1.2, 40.7);
  EXPECT_EQ(a.velocity_box_mps(x), b.velocity_box_mps(x));
  EXPECT_NE(a.velocity_box_mps(x), c.velocity_box_mps(x));
  // Periodic: a box and a line length away.
  const Vec3 period(256 * 0.5, 8 * 0.5, 8 * 0.5);
  EXPECT_NEAR((a.velocity_box_mps(x + period) - a.velocity_box_mps(x)).norm(), 0.0, 1e-5);
}

TEST(TurbulenceField, BadParametersAreNamed) {
  TurbulenceFieldParams p = isotropic_params(TurbulenceForm::kDryden, 8.0, 1);
  auto message = [](const TurbulenceFieldParams& q) {
    try {
      FrozenTurbulenceField f(q);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TurbulenceFieldParams q = p;
  q.cells = {512, 63, 64};
  EXPECT_NE(message(q).find("cells along y"), std::string::npos) << message(q);
  q = p;
  q.cells = {4096, 4096, 4};
  EXPECT_NE(message(q).find("2^24"), std::string::npos) << message(q);
  q = p;
  q.spacing_m = 0.0;
  EXPECT_NE(message(q).find("spacing_m"), std::string::npos) << message(q);
  q = p;
  q.line_cells = 100;
  EXPECT_NE(message(q).find("line_cells"), std::string::npos) << message(q);
  q = p;
  q.scales.length_w_m = -1.0;
  EXPECT_NE(message(q).find("lengths"), std::string::npos) << message(q);
}

}  // namespace
}  // namespace evtol
