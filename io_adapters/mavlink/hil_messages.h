#pragma once
// Sim samples -> the MAVLink HIL messages an autopilot reads (PX4/ArduPilot HIL
// conventions, common.xml units), pure functions:
//   HIL_SENSOR: specific force [m/s^2] and rates [rad/s] body FRD, field [gauss],
//     abs/diff pressure [hPa], pressure altitude [m], temperature [degC];
//     fields_updated from the sample's new_mask (IMU -> acc+gyro bits, MAG -> mag bits,
//     BARO -> abs_pressure + pressure_alt + temperature, AIR_DATA -> diff_pressure).
//   HIL_GPS: lat/lon [degE7], alt MSL [mm], eph/epv [cm] (PX4 reads them as cm; the
//     XML calls them DOP x 100), ground speed, NED velocity [cm/s], course [cdeg].
//   HIL_STATE_QUATERNION (truth): attitude w,x,y,z, rates, position, velocity [cm/s],
//     true and equivalent (ISA) airspeed [cm/s], specific force [mG].
// time_usec is sim time (time since the sim's start), so lockstep runs stay
// deterministic.

#include "io_adapters/mavlink/message.h"
#include "idl/contract/sensor_frame.h"
#include "idl/contract/vehicle_truth.h"

namespace evtol::mavlink {

// HIL_SENSOR_UPDATED_FLAGS (common.xml).
inline constexpr std::uint32_t kUpdatedAcc = 0x7, kUpdatedGyro = 0x38, kUpdatedMag = 0x1C0,
                               kUpdatedAbsPressure = 0x200, kUpdatedDiffPressure = 0x400,
                               kUpdatedPressureAlt = 0x800, kUpdatedTemperature = 0x1000;

Message hil_sensor_from(const SensorFrame& s);
Message hil_gps_from(const SensorFrame& s);
Message hil_state_quaternion_from(const VehicleTruth& t);

}  // namespace evtol::mavlink
