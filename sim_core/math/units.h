#pragma once
// Unit conversions and physical constants. SI everywhere inside the library;
// degrees and rpm exist only at the edges (config keys, CLI, printed tables).

#include <cmath>
#include <numbers>

namespace evtol {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

// Standard gravity, ISO 80000-3 / ISA (ICAO Doc 7488).
inline constexpr double kGravity_mps2 = 9.80665;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
constexpr double rpm_to_radps(double rpm) { return rpm * 2.0 * kPi / 60.0; }
constexpr double radps_to_rpm(double radps) { return radps * 60.0 / (2.0 * kPi); }

// An angle brought into [-pi, pi] (the IEEE remainder, exact).
inline double wrap_pi(double angle_rad) { return std::remainder(angle_rad, 2.0 * kPi); }

}  // namespace evtol
