#pragma once
// The far side of the HIL link: what a flight controller reconstructs from the HIL
// messages (the inverse of hil_messages.h), for the controller stub running as a
// "flight controller" behind a wire.
//   HIL_GPS is kept until the next HIL_SENSOR, whose frame then carries the GNSS bit;
//   HIL_SENSOR completes a sample: hPa -> Pa, degC -> K, the airspeeds from the
//   differential pressure by the isentropic relation (indicated at sea-level ISA, true
//   at the sample's static pressure and temperature, as the sim's air-data sensor).
// The vanes do not cross MAVLink (HIL_SENSOR has no fields for them): the sample says
// vanes_present = false and the controller runs without sideslip.

#include <cstdint>

#include "io_adapters/mavlink/hil_messages.h"
#include "idl/contract/sensor_frame.h"

namespace evtol::mavlink {

class HilReceiver {
 public:
  void on_hil_gps(const Message& hil_gps);
  // The sample this HIL_SENSOR completes; frame counts the HIL_SENSORs received.
  const SensorFrame& on_hil_sensor(const Message& hil_sensor);
  const SensorFrame& last() const { return s_; }

 private:
  SensorFrame s_;
  bool gps_pending_ = false;
  std::uint64_t count_ = 0;
};

}  // namespace evtol::mavlink
