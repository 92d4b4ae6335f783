#pragma once
// Pitot-static air data and optional alpha/beta vanes.
// Impact pressure from the isentropic relation (subsonic, Anderson, "Modern
// Compressible Flow", eq. 3.29):  qc = p [(1 + (gamma-1)/2 M^2)^(gamma/(gamma-1)) - 1],
// with M from the whole airspeed (a pitot reads total pressure within a few per cent
// up to about 20 deg of misalignment, so the flow angle is ignored). The air-data
// computer inverts it:
//   calibrated (indicated, no position error) airspeed with sea-level p0, a0,
//   true airspeed with the local static pressure and temperature.
// Noise is white on qc; vanes read alpha = atan2(w, u), beta = asin(v / V) of the
// aircraft's velocity relative to the air, plus white noise.

#include <cmath>

#include "sim_core/sensors/random.h"
#include "sim_core/sensors/sensor_truth.h"

namespace evtol {

struct AirDataParams {
  double differential_pressure_noise_pa = 0.0;
  bool vanes = false;
  double vane_noise_rad = 0.0;
};

struct AirDataMeasurement {
  double differential_pressure_pa = 0.0, indicated_airspeed_mps = 0.0, true_airspeed_mps = 0.0;
  double angle_of_attack_rad = 0.0, sideslip_rad = 0.0;
};

namespace air_data {
inline constexpr double kGamma = 1.4;
inline constexpr double kR_jpkgk = 287.05287;
inline constexpr double kP0_pa = 101325.0;
inline constexpr double kT0_k = 288.15;

inline double impact_pressure_pa(double airspeed_mps, double static_pressure_pa, double temperature_k) {
  const double mach = airspeed_mps / std::sqrt(kGamma * kR_jpkgk * temperature_k);
  return static_pressure_pa * (std::pow(1.0 + 0.5 * (kGamma - 1.0) * mach * mach, kGamma / (kGamma - 1.0)) - 1.0);
}

// Speed whose isentropic impact pressure at (p, T) is qc; zero for qc <= 0.
inline double airspeed_from_impact_pressure(double qc_pa, double static_pressure_pa, double temperature_k) {
  if (!(qc_pa > 0.0)) return 0.0;
  const double m2 = 2.0 / (kGamma - 1.0) * (std::pow(qc_pa / static_pressure_pa + 1.0, (kGamma - 1.0) / kGamma) - 1.0);
  return std::sqrt(m2 * kGamma * kR_jpkgk * temperature_k);
}
}  // namespace air_data

class AirData {
 public:
  AirData(const AirDataParams& p, std::uint64_t seed) : p_(p), rng_(seed) {}

  AirDataMeasurement measure(const SensorTruth& t) {
    const Vec3& v = t.vel_air_body_mps;
    const double speed = v.norm();
    AirDataMeasurement m;
    m.differential_pressure_pa =
        air_data::impact_pressure_pa(speed, t.air.pressure_pa, t.air.temperature_k) +
        rng_.normal(p_.differential_pressure_noise_pa);
    m.indicated_airspeed_mps = air_data::airspeed_from_impact_pressure(m.differential_pressure_pa,
                                                                       air_data::kP0_pa, air_data::kT0_k);
    m.true_airspeed_mps = air_data::airspeed_from_impact_pressure(m.differential_pressure_pa,
                                                                  t.air.pressure_pa, t.air.temperature_k);
    if (p_.vanes) {
      m.angle_of_attack_rad = std::atan2(v.z(), v.x()) + rng_.normal(p_.vane_noise_rad);
      m.sideslip_rad = (speed > 0.0 ? std::asin(v.y() / speed) : 0.0) + rng_.normal(p_.vane_noise_rad);
    }
    return m;
  }

 private:
  AirDataParams p_;
  Random rng_;
};

}  // namespace evtol
