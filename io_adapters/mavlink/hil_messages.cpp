#include "io_adapters/mavlink/hil_messages.h"

#include <algorithm>
#include <cmath>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"

namespace evtol::mavlink {
namespace {

std::uint64_t usec(std::int64_t ns) { return ns > 0 ? static_cast<std::uint64_t>(ns / 1000) : 0; }

double clamp_to(double v, double lo, double hi) { return std::clamp(std::round(v), lo, hi); }

}  // namespace

Message hil_sensor_from(const SensorFrame& s) {
  Message m(hil_sensor());
  m.set_u64("time_usec", usec(s.time_ns));
  const char* acc[] = {"xacc", "yacc", "zacc"};
  const char* gyro[] = {"xgyro", "ygyro", "zgyro"};
  const char* mag[] = {"xmag", "ymag", "zmag"};
  for (int i = 0; i < 3; ++i) {
    m.set(acc[i], s.imu.specific_force_body_mps2[i]);
    m.set(gyro[i], s.imu.angular_rate_body_radps[i]);
    m.set(mag[i], s.magnetic_field_body_gauss[i]);
  }
  m.set("abs_pressure", s.baro.pressure_pa / 100.0);
  m.set("diff_pressure", s.air.differential_pressure_pa / 100.0);
  m.set("pressure_alt", s.baro.pressure_altitude_m);
  m.set("temperature", s.baro.temperature_k - 273.15);
  std::uint32_t updated = 0;
  if (s.new_mask & kSensorImu) updated |= kUpdatedAcc | kUpdatedGyro;
  if (s.new_mask & kSensorMag) updated |= kUpdatedMag;
  if (s.new_mask & kSensorBaro) updated |= kUpdatedAbsPressure | kUpdatedPressureAlt | kUpdatedTemperature;
  if (s.new_mask & kSensorAirData) updated |= kUpdatedDiffPressure;
  m.set("fields_updated", updated);
  return m;
}

Message hil_gps_from(const SensorFrame& s) {
  const GnssMeasurement& g = s.gnss;
  Message m(hil_gps());
  m.set_u64("time_usec", usec(g.fix_time_ns));
  m.set("fix_type", g.fix_type);
  m.set("lat", clamp_to(g.position.latitude_deg * 1e7, -9e8, 9e8));
  m.set("lon", clamp_to(g.position.longitude_deg * 1e7, -1.8e9, 1.8e9));
  m.set("alt", clamp_to(g.position.altitude_msl_m * 1e3, -2.1e9, 2.1e9));
  m.set("eph", clamp_to(g.horizontal_accuracy_m * 100.0, 0.0, 65534.0));
  m.set("epv", clamp_to(g.vertical_accuracy_m * 100.0, 0.0, 65534.0));
  const Vec3& v = g.vel_ned_mps;
  const double ground = std::hypot(v.x(), v.y());
  m.set("vel", clamp_to(ground * 100.0, 0.0, 65534.0));
  m.set("vn", clamp_to(v.x() * 100.0, -32767.0, 32767.0));
  m.set("ve", clamp_to(v.y() * 100.0, -32767.0, 32767.0));
  m.set("vd", clamp_to(v.z() * 100.0, -32767.0, 32767.0));
  double cog = rad_to_deg(std::atan2(v.y(), v.x()));
  if (cog < 0.0) cog += 360.0;
  m.set("cog", ground > 0.1 ? clamp_to(cog * 100.0, 0.0, 35999.0) : 65535.0);  // unknown when standing
  m.set("satellites_visible", g.satellites);
  return m;
}

Message hil_state_quaternion_from(const VehicleTruth& t) {
  Message m(hil_state_quaternion());
  m.set_u64("time_usec", usec(t.time_ns));
  const double q[4] = {t.q_ned_body.w(), t.q_ned_body.x(), t.q_ned_body.y(), t.q_ned_body.z()};
  for (int i = 0; i < 4; ++i) m.set("attitude_quaternion", q[i], i);
  m.set("rollspeed", t.omega_body_radps.x());
  m.set("pitchspeed", t.omega_body_radps.y());
  m.set("yawspeed", t.omega_body_radps.z());
  m.set("lat", clamp_to(t.geodetic.latitude_deg * 1e7, -9e8, 9e8));
  m.set("lon", clamp_to(t.geodetic.longitude_deg * 1e7, -1.8e9, 1.8e9));
  m.set("alt", clamp_to(t.geodetic.altitude_msl_m * 1e3, -2.1e9, 2.1e9));
  const char* vel[] = {"vx", "vy", "vz"};
  const char* acc[] = {"xacc", "yacc", "zacc"};
  for (int i = 0; i < 3; ++i) {
    m.set(vel[i], clamp_to(t.vel_ned_mps[i] * 100.0, -32767.0, 32767.0));
    m.set(acc[i], clamp_to(t.specific_force_body_mps2[i] / kGravity_mps2 * 1000.0, -32767.0, 32767.0));
  }
  m.set("true_airspeed", clamp_to(t.true_airspeed_mps * 100.0, 0.0, 65535.0));
  // Indicated airspeed taken as the equivalent airspeed TAS sqrt(rho / rho0), with the
  // standard atmosphere at the truth's altitude (no temperature offset: this is the
  // truth message; the sensed airspeeds come from HIL_SENSOR's diff_pressure).
  const double alt = std::clamp(t.geodetic.altitude_msl_m, -2000.0, 32000.0);
  const double eas = t.true_airspeed_mps * std::sqrt(isa(alt).density_kgpm3 / isa(0.0).density_kgpm3);
  m.set("ind_airspeed", clamp_to(eas * 100.0, 0.0, 65535.0));
  return m;
}

}  // namespace evtol::mavlink
