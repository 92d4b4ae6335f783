#include "io_adapters/mavlink/hil_receiver.h"

#include "sim_core/environment/air_data_relations.h"

namespace evtol::mavlink {
namespace {

bool group(std::uint32_t updated, std::uint32_t bits) { return (updated & bits) == bits; }

}  // namespace

void HilReceiver::on_hil_gps(const Message& m) {
  GnssMeasurement& g = s_.gnss;
  g.fix_time_ns = static_cast<std::int64_t>(m.get_u64("time_usec")) * 1000;
  g.fix_type = static_cast<int>(m.get("fix_type"));
  g.satellites = static_cast<int>(m.get("satellites_visible"));
  g.position.latitude_deg = m.get("lat") * 1e-7;
  g.position.longitude_deg = m.get("lon") * 1e-7;
  g.position.altitude_msl_m = m.get("alt") * 1e-3;
  g.horizontal_accuracy_m = m.get("eph") * 0.01;
  g.vertical_accuracy_m = m.get("epv") * 0.01;
  g.vel_ned_mps = Vec3(m.get("vn"), m.get("ve"), m.get("vd")) * 0.01;
  gps_pending_ = true;
}

const SensorFrame& HilReceiver::on_hil_sensor(const Message& m) {
  s_.frame = count_++;
  s_.time_ns = static_cast<std::int64_t>(m.get_u64("time_usec")) * 1000;
  const auto updated = static_cast<std::uint32_t>(m.get("fields_updated"));
  s_.new_mask = 0;
  if (group(updated, kUpdatedAcc | kUpdatedGyro)) s_.new_mask |= kSensorImu;
  if (group(updated, kUpdatedMag)) s_.new_mask |= kSensorMag;
  if (group(updated, kUpdatedAbsPressure | kUpdatedPressureAlt | kUpdatedTemperature)) s_.new_mask |= kSensorBaro;
  if (group(updated, kUpdatedDiffPressure)) s_.new_mask |= kSensorAirData;
  if (gps_pending_) s_.new_mask |= kSensorGnss;
  gps_pending_ = false;
  s_.imu.specific_force_body_mps2 = Vec3(m.get("xacc"), m.get("yacc"), m.get("zacc"));
  s_.imu.angular_rate_body_radps = Vec3(m.get("xgyro"), m.get("ygyro"), m.get("zgyro"));
  s_.magnetic_field_body_gauss = Vec3(m.get("xmag"), m.get("ymag"), m.get("zmag"));
  s_.baro.pressure_pa = m.get("abs_pressure") * 100.0;
  s_.baro.temperature_k = m.get("temperature") + 273.15;
  s_.baro.pressure_altitude_m = m.get("pressure_alt");
  s_.air.differential_pressure_pa = m.get("diff_pressure") * 100.0;
  s_.air.indicated_airspeed_mps =
      air_data::airspeed_from_impact_pressure(s_.air.differential_pressure_pa, air_data::kP0_pa, air_data::kT0_k);
  s_.air.true_airspeed_mps = s_.baro.pressure_pa > 0.0 && s_.baro.temperature_k > 0.0
                                 ? air_data::airspeed_from_impact_pressure(s_.air.differential_pressure_pa,
                                                                           s_.baro.pressure_pa, s_.baro.temperature_k)
                                 : 0.0;
  s_.air.angle_of_attack_rad = 0.0;
  s_.air.sideslip_rad = 0.0;
  s_.vanes_present = false;
  return s_;
}

}  // namespace evtol::mavlink
