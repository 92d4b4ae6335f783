#include "idl/contract/command_limits.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/config_node.h"

namespace evtol {
namespace {

// As sim_core/math/units.h converts (the two readers of an aircraft file agree to the bit).
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Six significant digits, as printf's %g.
std::string g(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

CommandRange read_range(const ConfigNode& n, double scale) {
  const std::vector<double> v = n.as_doubles();
  if (v.size() != 2 || !(v[0] <= v[1])) n.fail("expected [min, max] with min <= max");
  return {v[0] * scale, v[1] * scale};
}

}  // namespace

CommandLimits read_command_limits(const ConfigNode& node) {
  MapReader m(node);
  CommandLimits l;
  const ConfigNode speed = m.required("rotor_speed_radps");
  l.rotor_speed_radps = read_range(speed, 1.0);
  if (l.rotor_speed_radps.min < 0.0) speed.fail("a rotor speed is >= 0 (min must be >= 0)");
  l.collective_rad = read_range(m.required("collective_deg"), kRadPerDeg);
  l.deflection_rad = read_range(m.required("surface_deflection_deg"), kRadPerDeg);
  m.finish();
  return l;
}

CommandRange read_tilt_range(const ConfigNode& range_deg) { return read_range(range_deg, kRadPerDeg); }

void pad_unused_rotor_command(AircraftControls& c, const CommandLimits& limits, std::size_t rotors) {
  std::vector<double>& unused = limits.throttle_rotors ? c.rotor_speed_radps : c.rotor_throttle;
  if (unused.empty()) unused.assign(rotors, 0.0);
}

std::string command_error(const AircraftControls& c, const CommandLimits& limits, std::size_t rotors,
                          std::size_t surfaces, const std::string& aircraft_name) {
  struct Field {
    const char* name;
    const std::vector<double>& v;
    std::size_t want;
    bool degrees;
    const char* limit_key;
  };
  const Field fields[] = {
      {"rotor_speed_radps", c.rotor_speed_radps, rotors, false, "command_limits.rotor_speed_radps"},
      {"rotor_collective_rad", c.rotor_collective_rad, rotors, true, "command_limits.collective_deg"},
      {"tilt_rad", c.tilt_cmd_rad, rotors, true, "the rotor's tilt.range_deg"},
      {"surface_deflection_rad", c.deflection_rad, surfaces, true, "command_limits.surface_deflection_deg"},
      {"rotor_throttle", c.rotor_throttle, rotors, false, "powertrain.command: throttle (a duty)"}};
  // The rotor command the aircraft does not take: zero.
  const Field& unused = limits.throttle_rotors ? fields[0] : fields[4];
  for (const Field& f : fields) {
    if (&f == &unused && f.v.empty()) continue;
    if (f.v.size() != f.want) {
      return std::string(f.name) + ": " + std::to_string(f.v.size()) + " entries, the aircraft '" + aircraft_name + "' has " +
             std::to_string(f.want);
    }
    for (std::size_t i = 0; i < f.v.size(); ++i) {
      const double v = f.v[i];
      const std::string at = std::string(f.name) + "[" + std::to_string(i) + "]";
      if (!std::isfinite(v)) return at + " is not finite";
      if (&f == &unused) {
        if (v == 0.0) continue;
        return at + " = " + g(v) + ": the aircraft '" + aircraft_name + "' takes rotor " +
               (limits.throttle_rotors ? "throttle, not speed" : "speed, not throttle") +
               " (its powertrain's command); leave it zero";
      }
      const CommandRange* r = &limits.rotor_speed_radps;
      if (f.name == fields[1].name) r = &limits.collective_rad;
      if (f.name == fields[2].name) r = i < limits.tilt_rad.size() ? &limits.tilt_rad[i] : nullptr;
      if (f.name == fields[3].name) r = &limits.deflection_rad;
      if (f.name == fields[4].name) r = &CommandLimits::kThrottle;
      if (r == nullptr) return at + ": the aircraft states no tilt range for rotor " + std::to_string(i);
      if (r->contains(v)) continue;
      if (f.degrees) {
        return at + " = " + g(v) + " (" + g(v * kDegPerRad) + " deg) outside " + g(r->min * kDegPerRad) + ".." +
               g(r->max * kDegPerRad) + " deg, the aircraft file's " + f.limit_key;
      }
      return at + " = " + g(v) + " outside " + g(r->min) + ".." + g(r->max) + ", the aircraft file's " + f.limit_key;
    }
  }
  return {};
}

}  // namespace evtol
