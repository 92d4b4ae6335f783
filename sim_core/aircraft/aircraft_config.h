#pragma once
// Aircraft YAML -> AircraftParams through a registry of component readers (one per
// `type`), so adding a component kind adds a reader, not a branch. Format (all keys
// required unless marked; paths relative to the file):
//
//   aircraft:
//     name: paper_evtol
//     mass_kg: 2000
//     inertia_kgm2: {xx: 4100, yy: 7000, zz: 10500, xz: 0}   # about the CG, body axes
//     tilt_schedule: {speed_mps: [0, 20, 30, 40, 50, 55], tilt_deg: [0, 0, 20, 45, 80, 90]}
//     components:
//       - type: rotor
//         name: outer_front_right
//         rotor: ../rotors/paper_rotor.yaml     # geometry and sections
//         direction: ccw                        # overrides the rotor file's
//         hub_position_body_m: [0.8, 4.0, -1.1] # at zero tilt (thrust up)
//         tilt: {pivot_body_m: [...], axis_body: [0, -1, 0], range_deg: [0, 95],
//                rate_limit_deg_s: 10, time_constant_s: 0.05}
//       - type: lifting_surfaces
//         file: ../wings/paper_wing_vtail.yaml
//       - type: fuselage
//         file: ../fuselages/robin_like.yaml
//       - type: landing_gear
//         slip_speed_mps: 0.05
//         contacts: [{position_body_m: [x, y, z], stiffness_npm: k, damping_nspm: c, friction: mu}]
//     powertrain: {...}   # optional: motors, drives and a battery (config/powertrain_config.h)
//     ground_effect: {rotors: hayden, wing: image}   # optional (absent: off); rotors
//                    # hayden | cheeseman_bennett | off, wing image | off
//                    # (components/ground_effect.h)
//
// Errors name file, key path and expectation; unknown keys and types are errors.

#include <string>

#include "sim_core/aircraft/aircraft.h"

namespace evtol {

class ConfigNode;

AircraftParams load_aircraft_file(const std::string& path);
// The same from a document already read (a campaign's run, its values changed in memory):
// root.file() is the aircraft file's path, for the relative paths and in every error.
AircraftParams load_aircraft(const ConfigNode& root);

}  // namespace evtol
