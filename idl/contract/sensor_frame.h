#pragma once
// What the sensors measured at one frame start: the sample a controller or an autopilot
// reads (SensorSample over DDS, HIL_SENSOR / HIL_GPS over MAVLink, the CAN sensor frames).
// Plain values in SI units and the project's frames (sim_core/math/frames.h); the sensor
// models (sim_core/sensors/) fill it, the codecs and the controller read it.

#include <cstdint>

#include "sim_core/environment/geodesy.h"
#include "sim_core/math/frames.h"

namespace evtol {

// Bits of SensorFrame::new_mask (the same values as the IDL's SENSOR_*).
inline constexpr std::uint32_t kSensorImu = 1, kSensorMag = 2, kSensorBaro = 4, kSensorAirData = 8,
                               kSensorGnss = 16;

struct ImuMeasurement {
  Vec3 specific_force_body_mps2 = Vec3::Zero();
  Vec3 angular_rate_body_radps = Vec3::Zero();
};

struct BarometerMeasurement {
  double pressure_pa = 0.0, temperature_k = 0.0, pressure_altitude_m = 0.0;
};

struct AirDataMeasurement {
  double differential_pressure_pa = 0.0, indicated_airspeed_mps = 0.0, true_airspeed_mps = 0.0;
  double angle_of_attack_rad = 0.0, sideslip_rad = 0.0;
};

struct GnssMeasurement {
  int fix_type = 0;  // 0 none, 3 3-D
  int satellites = 0;
  std::int64_t fix_time_ns = 0;
  Geodetic position;
  Vec3 vel_ned_mps = Vec3::Zero();
  double horizontal_accuracy_m = 0.0, vertical_accuracy_m = 0.0, speed_accuracy_mps = 0.0;
};

struct SensorFrame {
  std::uint64_t frame = 0;
  std::int64_t time_ns = 0;
  std::uint32_t new_mask = 0;
  ImuMeasurement imu;
  Vec3 magnetic_field_body_gauss = Vec3::Zero();
  BarometerMeasurement baro;
  AirDataMeasurement air;
  bool vanes_present = false;
  GnssMeasurement gnss;
  std::int64_t utc_start_usec = 0;  // UTC of sim time 0 [us since 1970], the scenario's start_utc
};

}  // namespace evtol
