#include "sim_core/environment/airframe_turbulence.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evtol {

const char* to_string(TurbulenceForm f) { return f == TurbulenceForm::kDryden ? "dryden" : "von_karman"; }

const char* to_string(TurbulenceLevel l) {
  switch (l) {
    case TurbulenceLevel::kLight: return "light";
    case TurbulenceLevel::kModerate: return "moderate";
    case TurbulenceLevel::kSevere: return "severe";
  }
  return "?";
}

namespace {

TurbulencePointParams point_params(const AirframeTurbulenceParams& p) {
  if (p.wind_at_20ft_mps && !(*p.wind_at_20ft_mps >= 0.0)) {
    throw std::invalid_argument("turbulence: wind_20ft_mps must be >= 0 (got " + std::to_string(*p.wind_at_20ft_mps) +
                                ")");
  }
  TurbulencePointParams t;
  t.form = p.form;
  t.wing_span_m = p.wing_span_m;
  t.min_speed_mps = p.min_speed_mps;
  return t;
}

}  // namespace

AirframeTurbulence::AirframeTurbulence(const AirframeTurbulenceParams& p) : p_(p), point_(point_params(p), p.seed) {}

const TurbulentAir& AirframeTurbulence::step(double dt_s, double height_agl_m, const Vec3& vel_air_ned_mps,
                                             double heading_rad) {
  air_.scales = p_.wind_at_20ft_mps ? mil_f_8785c_scales(height_agl_m, p_.form, p_.level, *p_.wind_at_20ft_mps)
                                    : mil_f_8785c_scales(height_agl_m, p_.form, p_.level);
  air_.sample = point_.step(dt_s, vel_air_ned_mps.norm(), air_.scales);
  // The turbulence axes: x along the horizontal air-relative velocity plus min_speed_mps
  // along the heading (header): continuous from hover to cruise.
  const double track = std::atan2(vel_air_ned_mps.y() + p_.min_speed_mps * std::sin(heading_rad),
                                  vel_air_ned_mps.x() + p_.min_speed_mps * std::cos(heading_rad));
  const double c = std::cos(track), s = std::sin(track);
  Mat3 R_ned_t;
  R_ned_t << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  const TurbulenceSample& t = air_.sample;
  air_.wind_ned_mps = R_ned_t * t.velocity_mps;
  Mat3 G = Mat3::Zero();  // rows: d(u, v, w); columns: d/d(x, y, z)
  G(1, 0) = -t.rate_radps.z();
  G(2, 0) = t.rate_radps.y();
  G(2, 1) = t.rate_radps.x();
  air_.gradient_ned_per_s = R_ned_t * G * R_ned_t.transpose();
  return air_;
}

}  // namespace evtol
