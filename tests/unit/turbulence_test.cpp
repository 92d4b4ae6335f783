// MIL-F-8785C turbulence (sim_core/environment/turbulence_*.h): the scales and intensities
// against the specification's formulas and Fig. 7 worked by hand, and the generated
// signals' spectra against the analytic forms, estimated from long seeded runs (Welch:
// Hann-windowed segments of 8192 samples at 50 Hz, averaged; compared as the mean over
// logarithmic bands between 0.02 and 5 Hz, where the segment length and the 50 Hz
// sampling's aliasing (about 2 % at 5 Hz for the steepest Dryden form) do not bias the
// estimate). Reached: Dryden u, v, w, p, q, r within 4.6-8.8 % per band, intensities within
// 1 %; von Karman within 6-10 % below omega L / V = 20 (the rational filters' range).

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/FFT>

#include "sim_core/environment/turbulence_point.h"
#include "sim_core/environment/turbulence_scales.h"

namespace evtol {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFt = 0.3048;

TEST(TurbulenceScales, LowAltitudeFollowsTheSpecificationsFormulas) {
  // 100 ft, moderate (W20 = 30 kt): sigma_w = 3 kt = 1.5433 m/s; 0.177 + 0.000823 * 100 =
  // 0.2593, 0.2593^0.4 = 0.58276, 0.2593^1.2 = 0.19792 (by hand).
  const TurbulenceScales s = mil_f_8785c_scales(100.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kModerate);
  EXPECT_NEAR(s.sigma_w_mps, 1.5433, 1e-4);
  EXPECT_NEAR(s.sigma_u_mps, 1.5433 / 0.58276, 1e-3);
  EXPECT_DOUBLE_EQ(s.sigma_v_mps, s.sigma_u_mps);
  EXPECT_NEAR(s.length_w_m, 30.48, 1e-9);
  EXPECT_NEAR(s.length_u_m, 100.0 / 0.19792 * kFt, 0.05);
  EXPECT_DOUBLE_EQ(s.length_v_m, s.length_u_m);
  // A stated surface wind instead of the level's: intensities scale with it, lengths do not.
  const TurbulenceScales w = mil_f_8785c_scales(100.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kModerate, 5.0);
  EXPECT_NEAR(w.sigma_w_mps, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(w.length_u_m, s.length_u_m);
  // Below 10 ft the 10 ft values (the form's lower limit).
  const TurbulenceScales g = mil_f_8785c_scales(0.0, TurbulenceForm::kDryden, TurbulenceLevel::kLight);
  EXPECT_NEAR(g.length_w_m, 10.0 * kFt, 1e-9);
}

TEST(TurbulenceScales, MediumAltitudeReadsFigureSevenAndBlendsBetween) {
  // 5000 ft, moderate (1e-3): between 10.6 ft/s at 3750 ft and 10.1 at 7500 ft.
  const TurbulenceScales m = mil_f_8785c_scales(5000.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kModerate);
  EXPECT_NEAR(m.sigma_u_mps, (10.6 - 0.5 * 1250.0 / 3750.0) * kFt, 1e-9);
  EXPECT_DOUBLE_EQ(m.sigma_w_mps, m.sigma_u_mps);
  EXPECT_NEAR(m.length_u_m, 1750.0 * kFt, 1e-9);
  EXPECT_NEAR(mil_f_8785c_scales(5000.0 * kFt, TurbulenceForm::kVonKarman, TurbulenceLevel::kModerate).length_w_m,
              2500.0 * kFt, 1e-9);
  // 1500 ft: halfway between the low-altitude form at 1000 ft and Fig. 7 at 2000 ft.
  const TurbulenceScales lo = mil_f_8785c_scales(1000.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kSevere);
  const TurbulenceScales hi = mil_f_8785c_scales(2000.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kSevere);
  const TurbulenceScales mid = mil_f_8785c_scales(1500.0 * kFt, TurbulenceForm::kDryden, TurbulenceLevel::kSevere);
  EXPECT_NEAR(mid.sigma_w_mps, 0.5 * (lo.sigma_w_mps + hi.sigma_w_mps), 1e-12);
  EXPECT_NEAR(mid.length_w_m, 0.5 * (lo.length_w_m + hi.length_w_m), 1e-9);
  EXPECT_NEAR(hi.sigma_u_mps, (17.6 + (23.0 - 17.6) * 250.0 / 2000.0) * kFt, 1e-9);
  // Severity orders the intensities at every height.
  for (double h_ft : {50.0, 500.0, 1500.0, 3000.0, 20000.0}) {
    const auto at = [h_ft](TurbulenceLevel l) {
      return mil_f_8785c_scales(h_ft * kFt, TurbulenceForm::kDryden, l).sigma_w_mps;
    };
    EXPECT_LT(at(TurbulenceLevel::kLight), at(TurbulenceLevel::kModerate)) << h_ft;
    EXPECT_LT(at(TurbulenceLevel::kModerate), at(TurbulenceLevel::kSevere)) << h_ft;
  }
  EXPECT_THROW(mil_f_8785c_scales(std::nan(""), TurbulenceForm::kDryden, TurbulenceLevel::kLight),
               std::invalid_argument);
}

// One-sided PSD per Hz of x sampled at dt (Welch, Hann, segments of n, no overlap).
std::vector<double> welch(const std::vector<double>& x, double dt, int n) {
  Eigen::FFT<double> fft;
  std::vector<double> w(n), psd(n / 2 + 1, 0.0), seg(n);
  double w2 = 0.0;
  for (int i = 0; i < n; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * i / n);
    w2 += w[i] * w[i];
  }
  const int segments = static_cast<int>(x.size()) / n;
  std::vector<std::complex<double>> X;
  for (int s = 0; s < segments; ++s) {
    for (int i = 0; i < n; ++i) seg[i] = w[i] * x[static_cast<std::size_t>(s * n + i)];
    fft.fwd(X, seg);
    for (int k = 1; k < n / 2; ++k) psd[k] += 2.0 * dt * std::norm(X[k]) / w2 / segments;
  }
  return psd;
}

struct Flight {
  std::vector<double> u, v, w, p, q, r;
};

Flight fly(const TurbulencePointParams& params, double speed, const TurbulenceScales& s, int steps, double dt,
        std::uint64_t seed) {
  TurbulencePoint t(params, seed);
  Flight out;
  for (int i = 0; i < steps; ++i) {
    const TurbulenceSample& x = t.step(dt, speed, s);
    out.u.push_back(x.velocity_mps.x());
    out.v.push_back(x.velocity_mps.y());
    out.w.push_back(x.velocity_mps.z());
    out.p.push_back(x.rate_radps.x());
    out.q.push_back(x.rate_radps.y());
    out.r.push_back(x.rate_radps.z());
  }
  return out;
}

double variance(const std::vector<double>& x) {
  double m = 0.0, v = 0.0;
  for (double a : x) m += a;
  m /= static_cast<double>(x.size());
  for (double a : x) v += (a - m) * (a - m);
  return v / static_cast<double>(x.size());
}

// Worst ratio of the estimated to the analytic PSD (per Hz) over log bands in [0.02, f_max] Hz.
double worst_band_error(const std::vector<double>& psd, double dt, int n, const std::function<double(double)>& model,
                        const char* name, double f_max_hz = 5.0) {
  const double df = 1.0 / (n * dt);
  double worst = 0.0;
  for (double f0 = 0.02; f0 * 1.6 <= f_max_hz * 1.0001; f0 *= 1.6) {
    double est = 0.0, ana = 0.0;
    for (int k = static_cast<int>(std::ceil(f0 / df)); k * df < 1.6 * f0 && k < n / 2; ++k) {
      est += psd[static_cast<std::size_t>(k)];
      ana += model(k * df);
    }
    if (ana > 0.0) worst = std::max(worst, std::abs(est / ana - 1.0));
  }
  std::printf("  %s: worst band error %.1f %%\n", name, 100.0 * worst);
  return worst;
}

constexpr double kDt = 0.02;
constexpr int kSeg = 8192;
constexpr int kSegments = 120;

TurbulenceScales low_moderate() {
  return mil_f_8785c_scales(30.0, TurbulenceForm::kDryden, TurbulenceLevel::kModerate);
}

TEST(TurbulencePoint, DrydenSpectraAndIntensitiesMatchTheAnalyticForms) {
  const double V = 30.0, b = 8.0;
  const TurbulenceScales s = low_moderate();  // L_u 149 m, L_w 30 m at 30 m
  const Flight run = fly({TurbulenceForm::kDryden, b, 1.0}, V, s, kSeg * kSegments, kDt, 7);
  // Omega = 2 pi f / V; per Hz: Phi(Omega) 2 pi / V.
  auto per_hz = [V](double phi_of_omega) { return phi_of_omega * 2.0 * kPi / V; };
  auto dryden_u = [&](double f) {
    const double O = 2.0 * kPi * f / V, L = s.length_u_m;
    return per_hz(s.sigma_u_mps * s.sigma_u_mps * 2.0 * L / kPi / (1.0 + L * L * O * O));
  };
  auto dryden_vw = [&](double f, double sigma, double L) {
    const double O = 2.0 * kPi * f / V, x = L * L * O * O;
    return per_hz(sigma * sigma * L / kPi * (1.0 + 3.0 * x) / ((1.0 + x) * (1.0 + x)));
  };
  EXPECT_LT(worst_band_error(welch(run.u, kDt, kSeg), kDt, kSeg, dryden_u, "Dryden u"), 0.10);
  EXPECT_LT(worst_band_error(welch(run.v, kDt, kSeg), kDt, kSeg,
                             [&](double f) { return dryden_vw(f, s.sigma_v_mps, s.length_v_m); }, "Dryden v"),
            0.10);
  EXPECT_LT(worst_band_error(welch(run.w, kDt, kSeg), kDt, kSeg,
                             [&](double f) { return dryden_vw(f, s.sigma_w_mps, s.length_w_m); }, "Dryden w"),
            0.10);
  // Intensities: the sample variance of 19,660 s of flight (131 L_u / V).
  std::printf("  sigma u / v / w: %.3f / %.3f / %.3f of the specification's\n",
              std::sqrt(variance(run.u)) / s.sigma_u_mps, std::sqrt(variance(run.v)) / s.sigma_v_mps,
              std::sqrt(variance(run.w)) / s.sigma_w_mps);
  EXPECT_NEAR(std::sqrt(variance(run.u)) / s.sigma_u_mps, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(variance(run.v)) / s.sigma_v_mps, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(variance(run.w)) / s.sigma_w_mps, 1.0, 0.05);
  // Angular components: p against its spectrum, q and r against theirs (the gradient
  // filters on the w and v spectra), and q's sign (+ s / V on w).
  auto phi_p = [&](double f) {
    const double O = 2.0 * kPi * f / V, c = 4.0 * b / kPi;
    return per_hz(0.8 * s.sigma_w_mps * s.sigma_w_mps / s.length_w_m *
                  std::cbrt(kPi * s.length_w_m / (4.0 * b)) / (1.0 + c * c * O * O));
  };
  auto phi_q = [&](double f) {
    const double om = 2.0 * kPi * f, c = 4.0 * b / (kPi * V);
    return (om / V) * (om / V) / (1.0 + c * c * om * om) * dryden_vw(f, s.sigma_w_mps, s.length_w_m);
  };
  auto phi_r = [&](double f) {
    const double om = 2.0 * kPi * f, c = 3.0 * b / (kPi * V);
    return (om / V) * (om / V) / (1.0 + c * c * om * om) * dryden_vw(f, s.sigma_v_mps, s.length_v_m);
  };
  EXPECT_LT(worst_band_error(welch(run.p, kDt, kSeg), kDt, kSeg, phi_p, "Dryden p"), 0.10);
  EXPECT_LT(worst_band_error(welch(run.q, kDt, kSeg), kDt, kSeg, phi_q, "Dryden q"), 0.10);
  EXPECT_LT(worst_band_error(welch(run.r, kDt, kSeg), kDt, kSeg, phi_r, "Dryden r"), 0.10);
  double q_dw = 0.0, r_dv = 0.0;
  for (std::size_t i = 1; i < run.w.size(); ++i) {
    q_dw += run.q[i] * (run.w[i] - run.w[i - 1]);
    r_dv += run.r[i] * (run.v[i] - run.v[i - 1]);
  }
  EXPECT_GT(q_dw, 0.0);
  EXPECT_LT(r_dv, 0.0);
}

TEST(TurbulencePoint, VonKarmanFiltersFollowTheExactSpectra) {
  const double V = 30.0;
  const TurbulenceScales s = mil_f_8785c_scales(30.0, TurbulenceForm::kVonKarman, TurbulenceLevel::kModerate);
  const Flight run = fly({TurbulenceForm::kVonKarman, 8.0, 1.0}, V, s, kSeg * kSegments, kDt, 11);
  auto per_hz = [V](double phi_of_omega) { return phi_of_omega * 2.0 * kPi / V; };
  auto vk_u = [&](double f) {
    const double x = 1.339 * s.length_u_m * 2.0 * kPi * f / V;
    return per_hz(s.sigma_u_mps * s.sigma_u_mps * 2.0 * s.length_u_m / kPi / std::pow(1.0 + x * x, 5.0 / 6.0));
  };
  auto vk_vw = [&](double f, double sigma, double L) {
    const double x = 1.339 * L * 2.0 * kPi * f / V;
    return per_hz(sigma * sigma * L / kPi * (1.0 + 8.0 / 3.0 * x * x) / std::pow(1.0 + x * x, 11.0 / 6.0));
  };
  // MIL-HDBK-1797's rational filters follow the irrational forms where omega L / V <= 20
  // (their spectra within +5 / -7 % there, worked out by integration); above, they fall
  // as omega^-2 instead of omega^-5/3: -16 / -7 % (u / v) at 30, -43 / -34 % at 100. The
  // bands below stop at omega L / V = 20 (0.64 Hz for u and v, 3.2 Hz for w here); the
  // tolerance adds the estimate's own scatter.
  auto f_max = [V](double L) { return 20.0 * V / (2.0 * kPi * L); };
  EXPECT_LT(worst_band_error(welch(run.u, kDt, kSeg), kDt, kSeg, vk_u, "von Karman u", f_max(s.length_u_m)), 0.12);
  EXPECT_LT(worst_band_error(welch(run.v, kDt, kSeg), kDt, kSeg,
                             [&](double f) { return vk_vw(f, s.sigma_v_mps, s.length_v_m); }, "von Karman v",
                             f_max(s.length_v_m)),
            0.12);
  EXPECT_LT(worst_band_error(welch(run.w, kDt, kSeg), kDt, kSeg,
                             [&](double f) { return vk_vw(f, s.sigma_w_mps, s.length_w_m); }, "von Karman w",
                             f_max(s.length_w_m)),
            0.12);
  EXPECT_NEAR(std::sqrt(variance(run.w)) / s.sigma_w_mps, 1.0, 0.05);
}

TEST(TurbulencePoint, TheSameSeedGivesTheSameAirAndTheFirstStepIsAlreadyTurbulent) {
  const TurbulenceScales s = low_moderate();
  const TurbulencePointParams p{TurbulenceForm::kDryden, 8.0, 1.0};
  const Flight a = fly(p, 40.0, s, 2000, kDt, 42), b = fly(p, 40.0, s, 2000, kDt, 42), c = fly(p, 40.0, s, 2000, kDt, 43);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.q, b.q);
  EXPECT_NE(a.u, c.u);
  // The state starts in the stationary distribution: the first samples over 400 seeds have
  // the specification's variance.
  std::vector<double> first;
  for (std::uint64_t seed = 0; seed < 400; ++seed) first.push_back(fly(p, 40.0, s, 1, kDt, seed).u.front());
  EXPECT_NEAR(std::sqrt(variance(first)) / s.sigma_u_mps, 1.0, 0.12);
  // A climb (changing scales) and a hover below the floor speed keep producing finite air.
  TurbulencePoint t(p, 5);
  for (int i = 0; i < 3000; ++i) {
    const double h = 1.0 + 0.1 * i;
    const TurbulenceSample& x =
        t.step(kDt, i < 1000 ? 0.0 : 20.0, mil_f_8785c_scales(h, TurbulenceForm::kDryden, TurbulenceLevel::kSevere));
    ASSERT_TRUE(x.velocity_mps.allFinite() && x.rate_radps.allFinite()) << i;
  }
}

// Coefficients that change at every step (a slow aircraft near the ground: the speed and
// the low-altitude lengths move by more than the 0.5 % that re-discretises) must neither
// pump variance into the filters nor drain it: the state is carried across each change in
// its stationary-normalised coordinates. A kept raw state is reinterpreted by the new
// coefficients and, changed every step, grows without bound (it reached w = 13 m/s and
// r = -11 rad/s in 0.2 s, sigma_w 1.5 m/s, in a landing in moderate turbulence).
// Over 200 s of speeds swinging 2-4 m/s and heights 3-6 m (and a descent from 20 m): each velocity's RMS within
// 15 % of its (mean) sigma, the rates within 25 % of a steady run's.
TEST(TurbulencePoint, CoefficientsChangingEveryStepKeepTheIntensities) {
  const TurbulencePointParams p{TurbulenceForm::kDryden, 8.0, 2.0};
  TurbulencePoint swinging(p, 21), steady(p, 21);
  const int n = static_cast<int>(200.0 / kDt);
  double su = 0.0, sv = 0.0, sw = 0.0, sr = 0.0, sr_steady = 0.0, sigma_u = 0.0, sigma_w = 0.0;
  const TurbulenceScales mid = mil_f_8785c_scales(4.5, TurbulenceForm::kDryden, TurbulenceLevel::kModerate);
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    const double V = 3.0 + std::sin(2.0 * kPi * t / 7.0), h = 4.5 + 1.5 * std::sin(2.0 * kPi * t / 11.0);
    const TurbulenceScales s = mil_f_8785c_scales(h, TurbulenceForm::kDryden, TurbulenceLevel::kModerate);
    const TurbulenceSample& x = swinging.step(kDt, V, s);
    ASSERT_TRUE(x.velocity_mps.allFinite() && x.rate_radps.allFinite()) << i;
    su += x.velocity_mps.x() * x.velocity_mps.x();
    sv += x.velocity_mps.y() * x.velocity_mps.y();
    sw += x.velocity_mps.z() * x.velocity_mps.z();
    sr += x.rate_radps.z() * x.rate_radps.z();
    sigma_u += s.sigma_u_mps * s.sigma_u_mps;
    sigma_w += s.sigma_w_mps * s.sigma_w_mps;
    const TurbulenceSample& y = steady.step(kDt, 3.0, mid);
    sr_steady += y.rate_radps.z() * y.rate_radps.z();
  }
  const double ru = std::sqrt(su / sigma_u), rv = std::sqrt(sv / sigma_u), rw = std::sqrt(sw / sigma_w), rr = std::sqrt(sr / sr_steady);
  std::printf("  coefficients changing every step: u RMS / sigma %.3f, v %.3f, w %.3f; r RMS / a steady run's %.3f\n", ru, rv, rw, rr);
  EXPECT_NEAR(ru, 1.0, 0.15);
  EXPECT_NEAR(rv, 1.0, 0.15);
  EXPECT_NEAR(rw, 1.0, 0.15);
  EXPECT_NEAR(rr, 1.0, 0.25);
}

TEST(TurbulencePoint, RefusesWhatItCannotModel) {
  EXPECT_THROW(TurbulencePoint({TurbulenceForm::kDryden, 0.0, 1.0}, 1), std::invalid_argument);
  EXPECT_THROW(TurbulencePoint({TurbulenceForm::kDryden, 8.0, 0.0}, 1), std::invalid_argument);
  TurbulencePoint t({TurbulenceForm::kDryden, 8.0, 1.0}, 1);
  const TurbulenceScales s = low_moderate();
  EXPECT_THROW(t.step(0.0, 10.0, s), std::invalid_argument);
  EXPECT_THROW(t.step(kDt, std::nan(""), s), std::invalid_argument);
  TurbulenceScales bad = s;
  bad.length_w_m = 0.0;
  EXPECT_THROW(t.step(kDt, 10.0, bad), std::invalid_argument);
  bad = s;
  bad.sigma_u_mps = -1.0;
  EXPECT_THROW(t.step(kDt, 10.0, bad), std::invalid_argument);
}

}  // namespace
}  // namespace evtol
