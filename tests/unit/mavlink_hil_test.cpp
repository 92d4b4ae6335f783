// Sim samples -> MAVLink HIL messages (io_adapters/mavlink/hil_messages.h): units and
// conventions of common.xml, fields_updated from the sample's mask, and the encoded
// frames decode to the same values.

#include "io_adapters/mavlink/hil_messages.h"

#include <cmath>

#include <gtest/gtest.h>

#include "io_adapters/mavlink/frame.h"
#include "io_adapters/mavlink/hil_receiver.h"
#include "sim_core/sensors/air_data.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"

namespace evtol::mavlink {
namespace {

SensorFrame sample() {
  SensorFrame s;
  s.frame = 50;
  s.time_ns = 1000000000;
  s.new_mask = kSensorImu | kSensorBaro | kSensorGnss;
  s.imu.specific_force_body_mps2 = Vec3(0.1, -0.2, -9.81);
  s.imu.angular_rate_body_radps = Vec3(0.01, -0.02, 0.03);
  s.magnetic_field_body_gauss = Vec3(0.21, 0.01, 0.43);
  s.baro = {95460.0, 281.15, 520.3};
  s.air.differential_pressure_pa = 1500.0;
  s.gnss.fix_type = 3;
  s.gnss.satellites = 14;
  s.gnss.fix_time_ns = 900000000;
  s.gnss.position = {48.1234567, 11.6543210, 620.5};
  s.gnss.vel_ned_mps = Vec3(0.0, 30.0, -1.5);  // due east, climbing
  s.gnss.horizontal_accuracy_m = 1.0;
  s.gnss.vertical_accuracy_m = 2.0;
  return s;
}

TEST(MavlinkHil, SensorMessageUnitsAndUpdatedFields) {
  const Message m = hil_sensor_from(sample());
  EXPECT_EQ(m.get_u64("time_usec"), 1000000u);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("zacc")), -9.81f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("ygyro")), -0.02f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("zmag")), 0.43f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("abs_pressure")), 954.60f);  // hPa
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("diff_pressure")), 15.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("temperature")), 8.0f);      // degC
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("pressure_alt")), 520.3f);
  // IMU and barometer new, magnetometer and air data not (common.xml bit values).
  EXPECT_EQ(static_cast<std::uint32_t>(m.get("fields_updated")), 0x3Fu | 0x200u | 0x800u | 0x1000u);
}

TEST(MavlinkHil, GpsMessageUnits) {
  const Message m = hil_gps_from(sample());
  EXPECT_EQ(m.get_u64("time_usec"), 900000u) << "the fix's own time, 100 ms behind";
  EXPECT_EQ(m.get("lat"), 481234567.0);
  EXPECT_EQ(m.get("lon"), 116543210.0);
  EXPECT_EQ(m.get("alt"), 620500.0);
  EXPECT_EQ(m.get("eph"), 100.0);
  EXPECT_EQ(m.get("epv"), 200.0);
  EXPECT_EQ(m.get("vel"), 3000.0);
  EXPECT_EQ(m.get("ve"), 3000.0);
  EXPECT_EQ(m.get("vd"), -150.0);
  EXPECT_EQ(m.get("cog"), 9000.0) << "due east";
  EXPECT_EQ(m.get("fix_type"), 3.0);
  EXPECT_EQ(m.get("satellites_visible"), 14.0);
  SensorFrame still = sample();
  still.gnss.vel_ned_mps = Vec3::Zero();
  EXPECT_EQ(hil_gps_from(still).get("cog"), 65535.0) << "course unknown when standing";
}

TEST(MavlinkHil, StateQuaternionFromTruth) {
  VehicleTruth t;
  t.time_ns = 20000000;
  t.q_ned_body = quat_from_euler({0.0, deg_to_rad(5.0), deg_to_rad(90.0)});
  t.omega_body_radps = Vec3(0.0, 0.05, 0.0);
  t.geodetic = {48.1, 11.6, 3520.0};
  t.vel_ned_mps = Vec3(0.0, 50.0, 0.0);
  t.specific_force_body_mps2 = Vec3(0.0, 0.0, -kGravity_mps2);
  t.true_airspeed_mps = 50.0;
  const Message m = hil_state_quaternion_from(t);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("attitude_quaternion", 0)), static_cast<float>(t.q_ned_body.w()));
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("attitude_quaternion", 3)), static_cast<float>(t.q_ned_body.z()));
  EXPECT_EQ(m.get("vy"), 5000.0);
  EXPECT_EQ(m.get("zacc"), -1000.0) << "1 g in mG";
  EXPECT_EQ(m.get("true_airspeed"), 5000.0);
  // Equivalent airspeed at 3520 m ISA: 50 sqrt(rho/rho0).
  EXPECT_NEAR(m.get("ind_airspeed"), 5000.0 * std::sqrt(isa(3520.0).density_kgpm3 / 1.225), 1.0);
}

TEST(MavlinkHil, EncodedHilFramesDecodeToTheSameValues) {
  const Message sensor = hil_sensor_from(sample());
  const auto bytes = encode_v2(sensor, 7, 1, 200);
  Parser p;
  const auto frames = p.push(bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].header.component_id, 200);
  EXPECT_EQ(frames[0].message.get("abs_pressure"), sensor.get("abs_pressure"));
  EXPECT_EQ(frames[0].message.get("fields_updated"), sensor.get("fields_updated"));
}

// The far side (hil_receiver.h): what a flight controller rebuilds from the wire is the
// sim's sample within the wire's resolution (float32, degE7, mm, cm/s), the GNSS bit on
// the sample after a HIL_GPS only, and the airspeeds by the isentropic relation.
TEST(MavlinkHil, ReceiverRebuildsTheSampleFromTheWire) {
  SensorFrame s = sample();
  s.new_mask |= kSensorAirData | kSensorMag;
  Parser parser;
  HilReceiver rx;
  for (const Message& m : {hil_gps_from(s), hil_sensor_from(s)}) {
    for (const ParsedFrame& f : parser.push(encode_v2(m, 0, 1, 1))) {
      if (f.header.message_id == hil_gps().id) rx.on_hil_gps(f.message);
      if (f.header.message_id == hil_sensor().id) rx.on_hil_sensor(f.message);
    }
  }
  const SensorFrame& r = rx.last();
  EXPECT_EQ(r.time_ns, s.time_ns);
  EXPECT_EQ(r.new_mask, s.new_mask);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.imu.specific_force_body_mps2[i], s.imu.specific_force_body_mps2[i], 1e-6);
    EXPECT_NEAR(r.imu.angular_rate_body_radps[i], s.imu.angular_rate_body_radps[i], 1e-8);
    EXPECT_NEAR(r.magnetic_field_body_gauss[i], s.magnetic_field_body_gauss[i], 1e-7);
    EXPECT_NEAR(r.gnss.vel_ned_mps[i], s.gnss.vel_ned_mps[i], 0.005);
  }
  EXPECT_NEAR(r.baro.pressure_pa, s.baro.pressure_pa, 0.01);
  EXPECT_NEAR(r.baro.temperature_k, s.baro.temperature_k, 1e-4);
  EXPECT_NEAR(r.baro.pressure_altitude_m, s.baro.pressure_altitude_m, 1e-4);
  EXPECT_NEAR(r.air.differential_pressure_pa, 1500.0, 1e-3);
  // 1500 Pa: 49.3 m/s indicated (sea-level ISA); true at 95460 Pa and 281.15 K.
  EXPECT_NEAR(r.air.indicated_airspeed_mps, air_data::airspeed_from_impact_pressure(1500.0, 101325.0, 288.15), 1e-4);
  EXPECT_NEAR(r.air.true_airspeed_mps, air_data::airspeed_from_impact_pressure(1500.0, 95460.0, 281.15), 1e-4);
  EXPECT_NEAR(r.air.true_airspeed_mps, std::sqrt(2.0 * 1500.0 / (95460.0 / (287.05287 * 281.15))), 0.3)
      << "near the incompressible 0.5 rho V^2";
  EXPECT_FALSE(r.vanes_present);
  EXPECT_EQ(r.gnss.fix_type, 3);
  EXPECT_EQ(r.gnss.satellites, 14);
  EXPECT_EQ(r.gnss.fix_time_ns, s.gnss.fix_time_ns);
  EXPECT_NEAR(r.gnss.position.latitude_deg, s.gnss.position.latitude_deg, 1e-7);
  EXPECT_NEAR(r.gnss.position.longitude_deg, s.gnss.position.longitude_deg, 1e-7);
  EXPECT_NEAR(r.gnss.position.altitude_msl_m, s.gnss.position.altitude_msl_m, 1e-3);
  EXPECT_NEAR(r.gnss.horizontal_accuracy_m, 1.0, 1e-9);
  // The next HIL_SENSOR without a HIL_GPS before it has no GNSS bit.
  EXPECT_EQ(rx.on_hil_sensor(hil_sensor_from(s)).new_mask & kSensorGnss, 0u);
  EXPECT_EQ(rx.last().frame, 1u);
}

}  // namespace
}  // namespace evtol::mavlink
