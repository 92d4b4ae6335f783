#pragma once
// What a controller commands, per actuator in the aircraft file's order (ActuatorLayout):
// each rotor's speed, collective and tilt, each control surface's deflection.

#include <vector>

namespace evtol {

struct AircraftControls {
  std::vector<double> rotor_speed_radps, rotor_collective_rad, tilt_cmd_rad, deflection_rad;
};

}  // namespace evtol
