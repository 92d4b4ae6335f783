#pragma once
// Geodetic positions and the local flat-Earth relation between a NED offset and a
// geodetic position, with the WGS-84 radii of curvature at the origin (meridian M, prime
// vertical N; accurate to well under a metre over tens of km):
//   lat = lat0 + north / (M + h0),  lon = lon0 + east / ((N + h0) cos lat0),  h = h0 - down.
// The GNSS model, the FlightGear bridge's render origin and the HIL codecs share it.

#include "sim_core/math/frames.h"

namespace evtol {

struct GeodeticOrigin {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_msl_m = 0.0;
};

struct Geodetic {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_msl_m = 0.0;
};

Geodetic ned_to_geodetic(const GeodeticOrigin& origin, const Vec3& pos_ned_m);

}  // namespace evtol
