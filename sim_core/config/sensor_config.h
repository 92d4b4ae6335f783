#pragma once
// Sensor-suite YAML (config/sensors/*.yaml) -> SensorSuiteParams. Every key is
// required (a missing noise figure is an error, not a silent zero):
//
//   sensors:
//     imu: {accel_noise_mps2, accel_bias_mps2, accel_bias_walk_mps2_per_sqrt_s,
//           gyro_noise_radps, gyro_bias_radps, gyro_bias_walk_radps_per_sqrt_s}
//     magnetometer: {rate_hz, field_ned_gauss: [n, e, d], noise_gauss, bias_gauss}
//     barometer: {rate_hz, pressure_noise_pa, pressure_bias_pa, temperature_noise_k}
//     air_data: {rate_hz, differential_pressure_noise_pa, vanes: true|false, vane_noise_rad}
//     gnss: {rate_hz, latency_s, horizontal_noise_m, vertical_noise_m, velocity_noise_mps, satellites}

#include <string>

#include "common/config_node.h"
#include "sim_core/sensors/sensor_suite.h"

namespace evtol {

SensorSuiteParams read_sensor_suite(const ConfigNode& sensors_map);
SensorSuiteParams load_sensor_file(const std::string& path);

}  // namespace evtol
