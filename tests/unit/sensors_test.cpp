// Sensor models (sim_core/sensors), ISA pressure altitude and the sensor YAML loader.
// Statistical checks use enough samples that the tolerance is at least 4 standard
// errors of the estimate (a false failure is then rarer than 1 in 10^4), and every
// stream is seeded, so each run draws the same numbers.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/config_error.h"

#include "sim_core/config/sensor_config.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/frames.h"
#include "sim_core/math/units.h"
#include "sim_core/sensors/air_data.h"
#include "sim_core/sensors/barometer.h"
#include "sim_core/sensors/gnss.h"
#include "sim_core/sensors/imu.h"
#include "sim_core/sensors/magnetometer.h"
#include "sim_core/sensors/random.h"
#include "sim_core/sensors/sensor_suite.h"

namespace evtol {
namespace {

const std::filesystem::path kSensorFile =
    std::filesystem::path(EVTOL_SOURCE_DIR) / "config" / "sensors" / "hil_default.yaml";

// WGS-84 (NIMA TR8350.2), restated here so the test does not share the code's constants.
constexpr double kWgsA_m = 6378137.0;
constexpr double kWgsE2 = 6.69437999014e-3;

double meridian_radius_m(double lat_deg) {
  const double s = std::sin(deg_to_rad(lat_deg));
  return kWgsA_m * (1.0 - kWgsE2) / std::pow(1.0 - kWgsE2 * s * s, 1.5);
}

double prime_vertical_radius_m(double lat_deg) {
  const double s = std::sin(deg_to_rad(lat_deg));
  return kWgsA_m / std::sqrt(1.0 - kWgsE2 * s * s);
}

// Running mean and sample standard deviation (Welford).
class Stats {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
  }
  double mean() const { return mean_; }
  double stddev() const { return std::sqrt(m2_ / static_cast<double>(n_ - 1)); }
  long count() const { return n_; }

 private:
  long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
};

// Standard errors of the sample mean and sample standard deviation of n normals.
double se_mean(double sigma, long n) { return sigma / std::sqrt(static_cast<double>(n)); }
double se_stddev(double sigma, long n) { return sigma / std::sqrt(2.0 * static_cast<double>(n)); }

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  Stats sa, sb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa.add(a[i]);
    sb.add(b[i]);
  }
  double c = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) c += (a[i] - sa.mean()) * (b[i] - sb.mean());
  return c / (static_cast<double>(a.size() - 1) * sa.stddev() * sb.stddev());
}

SensorTruth truth_at(double altitude_m, const Vec3& vel_air_body_mps = Vec3::Zero(),
                     double temperature_offset_k = 0.0) {
  SensorTruth t;
  t.pos_ned_m = Vec3(0.0, 0.0, -altitude_m);
  t.vel_air_body_mps = vel_air_body_mps;
  t.air = isa(altitude_m, temperature_offset_k);
  return t;
}

// ---------------------------------------------------------------- Random

TEST(Random, StandardNormalMoments) {
  constexpr long kN = 200000;
  Random rng(12345);
  Stats s;
  double fourth = 0.0;
  long within_one = 0;
  for (long i = 0; i < kN; ++i) {
    const double x = rng.normal();
    s.add(x);
    fourth += x * x * x * x;
    if (std::abs(x) < 1.0) ++within_one;
  }
  EXPECT_NEAR(s.mean(), 0.0, 4.0 * se_mean(1.0, kN));           // 0.0089
  EXPECT_NEAR(s.stddev(), 1.0, 4.0 * se_stddev(1.0, kN));       // 0.0063
  // E[x^4] = 3, Var[x^4] = 105 - 9 = 96: rejects a non-Gaussian shape of unit variance.
  EXPECT_NEAR(fourth / kN, 3.0, 4.0 * std::sqrt(96.0 / kN));     // 0.088
  // P(|x| < 1) = erf(1/sqrt 2) = 0.682689.
  const double p = std::erf(1.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(within_one) / kN, p, 4.0 * std::sqrt(p * (1.0 - p) / kN));
}

TEST(Random, UniformMomentsAndRange) {
  constexpr long kN = 200000;
  Random rng(99);
  Stats s;
  for (long i = 0; i < kN; ++i) {
    const double u = rng.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    s.add(u);
  }
  // Uniform(0, 1): mean 1/2, standard deviation 1/sqrt(12).
  EXPECT_NEAR(s.mean(), 0.5, 4.0 * std::sqrt(1.0 / 12.0 / kN));
  // SE of the std: sqrt((1/80 - 1/144) / n) / (2 sigma) = 2.9e-4.
  EXPECT_NEAR(s.stddev(), std::sqrt(1.0 / 12.0), 4.0 * 2.9e-4);
}

TEST(Random, BoxMullerPairIsUncorrelated) {
  // Both values of each Box-Muller pair are used; they are independent normals, so
  // the lag-1 correlation has standard error 1/sqrt(n).
  constexpr std::size_t kN = 100000;
  Random rng(7);
  std::vector<double> a(kN), b(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    a[i] = rng.normal();
    b[i] = rng.normal();
  }
  EXPECT_NEAR(correlation(a, b), 0.0, 4.0 / std::sqrt(static_cast<double>(kN)));
}

TEST(Random, SameSeedSameSequenceDifferentSeedsDiffer) {
  Random a(2024), b(2024), c(2025);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    if (x != c.normal()) ++differ;
  }
  EXPECT_EQ(differ, 1000);
}

TEST(Random, MatchesReferenceXoshiro256StarStar) {
  // Expected values from an independent implementation of splitmix64 seeding
  // (prng.di.unimi.it/splitmix64.c; its first output for seed 0 is 0xe220a8397b1dcdaf)
  // and xoshiro256** (Blackman & Vigna 2018), which reproduces the reference sequence
  // 11520, 0, 1509978240, 1215971899390074240, ... from the state {1, 2, 3, 4}.
  // Bit-identical runs across platforms depend on exactly these numbers.
  Random zero(0);
  EXPECT_EQ(zero.next_u64(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next_u64(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next_u64(), 0x1a5f849d4933e6e0ULL);
  Random r42(42);
  EXPECT_EQ(r42.next_u64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r42.next_u64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r42.next_u64(), 0xae17533239e499a1ULL);
}

// ---------------------------------------------------------------- IMU

TEST(Imu, WhiteNoiseSigmaAndMeanPerAxis) {
  ImuParams p;
  p.accel_noise_mps2 = 0.011;
  p.gyro_noise_radps = 7e-4;
  Imu imu(p, 1);
  SensorTruth t;
  t.specific_force_body_mps2 = Vec3(1.0, -2.0, -9.81);
  t.omega_body_radps = Vec3(0.1, -0.2, 0.3);
  constexpr long kN = 100000;
  Stats f[3], w[3];
  for (long i = 0; i < kN; ++i) {
    const ImuMeasurement m = imu.measure(t, 0.02);
    for (int a = 0; a < 3; ++a) {
      f[a].add(m.specific_force_body_mps2[a]);
      w[a].add(m.angular_rate_body_radps[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE(a);
    // 2 % is 9 standard errors of the sample std (0.22 %).
    EXPECT_NEAR(f[a].stddev(), p.accel_noise_mps2, 0.02 * p.accel_noise_mps2);
    EXPECT_NEAR(w[a].stddev(), p.gyro_noise_radps, 0.02 * p.gyro_noise_radps);
    EXPECT_NEAR(f[a].mean(), t.specific_force_body_mps2[a], 4.0 * se_mean(p.accel_noise_mps2, kN));
    EXPECT_NEAR(w[a].mean(), t.omega_body_radps[a], 4.0 * se_mean(p.gyro_noise_radps, kN));
  }
}

TEST(Imu, TurnOnBiasSpreadOverSeedsAndConstantWithoutWalk) {
  ImuParams p;
  p.accel_bias_mps2 = 0.02;
  p.gyro_bias_radps = 0.001;
  constexpr long kSeeds = 20000;
  Stats fb, wb;
  for (long s = 0; s < kSeeds; ++s) {
    Imu imu(p, static_cast<std::uint64_t>(s) + 1000);
    for (int a = 0; a < 3; ++a) {
      fb.add(imu.accel_bias_mps2()[a]);
      wb.add(imu.gyro_bias_radps()[a]);
    }
  }
  // Three axes pooled: 60000 biases, SE of the std 0.29 %.
  EXPECT_NEAR(fb.stddev(), p.accel_bias_mps2, 0.015 * p.accel_bias_mps2);
  EXPECT_NEAR(wb.stddev(), p.gyro_bias_radps, 0.015 * p.gyro_bias_radps);
  EXPECT_NEAR(fb.mean(), 0.0, 4.0 * se_mean(p.accel_bias_mps2, fb.count()));
  EXPECT_NEAR(wb.mean(), 0.0, 4.0 * se_mean(p.gyro_bias_radps, wb.count()));

  // No noise, no walk: every sample is truth + the turn-on bias.
  Imu imu(p, 5);
  const Vec3 bf = imu.accel_bias_mps2(), bw = imu.gyro_bias_radps();
  SensorTruth t;
  t.specific_force_body_mps2 = Vec3(0.0, 0.0, -9.80665);
  for (int i = 0; i < 10; ++i) {
    const ImuMeasurement m = imu.measure(t, 0.02);
    EXPECT_EQ(m.specific_force_body_mps2, t.specific_force_body_mps2 + bf);
    EXPECT_EQ(m.angular_rate_body_radps, bw);
  }
}

TEST(Imu, BiasRandomWalkVarianceGrowsAsWalkSquaredTimesTime) {
  ImuParams p;
  p.accel_bias_walk_mps2_per_sqrt_s = 5e-4;
  p.gyro_bias_walk_radps_per_sqrt_s = 2e-5;
  constexpr long kSeeds = 5000;
  constexpr int kSteps = 100;
  constexpr double kDt = 0.02;  // T = 1 s at step 50, 2 s at step 100
  Stats f1, f2, w1, w2;
  const SensorTruth t;
  for (long s = 0; s < kSeeds; ++s) {
    Imu imu(p, static_cast<std::uint64_t>(s));
    for (int k = 1; k <= kSteps; ++k) {
      imu.measure(t, kDt);
      if (k == 50 || k == kSteps) {
        Stats& fs = k == 50 ? f1 : f2;
        Stats& ws = k == 50 ? w1 : w2;
        for (int a = 0; a < 3; ++a) {
          fs.add(imu.accel_bias_mps2()[a] / p.accel_bias_walk_mps2_per_sqrt_s);
          ws.add(imu.gyro_bias_radps()[a] / p.gyro_bias_walk_radps_per_sqrt_s);
        }
      }
    }
  }
  // Var[b(T)] = walk^2 T; 15000 pooled samples give an SE of the variance of 1.15 %.
  const auto var = [](const Stats& s) { return s.stddev() * s.stddev(); };
  EXPECT_NEAR(var(f1), 1.0, 0.05);
  EXPECT_NEAR(var(w1), 1.0, 0.05);
  EXPECT_NEAR(var(f2), 2.0, 0.10);
  EXPECT_NEAR(var(w2), 2.0, 0.10);
}

// ---------------------------------------------------------------- Magnetometer

const Vec3 kMunichField_gauss(0.213, 0.015, 0.436);

TEST(Magnetometer, NinetyDegreeYawSwapsNorthAndEast) {
  MagnetometerParams p;
  p.field_ned_gauss = kMunichField_gauss;
  Magnetometer mag(p, 1);
  SensorTruth t;
  EXPECT_EQ(mag.measure(t), kMunichField_gauss);  // level, nose north: body = NED
  // Nose east: body x is east, body y (right wing) is south.
  t.q_ned_body = quat_from_euler({0.0, 0.0, deg_to_rad(90.0)});
  const Vec3 b = mag.measure(t);
  EXPECT_NEAR(b.x(), kMunichField_gauss.y(), 1e-15);
  EXPECT_NEAR(b.y(), -kMunichField_gauss.x(), 1e-15);
  EXPECT_NEAR(b.z(), kMunichField_gauss.z(), 1e-15);
}

TEST(Magnetometer, NoseAlongTheFieldLineReadsTheWholeFieldOnX) {
  MagnetometerParams p;
  p.field_ned_gauss = kMunichField_gauss;
  Magnetometer mag(p, 1);
  const Vec3& B = kMunichField_gauss;
  const double declination = std::atan2(B.y(), B.x());
  const double inclination = std::atan2(B.z(), std::hypot(B.x(), B.y()));
  SensorTruth t;
  t.q_ned_body = quat_from_euler({0.4, -inclination, declination});  // roll is about the field line
  const Vec3 b = mag.measure(t);
  EXPECT_NEAR(b.x(), B.norm(), 1e-15);
  EXPECT_NEAR(b.y(), 0.0, 1e-15);
  EXPECT_NEAR(b.z(), 0.0, 1e-15);
}

TEST(Magnetometer, RotationPreservesNormAndInvertsWithAttitude) {
  MagnetometerParams p;
  p.field_ned_gauss = kMunichField_gauss;
  Magnetometer mag(p, 1);
  SensorTruth t;
  for (const EulerAngles e : {EulerAngles{0.3, -0.4, 2.0}, EulerAngles{-1.2, 0.9, -2.5},
                              EulerAngles{3.0, 0.1, 0.7}}) {
    t.q_ned_body = quat_from_euler(e);
    const Vec3 b = mag.measure(t);
    EXPECT_NEAR(b.norm(), kMunichField_gauss.norm(), 1e-15);
    EXPECT_LT((t.q_ned_body * b - kMunichField_gauss).norm(), 1e-15);
  }
}

TEST(Magnetometer, NoiseSigmaAndHardIronSpread) {
  MagnetometerParams p;
  p.field_ned_gauss = kMunichField_gauss;
  p.noise_gauss = 0.002;
  Magnetometer mag(p, 3);
  constexpr long kN = 100000;
  Stats s[3];
  const SensorTruth t;
  for (long i = 0; i < kN; ++i) {
    const Vec3 b = mag.measure(t);
    for (int a = 0; a < 3; ++a) s[a].add(b[a]);
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(s[a].stddev(), p.noise_gauss, 0.02 * p.noise_gauss);
    EXPECT_NEAR(s[a].mean(), kMunichField_gauss[a], 4.0 * se_mean(p.noise_gauss, kN));
  }

  p.noise_gauss = 0.0;
  p.bias_gauss = 0.01;
  Stats bias;
  for (std::uint64_t seed = 0; seed < 20000; ++seed) {
    Magnetometer m(p, seed);
    const Vec3 b = m.measure(t) - kMunichField_gauss;
    for (int a = 0; a < 3; ++a) bias.add(b[a]);
    EXPECT_EQ(m.measure(t) - kMunichField_gauss, b);  // hard iron is constant
  }
  EXPECT_NEAR(bias.stddev(), p.bias_gauss, 0.015 * p.bias_gauss);
}

// ---------------------------------------------------------------- Pressure altitude, barometer

TEST(PressureAltitude, InvertsIsaInAllThreeLayers) {
  for (const double h : {-2000.0, -1000.0, 0.0, 5000.0, 10999.0, 11000.0, 15000.0, 20000.0, 25000.0,
                         32000.0}) {
    SCOPED_TRACE(h);
    EXPECT_NEAR(isa_pressure_altitude(isa(h).pressure_pa), h, 1e-6);
  }
  // The sea-level standard pressure is altitude zero by definition.
  EXPECT_NEAR(isa_pressure_altitude(101325.0), 0.0, 1e-9);
}

// isa() must be continuous at the layer bases. It was not: the US Standard Atmosphere
// 1976 base pressures (22632.06, 5474.889 Pa, computed there with R = 287.05307) were
// mixed with the ISO 2533 R = 287.05287 of the layer equations, so the pressure rose by
// 0.020 Pa crossing 11 km and pressures in the gap were inverted into the wrong layer
// (5.6 mm at 11 km, 7.8 mm at 20 km). The base pressures now follow from the layer
// equations.
TEST(PressureAltitude, ContinuousAcrossLayerBases) {
  for (const double base : {11000.0, 20000.0}) {
    SCOPED_TRACE(base);
    EXPECT_GT(isa(base - 1e-3).pressure_pa, isa(base).pressure_pa);
    EXPECT_NEAR(isa_pressure_altitude(isa(base - 1e-3).pressure_pa), base - 1e-3, 1e-6);
  }
}

TEST(PressureAltitude, OutOfRangePressureThrows) {
  EXPECT_THROW(isa_pressure_altitude(isa(-2000.0).pressure_pa * 1.001), std::out_of_range);
  EXPECT_THROW(isa_pressure_altitude(isa(32000.0).pressure_pa * 0.999), std::out_of_range);
  EXPECT_THROW(isa_pressure_altitude(0.0), std::out_of_range);
  EXPECT_THROW(isa_pressure_altitude(-100.0), std::out_of_range);
}

TEST(Barometer, NoiselessReadsTruthAndPressureAltitudeIgnoresTemperatureOffset) {
  Barometer baro(BarometerParams{}, 1);
  // ISA+15 K day: the pressure, hence the pressure altitude, is that of the standard day.
  const SensorTruth t = truth_at(1500.0, Vec3::Zero(), 15.0);
  const BarometerMeasurement m = baro.measure(t);
  EXPECT_EQ(m.pressure_pa, t.air.pressure_pa);
  EXPECT_EQ(m.temperature_k, 288.15 - 0.0065 * 1500.0 + 15.0);
  EXPECT_NEAR(m.pressure_altitude_m, 1500.0, 1e-6);
}

TEST(Barometer, NoiseSigmaAndPressureAltitudeSpread) {
  BarometerParams p;
  p.pressure_noise_pa = 1.5;
  p.temperature_noise_k = 0.1;
  Barometer baro(p, 2);
  const SensorTruth t = truth_at(1000.0);
  constexpr long kN = 100000;
  Stats sp, st, sh;
  for (long i = 0; i < kN; ++i) {
    const BarometerMeasurement m = baro.measure(t);
    sp.add(m.pressure_pa);
    st.add(m.temperature_k);
    sh.add(m.pressure_altitude_m);
  }
  EXPECT_NEAR(sp.stddev(), p.pressure_noise_pa, 0.02 * p.pressure_noise_pa);
  EXPECT_NEAR(st.stddev(), p.temperature_noise_k, 0.02 * p.temperature_noise_k);
  EXPECT_NEAR(sp.mean(), t.air.pressure_pa, 4.0 * se_mean(p.pressure_noise_pa, kN));
  // Hydrostatic balance dp/dh = -rho g: altitude noise sigma_p / (rho g) = 0.138 m
  // (the linearisation error is of order sigma_p / p = 2e-5).
  const double sigma_h = p.pressure_noise_pa / (t.air.density_kgpm3 * kGravity_mps2);
  EXPECT_NEAR(sh.stddev(), sigma_h, 0.02 * sigma_h);
  EXPECT_NEAR(sh.mean(), 1000.0, 4.0 * se_mean(sigma_h, kN));
}

TEST(Barometer, TurnOnBiasSpreadOverSeeds) {
  BarometerParams p;
  p.pressure_bias_pa = 50.0;
  const SensorTruth t = truth_at(0.0);
  Stats bias;
  for (std::uint64_t seed = 0; seed < 20000; ++seed) {
    Barometer baro(p, seed);
    const double b = baro.measure(t).pressure_pa - t.air.pressure_pa;
    bias.add(b);
    EXPECT_EQ(baro.measure(t).pressure_pa - t.air.pressure_pa, b);  // drawn once, at start
  }
  // SE of the std 0.5 % with 20000 seeds.
  EXPECT_NEAR(bias.stddev(), p.pressure_bias_pa, 0.025 * p.pressure_bias_pa);
  EXPECT_NEAR(bias.mean(), 0.0, 4.0 * se_mean(p.pressure_bias_pa, bias.count()));
}

// ---------------------------------------------------------------- Air data

TEST(AirData, ImpactPressureAtLowMachIsDynamicPressure) {
  const AtmosphereSample sl = isa(0.0);
  for (const double v : {10.0, 30.0, 60.0, 100.0}) {
    SCOPED_TRACE(v);
    const double mach = v / sl.speed_of_sound_mps;
    const double q = 0.5 * sl.density_kgpm3 * v * v;
    const double ratio = air_data::impact_pressure_pa(v, sl.pressure_pa, sl.temperature_k) / q;
    // Isentropic series qc/q = 1 + M^2/4 + M^4/40 + M^6/1600 + ... (Anderson, Modern
    // Compressible Flow, sec. 3.4).
    EXPECT_NEAR(ratio, 1.0 + mach * mach / 4.0, std::pow(mach, 4) / 20.0);
    EXPECT_NEAR(ratio, 1.0 + mach * mach / 4.0 + std::pow(mach, 4) / 40.0, std::pow(mach, 6) / 400.0);
  }
}

TEST(AirData, SeaLevelIndicatedEqualsTrueAirspeed) {
  AirData ad(AirDataParams{}, 1);
  const AirDataMeasurement m = ad.measure(truth_at(0.0, Vec3(50.0, 0.0, 0.0)));
  EXPECT_NEAR(m.true_airspeed_mps, 50.0, 1e-9);
  EXPECT_NEAR(m.indicated_airspeed_mps, 50.0, 1e-9);
}

TEST(AirData, AtAltitudeTrueAirspeedRecoveredAndIndicatedIsEquivalentAirspeed) {
  AirData ad(AirDataParams{}, 1);
  const double tas = 70.0;
  const SensorTruth t = truth_at(3000.0, Vec3(tas * std::cos(0.1), 0.0, tas * std::sin(0.1)), 10.0);
  const AirDataMeasurement m = ad.measure(t);
  EXPECT_NEAR(m.true_airspeed_mps, tas, 1e-9);
  // Calibrated vs equivalent airspeed: from qc = q (1 + M^2/4 + ...) at both (p, T)
  // and (p0, T0), IAS / EAS = 1 + (M^2 - Mc^2)/8 + O(M^4). Here M = 0.21, the
  // correction is 1.7e-3 and the tolerance M^4/20 = 1e-4 is 6 % of it.
  const AtmosphereSample sl = isa(0.0);
  const double eas = tas * std::sqrt(t.air.density_kgpm3 / sl.density_kgpm3);
  const double mach = tas / t.air.speed_of_sound_mps;
  const double mach_c = m.indicated_airspeed_mps / sl.speed_of_sound_mps;
  EXPECT_GT(m.indicated_airspeed_mps, eas);
  EXPECT_NEAR(m.indicated_airspeed_mps / eas, 1.0 + (mach * mach - mach_c * mach_c) / 8.0,
              std::pow(mach, 4) / 20.0);
}

TEST(AirData, VanesReadAlphaAndBetaOfTheAirRelativeVelocity) {
  AirDataParams p;
  p.vanes = true;
  AirData ad(p, 1);
  const Vec3 v(50.0, 4.0, 6.0);
  const AirDataMeasurement m = ad.measure(truth_at(500.0, v));
  EXPECT_NEAR(m.angle_of_attack_rad, std::atan2(6.0, 50.0), 1e-15);
  EXPECT_NEAR(m.sideslip_rad, std::asin(4.0 / v.norm()), 1e-15);

  AirData no_vanes(AirDataParams{}, 1);
  const AirDataMeasurement n = no_vanes.measure(truth_at(500.0, v));
  EXPECT_EQ(n.angle_of_attack_rad, 0.0);
  EXPECT_EQ(n.sideslip_rad, 0.0);
}

TEST(AirData, ZeroAirspeedReadsZeroWithoutNan) {
  AirDataParams p;
  p.vanes = true;
  AirData ad(p, 1);
  const AirDataMeasurement m = ad.measure(truth_at(0.0));
  EXPECT_EQ(m.differential_pressure_pa, 0.0);
  EXPECT_EQ(m.indicated_airspeed_mps, 0.0);
  EXPECT_EQ(m.true_airspeed_mps, 0.0);
  EXPECT_EQ(m.sideslip_rad, 0.0);
  EXPECT_EQ(m.angle_of_attack_rad, 0.0);
}

TEST(AirData, PressureAndVaneNoiseSigmas) {
  AirDataParams p;
  p.differential_pressure_noise_pa = 1.5;
  p.vanes = true;
  p.vane_noise_rad = 0.0035;
  AirData ad(p, 4);
  const Vec3 v(40.0, 2.0, 3.0);
  const SensorTruth t = truth_at(0.0, v);
  const double qc = air_data::impact_pressure_pa(v.norm(), t.air.pressure_pa, t.air.temperature_k);
  constexpr long kN = 100000;
  Stats dp, alpha, beta;
  for (long i = 0; i < kN; ++i) {
    const AirDataMeasurement m = ad.measure(t);
    dp.add(m.differential_pressure_pa);
    alpha.add(m.angle_of_attack_rad);
    beta.add(m.sideslip_rad);
  }
  EXPECT_NEAR(dp.stddev(), p.differential_pressure_noise_pa, 0.02 * p.differential_pressure_noise_pa);
  EXPECT_NEAR(dp.mean(), qc, 4.0 * se_mean(p.differential_pressure_noise_pa, kN));
  EXPECT_NEAR(alpha.stddev(), p.vane_noise_rad, 0.02 * p.vane_noise_rad);
  EXPECT_NEAR(beta.stddev(), p.vane_noise_rad, 0.02 * p.vane_noise_rad);
  EXPECT_NEAR(alpha.mean(), std::atan2(3.0, 40.0), 4.0 * se_mean(p.vane_noise_rad, kN));
  EXPECT_NEAR(beta.mean(), std::asin(2.0 / v.norm()), 4.0 * se_mean(p.vane_noise_rad, kN));
}

// ---------------------------------------------------------------- GNSS

TEST(Gnss, NedToGeodeticUsesWgs84Radii) {
  const GeodeticOrigin o{48.0, 11.6, 0.0};
  Geodetic g = ned_to_geodetic(o, Vec3(1000.0, 0.0, 0.0));
  EXPECT_NEAR(g.latitude_deg - 48.0, rad_to_deg(1000.0 / meridian_radius_m(48.0)), 1e-9);
  EXPECT_EQ(g.longitude_deg, 11.6);
  g = ned_to_geodetic(o, Vec3(0.0, 1000.0, -120.0));
  EXPECT_NEAR(g.longitude_deg - 11.6,
              rad_to_deg(1000.0 / (prime_vertical_radius_m(48.0) * std::cos(deg_to_rad(48.0)))), 1e-9);
  EXPECT_EQ(g.latitude_deg, 48.0);
  EXPECT_EQ(g.altitude_msl_m, 120.0);
  // Above the ellipsoid the radii grow by the height.
  const GeodeticOrigin high{48.0, 11.6, 500.0};
  g = ned_to_geodetic(high, Vec3(1000.0, 0.0, 0.0));
  EXPECT_NEAR(g.latitude_deg - 48.0, rad_to_deg(1000.0 / (meridian_radius_m(48.0) + 500.0)), 1e-9);
  EXPECT_EQ(g.altitude_msl_m, 500.0);
}

TEST(Gnss, LatencyDeliversTheTruthOfFiveFramesAgo) {
  GnssParams p;
  p.latency_s = 0.1;
  const GeodeticOrigin o{48.0, 11.6, 0.0};
  constexpr double kFrame = 0.02;
  constexpr std::int64_t kFrameNs = 20'000'000;
  Gnss gnss(p, o, kFrame, 1);
  ASSERT_EQ(gnss.latency_frames(), 5);
  const auto truth = [](int k) {
    SensorTruth t;
    t.time_ns = k * kFrameNs;
    t.pos_ned_m = Vec3(10.0 * k, -3.0 * k, -100.0);
    t.vel_ned_mps = Vec3(500.0, -150.0, 0.0) + Vec3(k, 0.0, 0.0);
    return t;
  };
  for (int k = 0; k < 30; ++k) {
    gnss.record(truth(k));
    const GnssMeasurement m = gnss.measure();
    const int delayed = k < 5 ? 0 : k - 5;  // the oldest recorded while filling
    SCOPED_TRACE(k);
    EXPECT_EQ(m.fix_type, 3);
    EXPECT_EQ(m.fix_time_ns, delayed * kFrameNs);
    const Geodetic g = ned_to_geodetic(o, truth(delayed).pos_ned_m);
    EXPECT_EQ(m.position.latitude_deg, g.latitude_deg);
    EXPECT_EQ(m.position.longitude_deg, g.longitude_deg);
    EXPECT_EQ(m.position.altitude_msl_m, 100.0);
    EXPECT_EQ(m.vel_ned_mps, truth(delayed).vel_ned_mps);
  }
}

TEST(Gnss, NoFixUntilATruthIsRecorded) {
  Gnss gnss(GnssParams{}, GeodeticOrigin{}, 0.02, 1);
  EXPECT_EQ(gnss.measure().fix_type, 0);
  gnss.record(SensorTruth{});
  EXPECT_EQ(gnss.measure().fix_type, 3);
  gnss.clear_history();
  EXPECT_EQ(gnss.measure().fix_type, 0);
}

TEST(Gnss, InvalidFrameOrLatencyThrows) {
  EXPECT_THROW(Gnss(GnssParams{}, GeodeticOrigin{}, 0.0, 1), std::invalid_argument);
  GnssParams p;
  p.latency_s = -0.1;
  EXPECT_THROW(Gnss(p, GeodeticOrigin{}, 0.02, 1), std::invalid_argument);
}

TEST(Gnss, NoiseSigmasAndReportedAccuracies) {
  GnssParams p;
  p.horizontal_noise_m = 1.0;
  p.vertical_noise_m = 2.0;
  p.velocity_noise_mps = 0.05;
  p.satellites = 14;
  const GeodeticOrigin o{48.0, 11.6, 520.0};
  Gnss gnss(p, o, 0.02, 9);
  SensorTruth t;
  t.pos_ned_m = Vec3(300.0, -200.0, -50.0);
  t.vel_ned_mps = Vec3(20.0, 5.0, -1.0);
  const Geodetic truth = ned_to_geodetic(o, t.pos_ned_m);
  gnss.record(t);
  constexpr long kN = 100000;
  Stats n, e, d, v[3];
  const double m_m = meridian_radius_m(48.0) + 520.0;
  const double n_cos = (prime_vertical_radius_m(48.0) + 520.0) * std::cos(deg_to_rad(48.0));
  GnssMeasurement m;
  for (long i = 0; i < kN; ++i) {
    m = gnss.measure();
    n.add(deg_to_rad(m.position.latitude_deg - truth.latitude_deg) * m_m);
    e.add(deg_to_rad(m.position.longitude_deg - truth.longitude_deg) * n_cos);
    d.add(truth.altitude_msl_m - m.position.altitude_msl_m);
    for (int a = 0; a < 3; ++a) v[a].add(m.vel_ned_mps[a] - t.vel_ned_mps[a]);
  }
  EXPECT_NEAR(n.stddev(), p.horizontal_noise_m, 0.02 * p.horizontal_noise_m);
  EXPECT_NEAR(e.stddev(), p.horizontal_noise_m, 0.02 * p.horizontal_noise_m);
  EXPECT_NEAR(d.stddev(), p.vertical_noise_m, 0.02 * p.vertical_noise_m);
  EXPECT_NEAR(n.mean(), 0.0, 4.0 * se_mean(p.horizontal_noise_m, kN));
  EXPECT_NEAR(d.mean(), 0.0, 4.0 * se_mean(p.vertical_noise_m, kN));
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(v[a].stddev(), p.velocity_noise_mps, 0.02 * p.velocity_noise_mps);
  }
  EXPECT_EQ(m.horizontal_accuracy_m, p.horizontal_noise_m);
  EXPECT_EQ(m.vertical_accuracy_m, p.vertical_noise_m);
  EXPECT_EQ(m.speed_accuracy_mps, p.velocity_noise_mps);
  EXPECT_EQ(m.satellites, 14);
}

// ---------------------------------------------------------------- Sensor suite

constexpr double kFrame_s = 0.02;  // 50 Hz
const GeodeticOrigin kOrigin{48.0, 11.6, 520.0};

SensorSuiteParams suite_params() {
  SensorSuiteParams p;
  p.imu.accel_noise_mps2 = 0.011;
  p.imu.accel_bias_mps2 = 0.02;
  p.imu.accel_bias_walk_mps2_per_sqrt_s = 5e-4;
  p.imu.gyro_noise_radps = 7e-4;
  p.imu.gyro_bias_radps = 1e-3;
  p.imu.gyro_bias_walk_radps_per_sqrt_s = 2e-5;
  p.magnetometer.field_ned_gauss = kMunichField_gauss;
  p.magnetometer.noise_gauss = 0.002;
  p.magnetometer_rate_hz = 50.0;
  p.barometer.pressure_noise_pa = 1.5;
  p.barometer.pressure_bias_pa = 50.0;
  p.barometer_rate_hz = 25.0;
  p.air_data.differential_pressure_noise_pa = 1.5;
  p.air_data.vanes = true;
  p.air_data.vane_noise_rad = 0.0035;
  p.air_data_rate_hz = 10.0;
  p.gnss.rate_hz = 10.0;
  p.gnss.latency_s = 0.1;
  p.gnss.horizontal_noise_m = 1.0;
  p.gnss.vertical_noise_m = 2.0;
  p.gnss.velocity_noise_mps = 0.05;
  return p;
}

SensorTruth flight_truth(std::uint64_t frame) {
  const double t_s = static_cast<double>(frame) * kFrame_s;
  SensorTruth t = truth_at(300.0, Vec3(40.0, 1.0, 2.0));
  t.time_ns = static_cast<std::int64_t>(frame) * 20'000'000;
  t.pos_ned_m = Vec3(40.0 * t_s, 0.0, -300.0);
  t.vel_ned_mps = Vec3(40.0, 0.0, 0.0);
  t.specific_force_body_mps2 = Vec3(0.0, 0.0, -kGravity_mps2);
  t.omega_body_radps = Vec3(0.01, -0.02, 0.03);
  return t;
}

std::vector<double> imu_mag_baro_air(const SensorFrame& f) {
  return {f.imu.specific_force_body_mps2.x(), f.imu.specific_force_body_mps2.y(),
          f.imu.specific_force_body_mps2.z(), f.imu.angular_rate_body_radps.x(),
          f.imu.angular_rate_body_radps.y(), f.imu.angular_rate_body_radps.z(),
          f.magnetic_field_body_gauss.x(), f.magnetic_field_body_gauss.y(),
          f.magnetic_field_body_gauss.z(), f.baro.pressure_pa, f.baro.temperature_k,
          f.baro.pressure_altitude_m, f.air.differential_pressure_pa, f.air.indicated_airspeed_mps,
          f.air.true_airspeed_mps, f.air.angle_of_attack_rad, f.air.sideslip_rad};
}

std::vector<double> gnss_fields(const SensorFrame& f) {
  return {static_cast<double>(f.gnss.fix_type), static_cast<double>(f.gnss.fix_time_ns),
          f.gnss.position.latitude_deg, f.gnss.position.longitude_deg, f.gnss.position.altitude_msl_m,
          f.gnss.vel_ned_mps.x(), f.gnss.vel_ned_mps.y(), f.gnss.vel_ned_mps.z()};
}

TEST(SensorSuite, NewMaskFollowsTheConfiguredRates) {
  SensorSuite suite(suite_params(), kOrigin, kFrame_s, 1);
  int counts[5] = {};
  for (std::uint64_t k = 0; k < 100; ++k) {
    const SensorFrame& f = suite.sample(k, flight_truth(k));
    SCOPED_TRACE(k);
    EXPECT_EQ(f.frame, k);
    EXPECT_EQ(f.time_ns, static_cast<std::int64_t>(k) * 20'000'000);
    EXPECT_TRUE(f.new_mask & kSensorImu);
    EXPECT_TRUE(f.new_mask & kSensorMag);                               // 50 Hz: every frame
    EXPECT_EQ((f.new_mask & kSensorBaro) != 0, k % 2 == 0);             // 25 Hz
    EXPECT_EQ((f.new_mask & kSensorAirData) != 0, k % 5 == 0);          // 10 Hz
    EXPECT_EQ((f.new_mask & kSensorGnss) != 0, k % 5 == 0);             // 10 Hz
    for (int b = 0; b < 5; ++b) counts[b] += (f.new_mask >> b) & 1u;
  }
  EXPECT_EQ(counts[0], 100);
  EXPECT_EQ(counts[2], 50);
  EXPECT_EQ(counts[4], 20);
}

TEST(SensorSuite, SensorWithoutNewSampleKeepsItsLastValue) {
  SensorSuite suite(suite_params(), kOrigin, kFrame_s, 1);
  const SensorFrame f0 = suite.sample(0, flight_truth(0));
  for (std::uint64_t k = 1; k < 5; ++k) {
    const SensorFrame& f = suite.sample(k, flight_truth(k));
    EXPECT_EQ(f.gnss.fix_time_ns, f0.gnss.fix_time_ns);
    EXPECT_EQ(f.gnss.position.latitude_deg, f0.gnss.position.latitude_deg);
    EXPECT_EQ(f.air.differential_pressure_pa, f0.air.differential_pressure_pa);
  }
}

TEST(SensorSuite, RateThatDoesNotDivideTheFrameRateThrows) {
  for (const double rate : {15.0, 100.0, 0.0, -10.0, 7.0}) {
    SCOPED_TRACE(rate);
    SensorSuiteParams p = suite_params();
    p.gnss.rate_hz = rate;
    EXPECT_THROW(SensorSuite(p, kOrigin, kFrame_s, 1), std::invalid_argument);
    p = suite_params();
    p.barometer_rate_hz = rate;
    EXPECT_THROW(SensorSuite(p, kOrigin, kFrame_s, 1), std::invalid_argument);
  }
  SensorSuiteParams p = suite_params();
  p.air_data_rate_hz = 1.0;  // 1 Hz divides 50 Hz
  EXPECT_NO_THROW(SensorSuite(p, kOrigin, kFrame_s, 1));
}

TEST(SensorSuite, SameSeedGivesIdenticalFramesAndOtherSeedsDiffer) {
  SensorSuite a(suite_params(), kOrigin, kFrame_s, 11), b(suite_params(), kOrigin, kFrame_s, 11),
      c(suite_params(), kOrigin, kFrame_s, 12);
  for (std::uint64_t k = 0; k < 200; ++k) {
    const SensorTruth t = flight_truth(k);
    const SensorFrame fa = a.sample(k, t), fb = b.sample(k, t), fc = c.sample(k, t);
    ASSERT_EQ(imu_mag_baro_air(fa), imu_mag_baro_air(fb)) << k;
    ASSERT_EQ(gnss_fields(fa), gnss_fields(fb)) << k;
    EXPECT_EQ(fa.new_mask, fb.new_mask);
    EXPECT_NE(fa.imu.specific_force_body_mps2.x(), fc.imu.specific_force_body_mps2.x()) << k;
  }
}

TEST(SensorSuite, EachSensorHasItsOwnRandomStream) {
  SensorSuiteParams retuned = suite_params();
  retuned.gnss.horizontal_noise_m = 3.0;  // only the GNSS noise changes
  SensorSuite a(suite_params(), kOrigin, kFrame_s, 11), b(retuned, kOrigin, kFrame_s, 11);
  int gnss_differs = 0;
  for (std::uint64_t k = 0; k < 200; ++k) {
    const SensorTruth t = flight_truth(k);
    const SensorFrame fa = a.sample(k, t), fb = b.sample(k, t);
    ASSERT_EQ(imu_mag_baro_air(fa), imu_mag_baro_air(fb)) << k;
    if (fa.gnss.position.latitude_deg != fb.gnss.position.latitude_deg) ++gnss_differs;
  }
  EXPECT_EQ(gnss_differs, 200);
}

TEST(SensorSuite, StreamsAreUncorrelated) {
  // Every sensor at 50 Hz with unit noise only, so each output minus truth is one
  // stream's normal; independent streams have sample correlation with SE 1/sqrt(n).
  // Seed 0 is included because the per-sensor seeds are then multiples of the
  // splitmix64 increment, whose seeding sequences overlap shifted by one word.
  SensorSuiteParams p;
  p.imu.accel_noise_mps2 = 1.0;
  p.magnetometer.field_ned_gauss = kMunichField_gauss;
  p.magnetometer.noise_gauss = 1.0;
  p.magnetometer_rate_hz = 50.0;
  p.barometer.pressure_noise_pa = 1.0;
  p.barometer_rate_hz = 50.0;
  p.air_data.differential_pressure_noise_pa = 1.0;
  p.air_data_rate_hz = 50.0;
  p.gnss.rate_hz = 50.0;
  p.gnss.horizontal_noise_m = 1.0;
  constexpr std::size_t kN = 20000;
  const double m_m = meridian_radius_m(kOrigin.latitude_deg) + kOrigin.altitude_msl_m;
  for (const std::uint64_t seed : {0ULL, 1ULL, 0x9e3779b97f4a7c15ULL}) {
    SCOPED_TRACE(seed);
    SensorSuite suite(p, kOrigin, kFrame_s, seed);
    std::vector<std::vector<double>> x(5, std::vector<double>(kN));
    const SensorTruth t = truth_at(0.0, Vec3(40.0, 0.0, 0.0));
    const double qc = air_data::impact_pressure_pa(40.0, t.air.pressure_pa, t.air.temperature_k);
    for (std::size_t k = 0; k < kN; ++k) {
      const SensorFrame& f = suite.sample(k, t);
      x[0][k] = f.imu.specific_force_body_mps2.x();
      x[1][k] = f.magnetic_field_body_gauss.x() - kMunichField_gauss.x();
      x[2][k] = f.baro.pressure_pa - t.air.pressure_pa;
      x[3][k] = f.air.differential_pressure_pa - qc;
      x[4][k] = deg_to_rad(f.gnss.position.latitude_deg - kOrigin.latitude_deg) * m_m;
    }
    for (int i = 0; i < 5; ++i) {
      for (int j = i + 1; j < 5; ++j) {
        EXPECT_NEAR(correlation(x[i], x[j]), 0.0, 4.5 / std::sqrt(static_cast<double>(kN)))
            << "streams " << i << ", " << j;
      }
    }
  }
}

TEST(SensorSuite, GnssOutageClearsTheFix) {
  SensorSuite suite(suite_params(), kOrigin, kFrame_s, 1);
  std::uint64_t k = 0;
  for (; k < 10; ++k) suite.sample(k, flight_truth(k));
  EXPECT_EQ(suite.last().gnss.fix_type, 3);
  suite.faults().gnss_outage = true;
  for (; k < 20; ++k) {
    const SensorFrame& f = suite.sample(k, flight_truth(k));
    if (f.new_mask & kSensorGnss) {
      EXPECT_EQ(f.gnss.fix_type, 0);
      EXPECT_EQ(f.gnss.satellites, 0);
    }
  }
  suite.faults().gnss_outage = false;
  for (; k < 30; ++k) suite.sample(k, flight_truth(k));
  EXPECT_EQ(suite.last().gnss.fix_type, 3);
  EXPECT_EQ(suite.last().gnss.satellites, 12);
}

TEST(SensorSuite, GyroBiasFaultAddsToTheRate) {
  SensorSuite clean(suite_params(), kOrigin, kFrame_s, 3), faulty(suite_params(), kOrigin, kFrame_s, 3);
  faulty.faults().gyro_bias_radps = 0.01;
  for (std::uint64_t k = 0; k < 50; ++k) {
    const SensorTruth t = flight_truth(k);
    const SensorFrame fc = clean.sample(k, t), ff = faulty.sample(k, t);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(ff.imu.angular_rate_body_radps[a] - fc.imu.angular_rate_body_radps[a], 0.01, 1e-15);
    }
    EXPECT_EQ(ff.imu.specific_force_body_mps2, fc.imu.specific_force_body_mps2);
  }
}

TEST(SensorSuite, BlockedPitotFreezesPressureButVanesStillRead) {
  SensorSuiteParams p = suite_params();
  p.air_data.differential_pressure_noise_pa = 0.0;
  p.air_data.vane_noise_rad = 0.0;
  p.air_data_rate_hz = 50.0;
  SensorSuite suite(p, kOrigin, kFrame_s, 1);
  SensorTruth slow = truth_at(0.0, Vec3(40.0, 0.0, 0.0));
  SensorTruth fast = truth_at(0.0, Vec3(60.0, 0.0, 5.0));
  const double qc_slow = air_data::impact_pressure_pa(40.0, slow.air.pressure_pa, slow.air.temperature_k);
  const double qc_fast = air_data::impact_pressure_pa(fast.vel_air_body_mps.norm(), fast.air.pressure_pa,
                                                      fast.air.temperature_k);
  std::uint64_t k = 0;
  for (; k < 5; ++k) suite.sample(k, slow);
  suite.faults().air_data_blocked = true;
  for (; k < 10; ++k) {
    const SensorFrame& f = suite.sample(k, fast);
    EXPECT_EQ(f.air.differential_pressure_pa, qc_slow);
    EXPECT_NEAR(f.air.indicated_airspeed_mps, 40.0, 1e-9);  // sea-level ISA: IAS = TAS
    EXPECT_NEAR(f.air.angle_of_attack_rad, std::atan2(5.0, 60.0), 1e-15);
  }
  suite.faults().air_data_blocked = false;
  const SensorFrame& f = suite.sample(k, fast);
  EXPECT_EQ(f.air.differential_pressure_pa, qc_fast);
  EXPECT_NEAR(f.air.true_airspeed_mps, fast.vel_air_body_mps.norm(), 1e-9);
}

// ---------------------------------------------------------------- Sensor YAML

std::string shipped_text() {
  std::ifstream in(kSensorFile);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The shipped file with one piece of text replaced, written to a file of its own
// (ctest runs tests as parallel processes).
std::string variant(const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string("evtol_sensor_config_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(SensorConfig, ShippedHilDefaultLoads) {
  const SensorSuiteParams p = load_sensor_file(kSensorFile.string());
  EXPECT_EQ(p.imu.accel_noise_mps2, 0.011);
  EXPECT_EQ(p.imu.gyro_bias_walk_radps_per_sqrt_s, 2e-5);
  EXPECT_EQ(p.magnetometer.field_ned_gauss, Vec3(0.213, 0.015, 0.436));
  EXPECT_EQ(p.magnetometer_rate_hz, 50.0);
  EXPECT_EQ(p.barometer.pressure_bias_pa, 50.0);
  EXPECT_TRUE(p.air_data.vanes);
  EXPECT_EQ(p.air_data.vane_noise_rad, 0.0035);
  EXPECT_EQ(p.gnss.rate_hz, 10.0);
  EXPECT_EQ(p.gnss.latency_s, 0.1);
  EXPECT_EQ(p.gnss.satellites, 14);
  // The comment in the file: 48.5 uT total near Munich, inclination 64 deg.
  EXPECT_NEAR(p.magnetometer.field_ned_gauss.norm(), 0.485, 0.005);
  const Vec3& B = p.magnetometer.field_ned_gauss;
  EXPECT_NEAR(rad_to_deg(std::atan2(B.z(), std::hypot(B.x(), B.y()))), 64.0, 0.5);
  // The shipped rates all divide the 50 Hz frame rate.
  EXPECT_NO_THROW(SensorSuite(p, kOrigin, kFrame_s, 1));
}

TEST(SensorConfig, MissingKeyNamesTheKeyPath) {
  const std::string path = variant("    latency_s: 0.1\n", "");
  const std::string msg = test::config_error_of([&] { load_sensor_file(path); });
  EXPECT_NE(msg.find(path + ": sensors.gnss: missing required key 'latency_s'"), std::string::npos) << msg;
}

TEST(SensorConfig, UnknownKeyNamesTheKeyPath) {
  const std::string path = variant("    gyro_noise_radps: 0.0007\n",
                                   "    gyro_noise_radps: 0.0007\n    gyro_noise_rad: 0.0007\n");
  const std::string msg = test::config_error_of([&] { load_sensor_file(path); });
  EXPECT_NE(msg.find(path + ": sensors.imu.gyro_noise_rad: unknown key 'gyro_noise_rad'"), std::string::npos)
      << msg;
}

TEST(SensorConfig, BadValuesAreErrors) {
  const auto error = [](const std::string& yaml) {
    return test::config_error_of([&] {
      MapReader root(ConfigNode::from_string(yaml, "inline.yaml"));
      read_sensor_suite(root.required("sensors"));
    });
  };
  std::string text = shipped_text();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  // Field given in microtesla instead of gauss.
  std::string msg = error(replaced("[0.213, 0.015, 0.436]", "[21.3, 1.5, 43.6]"));
  EXPECT_NE(msg.find("inline.yaml: sensors.magnetometer.field_ned_gauss: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("check the unit"), std::string::npos) << msg;
  msg = error(replaced("[0.213, 0.015, 0.436]", "[0.213, 0.015]"));
  EXPECT_NE(msg.find("sensors.magnetometer.field_ned_gauss: expected [north, east, down]"), std::string::npos)
      << msg;
  msg = error(replaced("\n    pressure_noise_pa: 1.5", "\n    pressure_noise_pa: -1.5"));
  EXPECT_NE(msg.find("sensors.barometer.pressure_noise_pa: must be >= 0, got -1.5"), std::string::npos)
      << msg;
  msg = error(replaced("vanes: true", "vanes: 2"));
  EXPECT_NE(msg.find("sensors.air_data.vanes: expected true or false"), std::string::npos) << msg;
  msg = error(replaced("satellites: 14", "satellites: 0"));
  EXPECT_NE(msg.find("sensors.gnss.satellites: must be a positive integer"), std::string::npos) << msg;
}

}  // namespace
}  // namespace evtol
