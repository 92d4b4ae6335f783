#pragma once
// What a controller, an adapter or a wire codec needs to know of an aircraft: its
// actuators, in the aircraft file's order. Every rotor takes a speed, a collective and a
// tilt command (each rotor has a tilt joint, fixed or not); every control surface of the
// lifting surfaces takes a deflection, in the order the surfaces and their `controls`
// lists give (the vortex lattice's order). Read from the aircraft file without building
// the aircraft: no vortex lattice is assembled or factorised, no inflow evaluated.
#include <string>
#include <vector>

#include "sim_core/aircraft/aircraft.h"

namespace evtol {

struct ActuatorLayout {
  std::vector<std::string> rotor_names;    // aircraft file's rotor components
  std::vector<std::string> surface_names;  // control surfaces (ailerons, ruddervators...)

  int rotor_count() const { return static_cast<int>(rotor_names.size()); }
  int control_surface_count() const { return static_cast<int>(surface_names.size()); }
  AircraftControls make_controls() const;  // sized to the layout, all zero

  bool operator==(const ActuatorLayout&) const = default;
};

ActuatorLayout actuator_layout(const AircraftParams& params);

// The layout of an aircraft file (errors as load_aircraft_file's: file, key, expectation).
ActuatorLayout load_actuator_layout(const std::string& aircraft_file);

}  // namespace evtol
