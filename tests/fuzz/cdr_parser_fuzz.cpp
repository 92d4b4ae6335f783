// libFuzzer target: any bytes as the serialized payload of each topic's sample, through the
// path every node's reader takes (idl/sample_guard.h: refuse or read), and for what is read,
// the contract's conversions and the command check (idl/conversions.h, against the paper
// aircraft's command_limits: what it accepts lies within them). Nothing may crash,
// throw, or read outside the payload; a refused payload leaves nothing half-applied.
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/powertrain_statePubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/conversions.h"
#include "idl/sample_guard.h"

namespace {

namespace msg = evtol_msgs::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// Reads the payload as T; true when the guard accepted it.
template <class PubSubType, class Sample>
bool read(const std::uint8_t* data, std::size_t size, Sample& out) {
  static auto rejected = std::make_shared<evtol::dds::RejectedSamples>("fuzz");
  static evtol::dds::GuardedType<PubSubType> type(rejected);
  SerializedPayload_t p(static_cast<std::uint32_t>(size));
  if (size) std::memcpy(p.data, data, size);
  p.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&p, &out);
}

const evtol::ActuatorLayout& layout() {  // the paper aircraft's actuators
  static const evtol::ActuatorLayout l = [] {
    evtol::ActuatorLayout a;
    a.aircraft_name = "fuzz";
    for (int i = 0; i < 6; ++i) a.rotor_names.push_back("r" + std::to_string(i));
    for (int i = 0; i < 4; ++i) a.surface_names.push_back("s" + std::to_string(i));
    // The paper aircraft's command_limits (config/aircraft/paper_evtol.yaml).
    constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
    a.limits.rotor_speed_radps = {0.0, 157.0};
    a.limits.collective_rad = {-10.0 * kRadPerDeg, 50.0 * kRadPerDeg};
    a.limits.deflection_rad = {-25.0 * kRadPerDeg, 25.0 * kRadPerDeg};
    a.limits.tilt_rad.assign(6, {-10.0 * kRadPerDeg, 95.0 * kRadPerDeg});
    return a;
  }();
  return l;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  msg::ActuatorCommand command;
  if (read<msg::ActuatorCommandPubSubType>(data, size, command)) {
    evtol::AircraftControls u = layout().make_controls();
    const evtol::AircraftControls before = u;
    std::string error;
    if (!evtol::from_msg(command, layout(), u, &error)) {
      if (error.empty() || u.rotor_speed_radps != before.rotor_speed_radps) __builtin_trap();  // said why, applied nothing
    } else {
      // What is accepted lies within the aircraft's limits (idl/contract/command_limits.h).
      const evtol::CommandLimits& l = layout().limits;
      for (std::size_t i = 0; i < u.rotor_speed_radps.size(); ++i) {
        if (!l.rotor_speed_radps.contains(u.rotor_speed_radps[i]) || !l.collective_rad.contains(u.rotor_collective_rad[i]) ||
            !l.tilt_rad[i].contains(u.tilt_cmd_rad[i])) {
          __builtin_trap();
        }
      }
      for (double d : u.deflection_rad) {
        if (!l.deflection_rad.contains(d)) __builtin_trap();
      }
    }
  }
  msg::SensorSample sensors;
  if (read<msg::SensorSamplePubSubType>(data, size, sensors)) (void)evtol::from_msg(sensors);
  msg::VehicleState state;
  if (read<msg::VehicleStatePubSubType>(data, size, state)) (void)evtol::from_msg(state);
  msg::PowertrainState powertrain;
  if (read<msg::PowertrainStatePubSubType>(data, size, powertrain)) (void)evtol::from_msg(powertrain);
  msg::SimControl control;
  (void)read<msg::SimControlPubSubType>(data, size, control);
  msg::SimStatus status;
  (void)read<msg::SimStatusPubSubType>(data, size, status);
  return 0;
}
