#pragma once
// Shared by the sensor tests: the WGS-84 radii restated (so a test does not share the
// code's constants), sample statistics, and a truth at an ISA altitude.

#include <cmath>
#include <filesystem>
#include <vector>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/frames.h"
#include "sim_core/math/units.h"
#include "sim_core/sensors/sensor_truth.h"

namespace evtol::test {

inline const std::filesystem::path kSensorFile =
    std::filesystem::path(EVTOL_SOURCE_DIR) / "config" / "sensors" / "hil_default.yaml";

// WGS-84 (NIMA TR8350.2), restated here so the test does not share the code's constants.
inline constexpr double kWgsA_m = 6378137.0;
inline constexpr double kWgsE2 = 6.69437999014e-3;

inline double meridian_radius_m(double lat_deg) {
  const double s = std::sin(deg_to_rad(lat_deg));
  return kWgsA_m * (1.0 - kWgsE2) / std::pow(1.0 - kWgsE2 * s * s, 1.5);
}

inline double prime_vertical_radius_m(double lat_deg) {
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

// A mid-latitude Earth field, NED, gauss (Munich, about 48 N 11.6 E).
inline const Vec3 kMunichField_gauss(0.213, 0.015, 0.436);

// Standard errors of the sample mean and sample standard deviation of n normals.
inline double se_mean(double sigma, long n) { return sigma / std::sqrt(static_cast<double>(n)); }
inline double se_stddev(double sigma, long n) { return sigma / std::sqrt(2.0 * static_cast<double>(n)); }

inline double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  Stats sa, sb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa.add(a[i]);
    sb.add(b[i]);
  }
  double c = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) c += (a[i] - sa.mean()) * (b[i] - sb.mean());
  return c / (static_cast<double>(a.size() - 1) * sa.stddev() * sb.stddev());
}

inline SensorTruth truth_at(double altitude_m, const Vec3& vel_air_body_mps = Vec3::Zero(),
                     double temperature_offset_k = 0.0) {
  SensorTruth t;
  t.pos_ned_m = Vec3(0.0, 0.0, -altitude_m);
  t.vel_air_body_mps = vel_air_body_mps;
  t.air = isa(altitude_m, temperature_offset_k);
  return t;
}

}  // namespace evtol::test
