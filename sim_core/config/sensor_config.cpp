#include "sim_core/config/sensor_config.h"

namespace evtol {

SensorSuiteParams read_sensor_suite(const ConfigNode& node) {
  MapReader m(node);
  SensorSuiteParams p;
  {
    MapReader r(m.required("imu"));
    p.imu.accel_noise_mps2 = r.non_negative("accel_noise_mps2");
    p.imu.accel_bias_mps2 = r.non_negative("accel_bias_mps2");
    p.imu.accel_bias_walk_mps2_per_sqrt_s = r.non_negative("accel_bias_walk_mps2_per_sqrt_s");
    p.imu.gyro_noise_radps = r.non_negative("gyro_noise_radps");
    p.imu.gyro_bias_radps = r.non_negative("gyro_bias_radps");
    p.imu.gyro_bias_walk_radps_per_sqrt_s = r.non_negative("gyro_bias_walk_radps_per_sqrt_s");
    r.finish();
  }
  {
    MapReader r(m.required("magnetometer"));
    p.magnetometer_rate_hz = r.positive("rate_hz");
    const ConfigNode f = r.required("field_ned_gauss");
    const auto v = f.as_doubles();
    if (v.size() != 3) f.fail("expected [north, east, down]");
    p.magnetometer.field_ned_gauss = Vec3(v[0], v[1], v[2]);
    if (p.magnetometer.field_ned_gauss.norm() < 0.1 || p.magnetometer.field_ned_gauss.norm() > 0.7) {
      f.fail("the Earth's field is 0.22-0.67 gauss everywhere; check the unit");
    }
    p.magnetometer.noise_gauss = r.non_negative("noise_gauss");
    p.magnetometer.bias_gauss = r.non_negative("bias_gauss");
    r.finish();
  }
  {
    MapReader r(m.required("barometer"));
    p.barometer_rate_hz = r.positive("rate_hz");
    p.barometer.pressure_noise_pa = r.non_negative("pressure_noise_pa");
    p.barometer.pressure_bias_pa = r.non_negative("pressure_bias_pa");
    p.barometer.temperature_noise_k = r.non_negative("temperature_noise_k");
    r.finish();
  }
  {
    MapReader r(m.required("air_data"));
    p.air_data_rate_hz = r.positive("rate_hz");
    p.air_data.differential_pressure_noise_pa = r.non_negative("differential_pressure_noise_pa");
    p.air_data.vanes = r.required("vanes").as_bool();
    p.air_data.vane_noise_rad = r.non_negative("vane_noise_rad");
    r.finish();
  }
  {
    MapReader r(m.required("gnss"));
    p.gnss.rate_hz = r.positive("rate_hz");
    p.gnss.latency_s = r.non_negative("latency_s");
    p.gnss.horizontal_noise_m = r.non_negative("horizontal_noise_m");
    p.gnss.vertical_noise_m = r.non_negative("vertical_noise_m");
    p.gnss.velocity_noise_mps = r.non_negative("velocity_noise_mps");
    p.gnss.satellites = r.positive_int("satellites");
    r.finish();
  }
  m.finish();
  return p;
}

SensorSuiteParams load_sensor_file(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader m(root);
  const SensorSuiteParams p = read_sensor_suite(m.required("sensors"));
  m.finish();
  return p;
}

}  // namespace evtol
