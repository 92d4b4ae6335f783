#pragma once
// MIL-F-8785C turbulence over an airframe: the point model of turbulence_point.h as a
// linear wind field about the centre of gravity. The linear components u, v, w are the
// wind at the centre of gravity; the angular components are the field's gradients over the
// aircraft (8785C sec. 3.7.2.2 and its Dryden angular spectra; Etkin, Dynamics of
// Atmospheric Flight, sec. 13.5):
//   p_g = dw_g/dy,   q_g = dw_g/dx,   r_g = -dv_g/dx
// in the turbulence axes: x along the horizontal velocity relative to the air plus
// min_speed_mps along the heading (the track in flight, the heading in a hover; continuous
// between), z down, y = z x x. So the wind at a point r from the centre
// of gravity is
//   wind(r) = wind_cg + G r,   G = R_t [[0, 0, 0], [-r_g, 0, 0], [q_g, p_g, 0]] R_t^T  (NED)
// which every component samples where it is: each blade element, each lattice control
// point (aircraft.cpp). The field is correlated over the airframe only as far as a linear
// field goes: eddies smaller than the span are in p_g's spectrum (8785C's one-dimensional
// form), not resolved along the blades.
//
// The axes are horizontal: 8785C's low-altitude turbulence is defined in axes aligned with
// the mean wind with w vertical; above 2000 ft its axes are the body's, which differ by the
// flight-path angle (a few degrees in the flights here). The intensities and lengths come
// from mil_f_8785c_scales at the centre of gravity's height; the field passes the point at
// the speed relative to the air, at least min_speed_mps (a hovering aircraft still sees
// the field blow past with the mean wind: turbulence_point.h).

#include <cstdint>
#include <optional>

#include "sim_core/environment/turbulence_field.h"
#include "sim_core/environment/turbulence_point.h"
#include "sim_core/environment/turbulence_scales.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct AirframeTurbulenceParams {
  TurbulenceForm form = TurbulenceForm::kDryden;
  TurbulenceLevel level = TurbulenceLevel::kLight;
  std::optional<double> wind_at_20ft_mps;  // the low-altitude intensity's W20 instead of the level's
  double wing_span_m = 0.0;                // b of the angular spectra, > 0
  double min_speed_mps = 2.0;              // > 0
  std::uint64_t seed = 0;
  // Set: a frozen field instead of the point model (field_turbulence.h).
  std::optional<TurbulenceFieldGrid> field;
};

struct TurbulentAir {
  Vec3 wind_ned_mps = Vec3::Zero();             // at the centre of gravity
  Mat3 gradient_ned_per_s = Mat3::Zero();       // d wind / d position, NED
  TurbulenceSample sample;                      // u, v, w and p, q, r in the turbulence axes
  TurbulenceScales scales;                      // the ones used for the step
};

class AirframeTurbulence {
 public:
  // Throws std::invalid_argument naming the parameter (span or minimum speed <= 0, a
  // negative W20).
  explicit AirframeTurbulence(const AirframeTurbulenceParams& p);

  // Advances the field by dt_s: the aircraft at height_agl_m moving at vel_air_ned_mps
  // relative to the mean air (the deterministic wind), heading_rad its heading.
  const TurbulentAir& step(double dt_s, double height_agl_m, const Vec3& vel_air_ned_mps, double heading_rad);
  const TurbulentAir& air() const { return air_; }

 private:
  AirframeTurbulenceParams p_;
  TurbulencePoint point_;
  TurbulentAir air_;
};

const char* to_string(TurbulenceForm f);
const char* to_string(TurbulenceLevel l);

}  // namespace evtol
