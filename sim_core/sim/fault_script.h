#pragma once
// Faults scripted in a scenario (optional key `faults`), set at a frame's start so that a
// lockstep run with faults is bit-reproducible (docs/hardening.md, "Fault catalogue"):
//
//   faults:
//     - {at_s: 30, sensor: gyro, mode: bias, value: 0.01, until_s: 60}
//     - {at_s: 40, sensor: gnss, mode: spikes, value: 20, probability: 0.1}
//     - {at_frame: 2500, actuator: "surface:ruddervator_left", mode: stuck, value: 0.05}
//     - {at_s: 90, rotor_failure: rear_left}
//     - {at_s: 90, motor_failure: rear_left}
//     - {at_s: 95, drive_current_limit: rear_left, value: 0.5}
//     - {at_s: 99, cell_strings_lost: 2}
//
// at_s (seconds of sim time: the frame starting nearest) or at_frame; until_s / until_frame
// (optional, sensor and actuator faults) clears that fault again. Sensor channels and modes:
// sensors/sensor_faults.h; actuator channels and modes: sim/actuator_faults.h (channel names
// are checked against the aircraft when the simulation is built, with this file and key in
// the error). The powertrain faults need an aircraft with a powertrain.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim_core/sensors/sensor_faults.h"
#include "sim_core/sim/actuator_faults.h"

namespace evtol {

class ConfigNode;

struct ScriptedFault {
  enum class Kind { kSensor, kActuator, kRotorFailure, kMotorFailure, kDriveCurrentLimit, kCellStringsLost };
  Kind kind = Kind::kSensor;
  std::uint64_t frame = 0;
  std::optional<std::uint64_t> until_frame;
  SensorChannel sensor = SensorChannel::kAccel;
  SensorFaultMode sensor_mode = SensorFaultMode::kBias;
  std::string target;  // actuator channel name, or rotor name
  ActuatorFaultMode actuator_mode = ActuatorFaultMode::kNone;
  double value = 0.0, probability = 0.0;
  std::string where;   // "<file>: scenario.faults[2] (line 31)", for errors
};

// The `faults` list (frame_s: the scenario's frame). Errors name the file, key and line.
std::vector<ScriptedFault> read_fault_script(const ConfigNode& list, double frame_s);

}  // namespace evtol
