#pragma once
// Ground effect on rotors and lifting surfaces (docs/model/ground_effect.md).
//
// Rotors: the ground's image of the rotor's wake blows up through the disc and cancels a
// fraction k of the rotor's own induced velocity there. The rotor applies it in its blade
// kinematics (RotorInput::ground_inflow_factor): every element sees (1 - k) lambda_i
// instead of lambda_i, while the annular (or Pitt-Peters) momentum balance keeps the
// wake's own induced velocity for the load carried, as it does for every external
// velocity. For an ideal rotor at constant thrust the induced power then falls by the
// factor (1 - k); the thrust at constant power, the loads and the trim follow from the
// blade-element model. Two fits of k against the hub height z over the ground:
//   cheeseman_bennett  k = (R / 4z)^2                      (Cheeseman & Bennett, ARC R&M
//       3021, 1955: an image source of strength A v_i at 2z below the rotor, whose
//       velocity at the disc is v_i (R / 4z)^2 upward. Their closed form
//       T/T_inf = 1 / (1 - (R/4z)^2) at constant power holds v_i at its value out of
//       ground effect; with the source strength from the rotor's own inflow, as here, an
//       ideal rotor at constant power gets (1 - k)^(-2/3), the weaker effect.)
//   hayden             k = 1 - 1 / (0.9926 + 0.03794 (2R / z)^2), 0 where negative
//       (Hayden, "The effect of the ground on helicopter hovering power required", AHS
//       32nd Forum, 1976: the induced-power ratio at constant thrust, a fit to flight
//       tests of several helicopters; k reaches 0 at z/R = 4.53 and stays there).
// Forward speed (Cheeseman & Bennett's forward-flight form, applied to both fits): k is
// divided by 1 + (V / v_i)^2, V the hub's in-plane air speed, v_i the rotor's mean
// induced velocity (floored at 0.1 m/s).
// Height and tilt: z is the hub's height above the ground plane, held at >= 0.5 R (below
// it the fits leave their data: the lowest measured rotor heights are near z/R = 0.5)
// and k is multiplied by cos(theta), theta the angle of the shaft's downstream axis from
// the downward vertical: the image's upwash is vertical and the rotor feels its
// component along the shaft. A propeller tilted to 90 deg (its wake parallel to the
// ground) or beyond gets k = 0; so does the whole effect at the cos(theta) factor's
// zero. Not modelled: the disc's roll or pitch across its own span (one k per rotor, at
// the hub), images of one rotor's wake at another rotor, the fountain and suck-down of
// several rotors' wakes meeting on the ground.
//
// Lifting surfaces (wing: image): the lattice's mirror image about the ground plane,
// circulations reversed, induces at every panel; its velocity enters the lattice
// through the external-velocity hook (vortex_lattice.h, ground_image_velocities), from
// the circulations of the last evaluation (explicit, one RK4 step or frame behind; the
// image's gain on the circulation is far below 1, so the lag converges). The image is a
// lifting line's: each spanwise strip's total circulation, the image's trailing legs
// only, read at each strip's first bound-vortex midpoint (vortex_lattice.h) and weighted by
// wing_image_weight(h / b): full below h/b = 1, faded linearly to none at h/b = 1.5,
// with h the lowest control point's height above the ground and b the largest span (the
// full image there: induced drag -3.0 % at h/b 1, -1.4 % at 1.5; lift +0.6 %, +0.3 %).

#include <string>

namespace evtol {

enum class RotorGroundEffect { kOff, kCheesemanBennett, kHayden };
enum class WingGroundEffect { kOff, kImage };

struct GroundEffectParams {
  RotorGroundEffect rotors = RotorGroundEffect::kOff;
  WingGroundEffect wing = WingGroundEffect::kOff;
};

// Lowest height the rotor fits are evaluated at, in rotor radii.
inline constexpr double kGroundEffectMinHeightOverRadius = 0.5;
// The wing image's full weight up to h/b = 1, none from 1.5.
inline constexpr double kWingImageFullHeightOverSpan = 1.0;
inline constexpr double kWingImageNoneHeightOverSpan = 1.5;

// k of the header for a hub at height_m above the ground, rotor radius radius_m, cos_tilt
// = cos(theta), in-plane air speed inplane_mps and mean induced velocity induced_mps.
// 0 for kOff, cos_tilt <= 1e-9 (level or upward wake) or a height beyond the fit's reach.
double rotor_ground_inflow_factor(RotorGroundEffect model, double height_m, double radius_m, double cos_tilt,
                                  double inplane_mps, double induced_mps);

// The hover fit alone (no speed, no tilt), z/R held at >= kGroundEffectMinHeightOverRadius.
double rotor_ground_inflow_factor_hover(RotorGroundEffect model, double z_over_r);

// The image's weight at h/b (1 below the full height, 0 above none, linear between).
double wing_image_weight(double h_over_b);

// The config names (`ground_effect: {rotors: ..., wing: ...}`).
RotorGroundEffect rotor_ground_effect_from_name(const std::string& name);
WingGroundEffect wing_ground_effect_from_name(const std::string& name);

}  // namespace evtol
