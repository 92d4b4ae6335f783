#pragma once
// HIL_ACTUATOR_CONTROLS -> AircraftControls through a channel map from YAML
// (config/mavlink/*.yaml): which of the 16 normalised controls (-1..1) drives which rotor
// speeds or throttles, collectives, nacelle tilts or surface deflections, with scale, offset
// and limits (value = clamp(offset + scale * control, min, max)). Every actuator is either
// driven by exactly one channel or has the map's default: nothing is left implicit.
// A channel may say what its actuator does while the autopilot is disarmed (`disarmed`, in
// the channel's unit): PX4 sends all sixteen controls 0 then, which a tilt servo mapped
// -1..1 onto -10..90 deg would read as 40 deg of tilt (docs/px4.md); without it the
// channel maps the control as when armed. A rotor's speed or throttle is 0 while disarmed.
//
//   channel_map:
//     rotors: 6            # the aircraft's counts, checked against the aircraft
//     surfaces: 4
//     channels:
//       - {control: 0, drives: rotor_speed_radps, index: all, scale: 50, offset: 50, min: 0, max: 110}
//       - {control: 1, drives: collective_deg, index: [0, 1, 2, 3, 4, 5], scale: 20, offset: 10, min: -5, max: 40}
//       - {control: 2, drives: tilt_deg, index: all, scale: 47.5, offset: 47.5, min: 0, max: 95}
//       - {control: 3, drives: surface_deg, index: [2, 3], scale: 15, offset: 0, min: -15, max: 15, disarmed: 0}
//       - {control: 4, drives: throttle, index: [0], scale: 1, offset: 0, min: 0, max: 1}
//     defaults: {rotor_speed_radps: 0, throttle: 0, collective_deg: 0, tilt_deg: 0, surface_deg: 0}
//                                           # throttle optional, 0 when absent
// A map drives rotor speeds or throttles, as the aircraft's rotors take them
// (CommandLimits::throttle_rotors): HilSimSession refuses a map made for the other kind.
//
// Armed from the mode field's MAV_MODE_FLAG_SAFETY_ARMED (128); a disarmed command stops
// the rotors (as ActuatorCommand.armed = false does).

#include <optional>
#include <string>
#include <vector>

#include "io_adapters/mavlink/message.h"
#include "idl/contract/actuator_layout.h"

namespace evtol::mavlink {

enum class Actuator { kRotorSpeed, kCollective, kTilt, kSurface, kThrottle };

struct ChannelMapping {
  int control = 0;
  Actuator drives = Actuator::kRotorSpeed;
  std::vector<int> index;
  double scale = 0.0, offset = 0.0, min = 0.0, max = 0.0;  // SI (rad/s, rad; throttle 0..1)
  std::optional<double> disarmed;                          // SI; none: mapped as when armed
};

struct ChannelMap {
  int rotors = 0, surfaces = 0;
  std::vector<ChannelMapping> channels;
  double default_rotor_speed_radps = 0.0, default_collective_rad = 0.0, default_tilt_rad = 0.0,
         default_surface_rad = 0.0, default_throttle = 0.0;
  bool drives_throttle() const;     // any channel drives a rotor throttle
  bool drives_rotor_speed() const;  // any channel drives a rotor speed
};

ChannelMap load_channel_map(const std::string& path);

struct MappedCommand {
  AircraftControls controls;
  bool armed = false;
};

// Throws std::invalid_argument if the map was made for another rotor/surface count, or for
// rotors that take the other command (speed or throttle).
void check_channel_map(const ChannelMap& map, const ActuatorLayout& layout);
// Throws as check_channel_map does.
MappedCommand map_actuator_controls(const ChannelMap& map, const Message& hil_actuator_controls,
                                    const ActuatorLayout& layout);

// The inverse, for a controller that sends HIL_ACTUATOR_CONTROLS (the stub as a flight
// controller behind a wire): control = (value - offset) / scale, clamped to -1..1, from
// the first actuator of each channel; time_usec is that of the HIL_SENSOR answered (PX4's
// lockstep does the same); mode = 1 (custom mode) | 128 when armed, flags = 1 (lockstep).
// An actuator with no channel cannot be carried: map_actuator_controls gives its default.
Message encode_actuator_controls(const ChannelMap& map, const AircraftControls& controls, bool armed,
                                 std::uint64_t time_usec);

}  // namespace evtol::mavlink
