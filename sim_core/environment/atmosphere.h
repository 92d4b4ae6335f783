#pragma once
// International Standard Atmosphere (ISO 2533:1975 / ICAO Doc 7488, identical to the
// US Standard Atmosphere 1976 below 32 km): troposphere (lapse -6.5 K/km) to 11 km
// geopotential, isothermal lower stratosphere to 20 km, +0.001 K/m to 32 km.
// Inputs are geopotential altitude and an optional temperature offset (ISA+dT day).

namespace evtol {

struct AtmosphereSample {
  double temperature_k;
  double pressure_pa;
  double density_kgpm3;
  double speed_of_sound_mps;
  double dynamic_viscosity_pas;  // Sutherland's law
};

// Valid for altitude_m in [-2000, 32000]; outside it throws std::out_of_range,
// because extrapolating the layer equations silently would be wrong physics.
AtmosphereSample isa(double altitude_m, double temperature_offset_k = 0.0);

// Pressure altitude: the ISA altitude at which the standard pressure equals
// pressure_pa (what a barometric altimeter set to 1013.25 hPa shows). Throws
// std::out_of_range outside the same altitude range.
double isa_pressure_altitude(double pressure_pa);

}  // namespace evtol
