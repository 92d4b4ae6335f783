#include "sim_core/environment/field_turbulence.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evtol {
namespace {

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

}  // namespace

TurbulenceScales FieldTurbulence::scales_at(double height_agl_m) const {
  return p_.wind_at_20ft_mps ? mil_f_8785c_scales(height_agl_m, p_.form, p_.level, *p_.wind_at_20ft_mps)
                             : mil_f_8785c_scales(height_agl_m, p_.form, p_.level);
}

FieldTurbulence::FieldTurbulence(const AirframeTurbulenceParams& p, const Vec3& mean_wind_at_reference_ned_mps) : p_(p) {
  if (!p.field) throw std::invalid_argument("turbulence field: no grid given");
  if (!(p.field->reference_height_m > 0.0) || !std::isfinite(p.field->reference_height_m)) {
    throw std::invalid_argument("turbulence field: reference_height_m must be positive (got " +
                                std::to_string(p.field->reference_height_m) + ")");
  }
  if (!(p.min_speed_mps > 0.0)) throw std::invalid_argument("turbulence: min_speed_mps must be positive");
  if (p.wind_at_20ft_mps && !(*p.wind_at_20ft_mps >= 0.0 && std::isfinite(*p.wind_at_20ft_mps))) {
    throw std::invalid_argument("turbulence: wind_20ft_mps must be finite and >= 0");
  }
  reference_ = scales_at(p.field->reference_height_m);
  TurbulenceFieldParams f;
  f.form = p.form;
  f.scales = reference_;
  f.cells = p.field->cells;
  f.spacing_m = p.field->spacing_m;
  f.line_cells = p.field->line_cells;
  f.seed = p.seed;
  field_ = std::make_shared<const FrozenTurbulenceField>(f);
  const Vec3 w = horizontal(mean_wind_at_reference_ned_mps);
  if (w.norm() > 1e-9) box_x_ned_ = w.normalized();
  Mat3 R_ned_box;  // columns: box x, y, z in NED (z down, y = z x x)
  R_ned_box.col(0) = box_x_ned_;
  R_ned_box.col(2) = Vec3::UnitZ();
  R_ned_box.col(1) = Vec3::UnitZ().cross(box_x_ned_);
  view_.field = field_;
  view_.R_box_ned = R_ned_box.transpose();
}

void FieldTurbulence::restart() {
  displacement_ned_m_ = Vec3::Zero();
  view_.air_displacement_ned_m = Vec3::Zero();
  view_.intensity_scale = Vec3::Ones();
  view_.reference_wind_ned_mps = Vec3::Zero();
  air_ = TurbulentAir{};
}

const TurbulentAir& FieldTurbulence::step(double dt_s, double height_agl_m, const Vec3& pos_ned_m,
                                          const Vec3& mean_wind_at_reference_ned_mps) {
  air_.scales = scales_at(height_agl_m);
  const auto ratio = [](double now, double ref) { return ref > 0.0 ? now / ref : 0.0; };
  view_.intensity_scale = Vec3(ratio(air_.scales.sigma_u_mps, reference_.sigma_u_mps),
                               ratio(air_.scales.sigma_v_mps, reference_.sigma_v_mps),
                               ratio(air_.scales.sigma_w_mps, reference_.sigma_w_mps));
  view_.air_displacement_ned_m = displacement_ned_m_;
  view_.reference_wind_ned_mps = Vec3::Zero();
  air_.wind_ned_mps = view_.wind_ned_mps(pos_ned_m);
  view_.reference_wind_ned_mps = air_.wind_ned_mps;
  air_.gradient_ned_per_s = Mat3::Zero();
  air_.sample.velocity_mps = view_.R_box_ned * air_.wind_ned_mps;
  air_.sample.rate_radps = Vec3::Zero();
  // The air moves on with the mean wind, at least min_speed_mps (header).
  const Vec3 w = horizontal(mean_wind_at_reference_ned_mps);
  const double speed = w.norm();
  const Vec3 advection = speed >= p_.min_speed_mps ? w : Vec3(p_.min_speed_mps * (speed > 1e-9 ? Vec3(w / speed) : box_x_ned_));
  displacement_ned_m_ += dt_s * advection;
  return air_;
}

}  // namespace evtol
