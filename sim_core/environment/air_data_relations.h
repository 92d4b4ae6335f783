#pragma once
// The pitot-static relations an air-data computer and every codec that reports airspeed
// share. Impact pressure from the isentropic relation (subsonic, Anderson, "Modern
// Compressible Flow", eq. 3.29):  qc = p [(1 + (gamma-1)/2 M^2)^(gamma/(gamma-1)) - 1];
// calibrated airspeed is its inverse with sea-level p0, T0, true airspeed with the local
// static pressure and temperature.

#include <cmath>

namespace evtol::air_data {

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

}  // namespace evtol::air_data
