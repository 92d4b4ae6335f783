#pragma once
// MIL-F-8785C turbulence as a frozen field over a flight (turbulence_field.h): what a
// scenario's `turbulence: {..., field: {...}}` block flies in, in place of the point model
// of airframe_turbulence.h.
//
// - Drawn once, with the scales of the level (or W20) at the grid's reference height, box x
//   along the direction the mean wind at that height blows toward at the start (north in
//   calm air): 8785C's low-altitude axes.
// - Carried with the mean wind at the reference height, at least min_speed_mps along it
//   (along box x in calm air): a hovering aircraft in calm air still sees the eddies pass,
//   as the point model's min_speed_mps does.
// - Each step, each component's intensity scaled by 8785C's at the centre of gravity's
//   height over the reference's (the lengths stay the reference's: a flight that spans
//   heights far from it is the point model's).
// The step's wind at the centre of gravity is TurbulentAir::wind_ned_mps (no gradient: the
// components read the field where they are through view()).

#include <memory>

#include "sim_core/environment/airframe_turbulence.h"
#include "sim_core/environment/turbulence_field.h"

namespace evtol {

class FieldTurbulence {
 public:
  // p.field must be set. Throws std::invalid_argument naming the bad parameter.
  FieldTurbulence(const AirframeTurbulenceParams& p, const Vec3& mean_wind_at_reference_ned_mps);

  // Back to the start: the same field, the air not yet moved.
  void restart();

  // The air over the step starting now, for the centre of gravity at pos_ned_m, height_agl_m
  // above the ground, with the mean wind at the reference height mean_wind_at_reference_ned_mps;
  // then the air moves on by dt_s.
  const TurbulentAir& step(double dt_s, double height_agl_m, const Vec3& pos_ned_m,
                           const Vec3& mean_wind_at_reference_ned_mps);
  const TurbulentAir& air() const { return air_; }
  const TurbulenceFieldView& view() const { return view_; }
  const FrozenTurbulenceField& field() const { return *field_; }
  const AirframeTurbulenceParams& params() const { return p_; }

 private:
  TurbulenceScales scales_at(double height_agl_m) const;

  AirframeTurbulenceParams p_;
  TurbulenceScales reference_;
  std::shared_ptr<const FrozenTurbulenceField> field_;
  Vec3 box_x_ned_ = Vec3::UnitX();  // unit, horizontal
  Vec3 displacement_ned_m_ = Vec3::Zero();
  TurbulenceFieldView view_;
  TurbulentAir air_;
};

}  // namespace evtol
