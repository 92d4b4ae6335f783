#pragma once
// A UTC time as microseconds since 1970-01-01T00:00:00Z, from "YYYY-MM-DDTHH:MM:SSZ" (ISO
// 8601, UTC only): a scenario's start_utc, which the sensor samples carry and PX4 wants in
// HIL_GPS.time_usec and SYSTEM_TIME.time_unix_usec.

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string>

namespace evtol {

// Throws std::invalid_argument saying what was expected.
inline std::int64_t parse_utc_usec(const std::string& text) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
  char z = 0;
  int used = 0;
  const std::string expected = "expected YYYY-MM-DDTHH:MM:SSZ (UTC), got '" + text + "'";
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c%n", &y, &mo, &d, &h, &mi, &s, &z, &used) != 7 || z != 'Z' ||
      used != static_cast<int>(text.size()) || y < 1970 || y > 2200) {
    throw std::invalid_argument(expected);
  }
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  const std::time_t t = timegm(&tm);
  // timegm normalises out-of-range fields (Feb 30 -> Mar 2): a date that does not come back
  // as written does not exist.
  if (tm.tm_year != y - 1900 || tm.tm_mon != mo - 1 || tm.tm_mday != d || tm.tm_hour != h || tm.tm_min != mi ||
      tm.tm_sec != s) {
    throw std::invalid_argument("no such time: '" + text + "'");
  }
  return static_cast<std::int64_t>(t) * 1000000;
}

}  // namespace evtol
