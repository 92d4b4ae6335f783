#include "sim_core/environment/atmosphere.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim_core/math/units.h"

namespace evtol {
namespace {

// ISA constants (ISO 2533).
constexpr double kR_jpkgk = 287.05287;  // specific gas constant of dry air
constexpr double kGamma = 1.4;
constexpr double kSutherlandBeta = 1.458e-6;  // kg/(m s K^0.5)
constexpr double kSutherlandS_k = 110.4;

struct Layer {
  double base_m, base_t_k, base_p_pa, lapse_kpm;
};

// Base pressures from integrating the hydrostatic equation upwards with the same R as
// the layer equations, so pressure is continuous at every layer base. (The US Standard
// Atmosphere 1976 tables print 22632.06 and 5474.889 Pa, computed with R = 287.05307;
// mixing those with R = 287.05287 made the pressure jump by 0.02 Pa at 11 km.)
struct Layers {
  Layer l[3];
};

Layers make_layers() {
  Layers ls{{{0.0, 288.15, 101325.0, -0.0065}, {11000.0, 216.65, 0.0, 0.0}, {20000.0, 216.65, 0.0, 0.001}}};
  ls.l[1].base_p_pa = ls.l[0].base_p_pa * std::pow(ls.l[1].base_t_k / ls.l[0].base_t_k,
                                                   -kGravity_mps2 / (kR_jpkgk * ls.l[0].lapse_kpm));
  ls.l[2].base_p_pa = ls.l[1].base_p_pa * std::exp(-kGravity_mps2 * (ls.l[2].base_m - ls.l[1].base_m) /
                                                   (kR_jpkgk * ls.l[1].base_t_k));
  return ls;
}

const Layers kLayerTable = make_layers();
const Layer (&kLayers)[3] = kLayerTable.l;

}  // namespace

AtmosphereSample isa(double altitude_m, double temperature_offset_k) {
  if (!(altitude_m >= -2000.0 && altitude_m <= 32000.0)) {
    throw std::out_of_range("isa: altitude " + std::to_string(altitude_m) +
                            " m outside the modelled range [-2000, 32000] m");
  }
  const Layer* layer = &kLayers[0];
  for (const Layer& l : kLayers) {
    if (altitude_m >= l.base_m) layer = &l;
  }
  const double dh = altitude_m - layer->base_m;
  const double t_std = layer->base_t_k + layer->lapse_kpm * dh;
  double p;
  if (layer->lapse_kpm == 0.0) {
    p = layer->base_p_pa * std::exp(-kGravity_mps2 * dh / (kR_jpkgk * layer->base_t_k));
  } else {
    p = layer->base_p_pa *
        std::pow(t_std / layer->base_t_k, -kGravity_mps2 / (kR_jpkgk * layer->lapse_kpm));
  }
  // A temperature offset changes density and speed of sound at the same pressure
  // altitude (the usual "ISA + dT" convention).
  const double t = t_std + temperature_offset_k;
  AtmosphereSample s;
  s.temperature_k = t;
  s.pressure_pa = p;
  s.density_kgpm3 = p / (kR_jpkgk * t);
  s.speed_of_sound_mps = std::sqrt(kGamma * kR_jpkgk * t);
  s.dynamic_viscosity_pas = kSutherlandBeta * std::pow(t, 1.5) / (t + kSutherlandS_k);
  return s;
}

double isa_pressure_altitude(double pressure_pa) {
  // The inverse of the layer equations above, layer by layer from the top.
  const Layer* layer = &kLayers[0];
  for (const Layer& l : kLayers) {
    if (pressure_pa <= l.base_p_pa) layer = &l;
  }
  const double ratio = pressure_pa / layer->base_p_pa;
  double h;
  if (layer->lapse_kpm == 0.0) {
    h = layer->base_m - kR_jpkgk * layer->base_t_k / kGravity_mps2 * std::log(ratio);
  } else {
    h = layer->base_m + layer->base_t_k / layer->lapse_kpm *
                            (std::pow(ratio, -kR_jpkgk * layer->lapse_kpm / kGravity_mps2) - 1.0);
  }
  if (!(h >= -2000.0 && h <= 32000.0)) {
    throw std::out_of_range("isa_pressure_altitude: pressure " + std::to_string(pressure_pa) +
                            " Pa outside the modelled range of altitudes [-2000, 32000] m");
  }
  return h;
}

}  // namespace evtol
