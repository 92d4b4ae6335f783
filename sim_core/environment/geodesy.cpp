#include "sim_core/environment/geodesy.h"

#include <cmath>

#include "sim_core/math/units.h"

namespace evtol {
namespace {
// WGS-84 (NIMA TR8350.2).
constexpr double kA_m = 6378137.0;
constexpr double kE2 = 6.69437999014e-3;
}  // namespace

Geodetic ned_to_geodetic(const GeodeticOrigin& o, const Vec3& pos_ned_m) {
  const double lat0 = deg_to_rad(o.latitude_deg);
  const double s = std::sin(lat0);
  const double w = std::sqrt(1.0 - kE2 * s * s);
  const double n_m = kA_m / w;                          // prime vertical
  const double m_m = kA_m * (1.0 - kE2) / (w * w * w);  // meridian
  Geodetic g;
  g.latitude_deg = o.latitude_deg + rad_to_deg(pos_ned_m.x() / (m_m + o.altitude_msl_m));
  g.longitude_deg =
      o.longitude_deg + rad_to_deg(pos_ned_m.y() / ((n_m + o.altitude_msl_m) * std::cos(lat0)));
  g.altitude_msl_m = o.altitude_msl_m - pos_ned_m.z();
  return g;
}

}  // namespace evtol
