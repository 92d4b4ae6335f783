#pragma once
// What an aircraft accepts as a command, from its aircraft file:
//   command_limits: {rotor_speed_radps: [min, max], collective_deg: [min, max],
//                    surface_deflection_deg: [min, max]}
// the same for every rotor / control surface, and each rotor's tilt joint `range_deg` for its
// tilt command. The rule (docs/hardening.md): a command with any value outside is refused
// whole, with the reason command_error gives (field, index, value, the range); the sim counts
// it against its writer and its no-command policy applies, as for any command that is not
// there. Nothing is clamped: a controller asking for what the aircraft cannot do is told so.
// Inside the limits the physics has its own stops (a tilt joint's rate, the drives' torque).
// Rotors take either a speed or a throttle (0..1, the drive's duty: an aircraft whose
// powertrain says `command: throttle`, throttle_rotors); the command they do not take must be
// empty or all zero.

#include <string>
#include <vector>

#include "idl/contract/aircraft_controls.h"

namespace evtol {

class ConfigNode;

struct CommandRange {
  double min = 0.0, max = 0.0;
  // Inclusive, with 1e-9 of slack: an end written in degrees and converted to radians (or a
  // wire's fixed-point value converted back) may land one rounding outside.
  bool contains(double v) const { return v >= min - 1e-9 && v <= max + 1e-9; }
  bool operator==(const CommandRange&) const = default;
};

struct CommandLimits {
  CommandRange rotor_speed_radps, collective_rad, deflection_rad;
  std::vector<CommandRange> tilt_rad;  // per rotor, its joint's range
  bool throttle_rotors = false;        // the rotors take rotor_throttle 0..1, not a speed
  static constexpr CommandRange kThrottle{0.0, 1.0};
  bool operator==(const CommandLimits&) const = default;
};

// The aircraft file's `command_limits` map (tilt_rad left empty: the rotors give it). Errors
// name the file and key: each range [min, max] with min <= max, rotor speed min >= 0.
CommandLimits read_command_limits(const ConfigNode& node);

// A tilt joint's `range_deg` [min, max] as a range in radians (errors name file and key).
CommandRange read_tilt_range(const ConfigNode& range_deg);

// The rotor command the aircraft does not take (speed or throttle, per limits.throttle_rotors)
// sized to `rotors` zeros when it came empty; the one it takes is left as it is (empty is
// then an error command_error names).
void pad_unused_rotor_command(AircraftControls& c, const CommandLimits& limits, std::size_t rotors);

// Why `c` is not a command `limits` accept: a size other than `rotors` / `surfaces` ("...: 5
// entries, the aircraft 'paper_evtol' has 6"), a value
// that is not finite or lies outside its range ("rotor_collective_rad[2] = 0.96 (55 deg)
// outside -10..50 deg, the aircraft file's command_limits.collective_deg"); empty if it is.
std::string command_error(const AircraftControls& c, const CommandLimits& limits, std::size_t rotors,
                          std::size_t surfaces, const std::string& aircraft_name);

}  // namespace evtol
