#pragma once
// A simulation run's set-up (config/scenarios/*.yaml): which aircraft and sensors,
// where and how it starts, the weather, and the node's timing and policies. Every key
// is required unless marked optional; paths are relative to the scenario file.
//
//   scenario:
//     name: paper_hover
//     vehicle_id: 1
//     aircraft: ../aircraft/paper_evtol.yaml
//     sensors: ../sensors/hil_default.yaml
//     seed: 42                       # sensor noise
//     origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}
//     start_utc: 2026-06-21T10:00:00Z   # optional, default 2026-01-01T00:00:00Z: the calendar
//                                    # time of sim time 0 (the samples' utc_start_usec; GNSS
//                                    # and autopilot clocks), nothing in the physics
//     initial:                       # kind trim: steady level flight (analysis/trim.h)
//       kind: trim                   #   airspeed_mps, altitude_m, heading_deg, rotor_speed_radps
//       airspeed_mps: 0              # kind ground: at rest on the gear,
//       altitude_m: 100              #   heading_deg, rotor_speed_radps (idle, >= 0; 0 for an
//                                    #   aircraft whose rotors take throttle), collective_deg
//       heading_deg: 0
//       rotor_speed_radps: 100
//     wind_ned_mps: [0, 0, 0]        # a uniform, steady wind; or instead (one of the two):
//     wind:                          #   a mean wind with shear and discrete gusts
//       mean: {speed_mps: 8, from_deg: 270, reference_height_m: 10, shear: power_law, exponent: 0.143}
//       gusts: [{start_s: 30, rise_s: 2, amplitude_ned_mps: [0, 0, -4], shape: pulse}]   # optional
//                                    # (environment/wind_field.h; shear: none | power_law
//                                    # with exponent | log with roughness_m)
//     turbulence:                    # optional: MIL-F-8785C turbulence over the airframe
//       model: dryden                #   | von_karman (environment/airframe_turbulence.h)
//       level: moderate              #   light | moderate | severe (8785C Figs. 6-7)
//       wind_20ft_mps: 10            #   optional: the low-altitude intensity's W20 instead
//                                    #   of the level's (15 / 30 / 45 kt)
//       min_speed_mps: 2             #   optional, default 2: the slowest the field passes
//       seed: 7                      #   its own noise, apart from the sensors' seed
//       field:                       #   optional: a frozen field sampled at every blade
//         reference_height_m: 30     #   element and control point (environment/
//         spacing_m: 1.0             #   field_turbulence.h, turbulence_field.h); the
//         cells: [1024, 32, 32]      #   scales are the level's at this height; defaults
//         line_cells: 262144         #   as shown
//     temperature_offset_k: 0
//     timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}
//     lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}  # | hold_trim | stop
//     no_controller: hold            # | free_run (integrate on the initial controls)
//     status_period_frames: 10
//     faults: [...]                  # optional: faults at set times (sim/fault_script.h)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim_core/environment/airframe_turbulence.h"
#include "sim_core/environment/wind_field.h"
#include "sim_core/math/frames.h"
#include "sim_core/sensors/sensor_suite.h"
#include "sim_core/sim/fault_script.h"

namespace evtol {

class ConfigNode;

enum class SimModeKind { kLockstep, kRealtime };
enum class TimeoutPolicyKind { kHoldLast, kHoldTrim, kStop };
enum class NoControllerPolicy { kHold, kFreeRun };

struct InitialCondition {
  enum class Kind { kTrim, kGround } kind = Kind::kTrim;
  double airspeed_mps = 0.0;   // trim
  double altitude_m = 0.0;     // trim, above the origin
  double heading_rad = 0.0;
  double rotor_speed_radps = 0.0;
  double collective_rad = 0.0; // ground
};

struct Scenario {
  std::string name, file;
  std::uint32_t vehicle_id = 1;
  std::string aircraft_file;
  SensorSuiteParams sensors;
  std::uint64_t seed = 0;
  GeodeticOrigin origin;
  std::int64_t start_utc_usec = 0;  // start_utc, us since 1970-01-01T00:00:00Z
  InitialCondition initial;
  Vec3 wind_ned_mps = Vec3::Zero();  // wind_ned_mps: uniform and steady
  WindFieldParams wind;              // wind: (zero speed and no gusts when not given)
  // turbulence: (the span is the aircraft's, filled in by the Simulation)
  std::optional<AirframeTurbulenceParams> turbulence;
  double temperature_offset_k = 0.0;
  SimModeKind mode = SimModeKind::kLockstep;
  double frame_s = 0.02;
  int steps_per_frame = 4;
  double command_timeout_s = 1.0;
  TimeoutPolicyKind timeout_policy = TimeoutPolicyKind::kHoldLast;
  NoControllerPolicy no_controller = NoControllerPolicy::kHold;
  int status_period_frames = 10;
  std::vector<ScriptedFault> faults;  // in the file's order
  // A run option, not a scenario key (evtol_sim / evtol_fly --interference off): every
  // interference class off whatever the aircraft file says (the paper's 5.3 comparisons).
  bool interference_off = false;
};

Scenario load_scenario_file(const std::string& path);
// The same from a document already read (a campaign's run, its values changed in memory):
// root.file() is the scenario's path, for the relative paths and in every error.
Scenario load_scenario(const ConfigNode& root);

// A run option (evtol_sim / evtol_fly --turbulence LEVEL [--turbulence-seed N]): Dryden
// turbulence of that level with that seed, replacing the scenario's own block if it has
// one. `level` is light, moderate or severe; anything else is std::invalid_argument.
void set_turbulence(Scenario& s, const std::string& level, std::uint64_t seed);

const char* to_string(SimModeKind m);
const char* to_string(TimeoutPolicyKind p);

}  // namespace evtol
