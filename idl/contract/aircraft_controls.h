#pragma once
// What a controller commands, per actuator in the aircraft file's order (ActuatorLayout):
// each rotor's speed, collective and tilt, each control surface's deflection; and each
// rotor's throttle (0..1, the drive's duty) where the aircraft's rotors take throttle
// instead of speed (CommandLimits::throttle_rotors): the command that the aircraft does not
// take is all zero.

#include <vector>

namespace evtol {

struct AircraftControls {
  std::vector<double> rotor_speed_radps, rotor_collective_rad, tilt_cmd_rad, deflection_rad, rotor_throttle;
};

}  // namespace evtol
