#pragma once
// What a controller, an adapter or a wire codec needs to know of an aircraft: its
// actuators, in the aircraft file's order. Every rotor takes a speed, a collective and a
// tilt command (each rotor has a tilt joint, fixed or not); every control surface of the
// lifting surfaces takes a deflection, in the order the surfaces and their `controls`
// lists give (the vortex lattice's order).
#include <string>
#include <vector>

#include "idl/contract/aircraft_controls.h"
#include "idl/contract/command_limits.h"

namespace evtol {

struct ActuatorLayout {
  std::string aircraft_name;               // the aircraft file's `name`
  std::vector<std::string> rotor_names;    // aircraft file's rotor components
  std::vector<std::string> surface_names;  // control surfaces (ailerons, ruddervators...)
  CommandLimits limits;                    // what a command may ask (command_limits.h)

  int rotor_count() const { return static_cast<int>(rotor_names.size()); }
  int control_surface_count() const { return static_cast<int>(surface_names.size()); }
  AircraftControls make_controls() const;  // sized to the layout, all zero
  // Why `c` is not a command this aircraft takes (command_limits.h), or empty.
  std::string command_error(const AircraftControls& c) const;

  bool operator==(const ActuatorLayout&) const = default;
};

// The layout of an aircraft file, read without the physics: the aircraft's name, its
// `command_limits`, its `components` in order (a rotor's `name` and tilt `range_deg`; a
// `lifting_surfaces` file's surfaces and their `controls` names), nothing else. Errors name the file, the key and what was expected.
// The whole aircraft reader (sim_core's load_aircraft_file) checks the rest; a test holds
// both readers to the same layout for every aircraft in config/.
ActuatorLayout load_actuator_layout(const std::string& aircraft_file);

}  // namespace evtol
