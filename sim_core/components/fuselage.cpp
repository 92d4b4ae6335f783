#include "sim_core/components/fuselage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

// Index i with grid[i] <= x <= grid[i+1] and the fraction t, clamped to the grid.
void table_bracket(const std::vector<double>& g, double x, std::size_t& i, double& t) {
  x = std::clamp(x, g.front(), g.back());
  const auto it = std::upper_bound(g.begin(), g.end(), x);
  i = std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - g.begin() - 1, 0)), g.size() - 2);
  t = (x - g[i]) / (g[i + 1] - g[i]);
}

}  // namespace

Fuselage::Fuselage(FuselageParams p) : params_(std::move(p)) {
  const std::size_t na = params_.alpha_rad.size(), nb = params_.beta_rad.size();
  if (na < 2 || nb < 2 || !strictly_increasing(params_.alpha_rad) || !strictly_increasing(params_.beta_rad)) {
    throw std::invalid_argument("fuselage '" + params_.name + "': grids need >= 2 increasing points");
  }
  for (const auto& t : params_.table) {
    if (t.size() != na * nb) throw std::invalid_argument("fuselage '" + params_.name + "': table size");
  }
  if (!(params_.reference_area_m2 > 0.0 && params_.reference_length_m > 0.0)) {
    throw std::invalid_argument("fuselage '" + params_.name + "': reference area and length must be > 0");
  }
}

void Fuselage::evaluate(const Vec3& vel_air_body_mps, double density, FuselageOutput& out) const {
  out = {};
  const Vec3 v = -vel_air_body_mps;  // the body's velocity through the air
  const double speed = v.norm();
  if (speed <= 1e-9) return;
  out.alpha_rad = std::atan2(v.z(), v.x());
  out.beta_rad = std::asin(std::clamp(v.y() / speed, -1.0, 1.0));
  std::size_t ia, ib;
  double ta, tb;
  table_bracket(params_.alpha_rad, out.alpha_rad, ia, ta);
  table_bracket(params_.beta_rad, out.beta_rad, ib, tb);
  const std::size_t na = params_.alpha_rad.size();
  double c[6];
  for (int k = 0; k < 6; ++k) {
    const auto& t = params_.table[k];
    const double lo = t[ib * na + ia] + ta * (t[ib * na + ia + 1] - t[ib * na + ia]);
    const double hi = t[(ib + 1) * na + ia] + ta * (t[(ib + 1) * na + ia + 1] - t[(ib + 1) * na + ia]);
    c[k] = lo + tb * (hi - lo);
  }
  const double qs = 0.5 * density * speed * speed * params_.reference_area_m2;
  out.force_body_n = qs * Vec3(c[0], c[1], c[2]);
  out.moment_body_nm = qs * params_.reference_length_m * Vec3(c[3], c[4], c[5]) +
                       params_.reference_point_body_m.cross(out.force_body_n);
}

}  // namespace evtol
