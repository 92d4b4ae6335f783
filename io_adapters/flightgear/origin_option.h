#pragma once
// The value of flightgear_bridge's --origin LAT_DEG,LON_DEG,ALT_M: the geodetic point at
// which FlightGear draws the sim's NED origin (NetFdmExtras::render_origin), so a flight
// can be watched on scenery FlightGear has (Debian's flightgear-data-base ships only the
// area of the default airport, KSFO), whatever the scenario's origin is.

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim_core/environment/geodesy.h"

namespace evtol::flightgear {

inline constexpr const char* kOriginFormat = "LAT_DEG,LON_DEG,ALT_M (three numbers, e.g. 37.6189,-122.3750,4)";

// Parses "LAT_DEG,LON_DEG,ALT_M". Latitude within +-89 deg (the scenario loader's limit:
// the flat-Earth relation divides by cos(latitude)), longitude within +-180 deg, altitude
// -500..9000 m MSL (the Dead Sea shore to above Everest: the ground under a point FlightGear
// draws). Throws std::invalid_argument saying what was expected and what it got.
inline GeodeticOrigin parse_origin(std::string_view text) {
  double v[3] = {0.0, 0.0, 0.0};
  std::string_view parts[3];
  std::size_t from = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = i < 2 ? text.find(',', from) : text.size();
    const std::string_view part =
        comma == std::string_view::npos ? std::string_view() : text.substr(from, comma - from);
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v[i]);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v[i]))
      throw std::invalid_argument("expected " + std::string(kOriginFormat) + ", got '" + std::string(text) + "'");
    parts[i] = part;
    from = comma + 1;
  }
  const auto out_of_range = [&](int i, const char* what, const char* range) {
    return std::invalid_argument(std::string(what) + " " + std::string(parts[i]) + " is outside " + range + " (in '" +
                                 std::string(text) + "', expected " + kOriginFormat + ")");
  };
  if (std::abs(v[0]) > 89.0) throw out_of_range(0, "latitude", "-89..89 deg");
  if (std::abs(v[1]) > 180.0) throw out_of_range(1, "longitude", "-180..180 deg");
  if (v[2] < -500.0 || v[2] > 9000.0) throw out_of_range(2, "altitude", "-500..9000 m");
  return GeodeticOrigin{v[0], v[1], v[2]};
}

}  // namespace evtol::flightgear
