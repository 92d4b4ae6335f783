#include "sim_core/aircraft/actuator_layout.h"

#include "sim_core/aircraft/aircraft_config.h"

namespace evtol {

AircraftControls ActuatorLayout::make_controls() const {
  AircraftControls c;
  const auto nr = rotor_names.size();
  c.rotor_speed_radps.assign(nr, 0.0);
  c.rotor_collective_rad.assign(nr, 0.0);
  c.tilt_cmd_rad.assign(nr, 0.0);
  c.deflection_rad.assign(surface_names.size(), 0.0);
  return c;
}

ActuatorLayout actuator_layout(const AircraftParams& params) {
  ActuatorLayout l;
  for (const RotorMount& m : params.rotors) l.rotor_names.push_back(m.name);
  for (const LiftingSurfaceParams& s : params.surfaces) {
    for (const ControlSurfaceParams& c : s.controls) l.surface_names.push_back(c.name);
  }
  return l;
}

ActuatorLayout load_actuator_layout(const std::string& aircraft_file) {
  return actuator_layout(load_aircraft_file(aircraft_file));
}

}  // namespace evtol
