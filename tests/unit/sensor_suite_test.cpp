// The sensor suite (sim_core/sensors/sensor_suite.h: rates, seeds, faults) and the sensor
// YAML loader.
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
#include "sim_core/math/random.h"
#include "sim_core/sensors/sensor_suite.h"

#include "support/sensor_test_support.h"

namespace evtol {
namespace {

using namespace evtol::test;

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
  suite.faults().set(SensorChannel::kGnss, SensorFaultMode::kDropout, 0.0, 0.0, 0, suite.last());
  for (; k < 20; ++k) {
    const SensorFrame& f = suite.sample(k, flight_truth(k));
    if (f.new_mask & kSensorGnss) {
      EXPECT_EQ(f.gnss.fix_type, 0);
      EXPECT_EQ(f.gnss.satellites, 0);
    }
  }
  suite.faults().clear(SensorChannel::kGnss, SensorFaultMode::kDropout);
  for (; k < 30; ++k) suite.sample(k, flight_truth(k));
  EXPECT_EQ(suite.last().gnss.fix_type, 3);
  EXPECT_EQ(suite.last().gnss.satellites, 12);
}

TEST(SensorSuite, GyroBiasFaultAddsToTheRate) {
  SensorSuite clean(suite_params(), kOrigin, kFrame_s, 3), faulty(suite_params(), kOrigin, kFrame_s, 3);
  faulty.faults().set(SensorChannel::kGyro, SensorFaultMode::kBias, 0.01, 0.0, 0, faulty.last());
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
  suite.faults().set(SensorChannel::kAirspeed, SensorFaultMode::kFreeze, 0.0, 0.0, 0, suite.last());
  for (; k < 10; ++k) {
    const SensorFrame& f = suite.sample(k, fast);
    EXPECT_EQ(f.air.differential_pressure_pa, qc_slow);
    EXPECT_NEAR(f.air.indicated_airspeed_mps, 40.0, 1e-9);  // sea-level ISA: IAS = TAS
    EXPECT_NEAR(f.air.angle_of_attack_rad, std::atan2(5.0, 60.0), 1e-15);
  }
  suite.faults().clear(SensorChannel::kAirspeed, SensorFaultMode::kFreeze);
  const SensorFrame& f = suite.sample(k, fast);
  EXPECT_EQ(f.air.differential_pressure_pa, qc_fast);
  EXPECT_NEAR(f.air.true_airspeed_mps, fast.vel_air_body_mps.norm(), 1e-9);
}

// The fault catalogue's sensor modes (sensor_faults.h), each on every channel, against a
// twin suite with the same seed and no fault: what each mode adds is exactly what it says.
// The quantity a channel's fault moves, per axis (gnss: north, east, down in metres).
Vec3 faulted_quantity(SensorChannel c, const SensorFrame& f) {
  switch (c) {
    case SensorChannel::kAccel: return f.imu.specific_force_body_mps2;
    case SensorChannel::kGyro: return f.imu.angular_rate_body_radps;
    case SensorChannel::kMagnetometer: return f.magnetic_field_body_gauss;
    case SensorChannel::kBarometer: return Vec3::Constant(f.baro.pressure_pa);
    case SensorChannel::kAirspeed: return Vec3::Constant(f.air.differential_pressure_pa);
    case SensorChannel::kGnss: {
      const double m_per_deg = deg_to_rad(1.0) * 6.37e6;  // near enough for differences of metres
      return {f.gnss.position.latitude_deg * m_per_deg,
              f.gnss.position.longitude_deg * m_per_deg * std::cos(deg_to_rad(kOrigin.latitude_deg)),
              -f.gnss.position.altitude_msl_m};
    }
  }
  return Vec3::Zero();
}

std::uint32_t bit_of(SensorChannel c) {
  switch (c) {
    case SensorChannel::kAccel:
    case SensorChannel::kGyro: return kSensorImu;
    case SensorChannel::kMagnetometer: return kSensorMag;
    case SensorChannel::kBarometer: return kSensorBaro;
    case SensorChannel::kAirspeed: return kSensorAirData;
    case SensorChannel::kGnss: return kSensorGnss;
  }
  return 0;
}

class SensorFaultModes : public ::testing::TestWithParam<SensorChannel> {};

TEST_P(SensorFaultModes, EachModeDoesWhatItSays) {
  const SensorChannel c = GetParam();
  const bool gnss = c == SensorChannel::kGnss;
  const double tol = gnss ? 0.05 : 1e-9;  // gnss: metres through degrees
  const auto twins = [&](SensorFaultMode m, double value, double probability, int frames, auto check) {
    SensorSuite clean(suite_params(), kOrigin, kFrame_s, 9), faulty(suite_params(), kOrigin, kFrame_s, 9);
    std::uint64_t k = 0;
    for (; k < 10; ++k) clean.sample(k, flight_truth(k)), faulty.sample(k, flight_truth(k));
    const SensorFrame before = faulty.last();
    faulty.faults().set(c, m, value, probability, flight_truth(k).time_ns, faulty.last());
    for (int n = 0; n < frames; ++n, ++k) {
      const SensorFrame& fc = clean.sample(k, flight_truth(k));
      const SensorFrame& ff = faulty.sample(k, flight_truth(k));
      check(fc, ff, before, static_cast<double>(n) * kFrame_s);
    }
  };
  const double v = gnss ? 7.0 : 0.5;
  twins(SensorFaultMode::kBias, v, 0.0, 20, [&](const SensorFrame& fc, const SensorFrame& ff, const SensorFrame&, double) {
    const Vec3 d = faulted_quantity(c, ff) - faulted_quantity(c, fc);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(d[a], v, tol) << to_string(c) << " bias axis " << a;
  });
  twins(SensorFaultMode::kDrift, v, 0.0, 50, [&](const SensorFrame& fc, const SensorFrame& ff, const SensorFrame&, double t) {
    if (!(ff.new_mask & bit_of(c))) return;  // drift shows in new samples
    const Vec3 d = faulted_quantity(c, ff) - faulted_quantity(c, fc);
    EXPECT_NEAR(d.x(), v * t, tol) << to_string(c) << " drift at " << t << " s";
  });
  twins(SensorFaultMode::kFreeze, 0.0, 0.0, 20, [&](const SensorFrame&, const SensorFrame& ff, const SensorFrame& b, double) {
    EXPECT_EQ(faulted_quantity(c, ff), faulted_quantity(c, b)) << to_string(c) << " freeze";
  });
  twins(SensorFaultMode::kDropout, 0.0, 0.0, 20, [&](const SensorFrame&, const SensorFrame& ff, const SensorFrame& b, double) {
    if (gnss) {
      EXPECT_EQ(ff.gnss.fix_type, 0);
    } else {
      EXPECT_EQ(faulted_quantity(c, ff), faulted_quantity(c, b)) << to_string(c) << " dropout holds";
      if (c != SensorChannel::kAccel && c != SensorChannel::kGyro) {
        EXPECT_EQ(ff.new_mask & bit_of(c), 0u);
      }
    }
  });
  // Spikes: on about `probability` of the new samples, +-value on each axis.
  int spikes = 0, samples = 0;
  twins(SensorFaultMode::kSpikes, 50.0, 0.2, 1500, [&](const SensorFrame& fc, const SensorFrame& ff, const SensorFrame&, double) {
    if (!(ff.new_mask & bit_of(c))) return;
    ++samples;
    const double d = faulted_quantity(c, ff).x() - faulted_quantity(c, fc).x();
    if (std::abs(d) > 1.0) {
      ++spikes;
      EXPECT_NEAR(std::abs(d), 50.0, gnss ? 0.5 : 1e-9);
    }
  });
  EXPECT_NEAR(static_cast<double>(spikes) / samples, 0.2, 4.0 * std::sqrt(0.2 * 0.8 / samples)) << to_string(c);
  // Noise scale 3: the difference has the model's sigma times sqrt(9 - 1).
  test::Stats extra;
  twins(SensorFaultMode::kNoiseScale, 3.0, 0.0, 3000, [&](const SensorFrame& fc, const SensorFrame& ff, const SensorFrame&, double) {
    if (ff.new_mask & bit_of(c)) extra.add(faulted_quantity(c, ff).x() - faulted_quantity(c, fc).x());
  });
  const SensorSuiteParams p = suite_params();
  const double sigma[] = {p.imu.accel_noise_mps2,      p.imu.gyro_noise_radps,
                          p.magnetometer.noise_gauss,  p.barometer.pressure_noise_pa,
                          p.air_data.differential_pressure_noise_pa,
                          std::max(p.gnss.horizontal_noise_m, p.gnss.vertical_noise_m)};
  const double want = sigma[static_cast<int>(c)] * std::sqrt(8.0);
  EXPECT_NEAR(extra.stddev(), want, 5.0 * want / std::sqrt(2.0 * static_cast<double>(extra.count())) + (gnss ? 0.05 : 0.0)) << to_string(c);
}

INSTANTIATE_TEST_SUITE_P(EveryChannel, SensorFaultModes,
                         ::testing::Values(SensorChannel::kAccel, SensorChannel::kGyro, SensorChannel::kMagnetometer,
                                           SensorChannel::kBarometer, SensorChannel::kAirspeed, SensorChannel::kGnss),
                         [](const ::testing::TestParamInfo<SensorChannel>& i) { return std::string(to_string(i.param)); });

TEST(SensorFaults, ValuesOutOfRangeAreRefusedNamingThem) {
  SensorSuite s(suite_params(), kOrigin, kFrame_s, 1);
  EXPECT_THROW(s.faults().set(SensorChannel::kGyro, SensorFaultMode::kNoiseScale, 0.5, 0.0, 0, s.last()),
               std::invalid_argument);
  EXPECT_THROW(s.faults().set(SensorChannel::kGyro, SensorFaultMode::kSpikes, 1.0, 0.0, 0, s.last()), std::invalid_argument);
  EXPECT_THROW(s.faults().set(SensorChannel::kGyro, SensorFaultMode::kBias, std::nan(""), 0.0, 0, s.last()),
               std::invalid_argument);
  EXPECT_FALSE(s.faults().any());
}

// ---------------------------------------------------------------- Sensor YAML

std::string shipped_text() {
  std::ifstream in(kSensorFile);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The shipped file with one piece of text replaced, written to a file of its own
// (ctest runs tests as parallel processes).
std::string sensor_variant(const std::string& from, const std::string& to) {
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
  const std::string path = sensor_variant("    latency_s: 0.1\n", "");
  const std::string msg = test::config_error_of([&] { load_sensor_file(path); });
  EXPECT_NE(msg.find(path + ": sensors.gnss: missing required key 'latency_s'"), std::string::npos) << msg;
}

TEST(SensorConfig, UnknownKeyNamesTheKeyPath) {
  const std::string path = sensor_variant("    gyro_noise_radps: 0.0007\n",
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
