#pragma once
// A mission: the legs the stub flies, from YAML (config/missions/*.yaml).
//
//   mission:
//     name: paper_profile
//     start: ground                 # or {height_m: H, speed_mps: V, heading_deg: PSI}
//     home_altitude_msl_m: 520      # optional: the take-off point's ground altitude
//     legs:
//       - {takeoff: {height_m: 30}}
//       - {fly: {speed_mps: 0, height_m: 100, hold_s: 5}}
//       - {fly: {speed_mps: 80, heading_deg: 90, hold_s: 30}}
//       - {land: {}}
//
// A fly leg's speed, height and heading default to the previous leg's targets (the
// start's, for the first): a leg says only what changes. It is done when the ramped
// targets have reached its values and the estimate is within the profile's
// tolerances, then held for hold_s. Speed is airspeed along the heading (ground speed
// while the nacelles are up). Heights are above the take-off point.
// validate_mission() refuses, before take-off, what the configured aircraft cannot
// fly, naming the leg and the key.
// home_altitude_msl_m lets a controller that starts while the vehicle flies (a restart, a
// standby taking over) know its height above the take-off point from GNSS, and resume the
// mission at the leg that fits the state instead of taking off in the air
// (FlightController, "Joining in the air"). Without it such a controller cannot tell a
// hover from the ground and says so.

#include <optional>
#include <string>
#include <vector>

#include "common/config_node.h"
#include "flight_control_stub/controller_config.h"

namespace evtol::fcs {

enum class LegKind { kTakeoff, kFly, kLand };

struct Leg {
  LegKind kind = LegKind::kFly;
  double speed_mps = 0.0, height_m = 0.0, heading_rad = 0.0, hold_s = 0.0;
  int line = 0;  // in the mission file, for messages
};

struct Mission {
  std::string name, file;
  bool starts_on_ground = true;
  double start_height_m = 0.0, start_speed_mps = 0.0, start_heading_rad = 0.0;
  std::optional<double> home_altitude_msl_m;
  std::vector<Leg> legs;
};

Mission load_mission_file(const std::string& path);  // throws ConfigError
// The same from a document already read (a campaign's run): root.file() names it in errors.
Mission load_mission(const evtol::ConfigNode& root);
// Throws ConfigError ("<file>: legs[3] (line 12): speed_mps 95 is above ...").
void validate_mission(const Mission& m, const ControllerConfig& c);

const char* to_string(LegKind k);

}  // namespace evtol::fcs
