#include "sim_core/components/ground_effect.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evtol {

double rotor_ground_inflow_factor_hover(RotorGroundEffect model, double z_over_r) {
  const double zr = std::max(z_over_r, kGroundEffectMinHeightOverRadius);
  switch (model) {
    case RotorGroundEffect::kOff:
      return 0.0;
    case RotorGroundEffect::kCheesemanBennett: {
      const double q = 1.0 / (4.0 * zr);  // R / 4z
      return q * q;
    }
    case RotorGroundEffect::kHayden: {
      const double d = 2.0 / zr;  // 2R / z
      return std::max(0.0, 1.0 - 1.0 / (0.9926 + 0.03794 * d * d));
    }
  }
  return 0.0;
}

double rotor_ground_inflow_factor(RotorGroundEffect model, double height_m, double radius_m, double cos_tilt,
                                  double inplane_mps, double induced_mps) {
  // cos_tilt below 1e-9: a shaft at 90 deg in floating point (cos(pi/2) = 6e-17) is level.
  if (model == RotorGroundEffect::kOff || !(cos_tilt > 1e-9) || !(radius_m > 0.0)) return 0.0;
  const double k = rotor_ground_inflow_factor_hover(model, height_m / radius_m);
  if (k == 0.0) return 0.0;
  const double ratio = inplane_mps / std::max(induced_mps, 0.1);
  return k * cos_tilt / (1.0 + ratio * ratio);
}

double wing_image_weight(double h_over_b) {
  if (h_over_b <= kWingImageFullHeightOverSpan) return 1.0;
  if (h_over_b >= kWingImageNoneHeightOverSpan) return 0.0;
  return (kWingImageNoneHeightOverSpan - h_over_b) / (kWingImageNoneHeightOverSpan - kWingImageFullHeightOverSpan);
}

RotorGroundEffect rotor_ground_effect_from_name(const std::string& name) {
  if (name == "off") return RotorGroundEffect::kOff;
  if (name == "cheeseman_bennett") return RotorGroundEffect::kCheesemanBennett;
  if (name == "hayden") return RotorGroundEffect::kHayden;
  throw std::invalid_argument("unknown rotor ground effect '" + name + "'");
}

WingGroundEffect wing_ground_effect_from_name(const std::string& name) {
  if (name == "off") return WingGroundEffect::kOff;
  if (name == "image") return WingGroundEffect::kImage;
  throw std::invalid_argument("unknown wing ground effect '" + name + "'");
}

}  // namespace evtol
