// Library structs <-> DDS samples (idl/conversions.h), through the
// generated CDR serialisation, and the shipped DDS profiles (network rules of
// DESIGN.md: loopback and shared memory only, no multicast).

#include "idl/conversions.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/powertrain_statePubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "idl/contract/actuator_layout.h"

namespace evtol {
namespace {

namespace msg = evtol_msgs::msg;

double deg_to_rad(double deg) { return deg * (3.14159265358979323846 / 180.0); }
using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class PubSub, class T>
T through_cdr(const T& in) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

SensorFrame sample_frame() {
  SensorFrame s;
  s.frame = 123456789012ULL;
  s.time_ns = 2469135780240000LL;
  s.new_mask = kSensorImu | kSensorGnss;
  s.imu.specific_force_body_mps2 = Vec3(0.1, -0.2, -9.81);
  s.imu.angular_rate_body_radps = Vec3(0.01, 0.02, -0.03);
  s.magnetic_field_body_gauss = Vec3(0.21, 0.015, 0.436);
  s.baro = {95000.5, 283.1, 540.25};
  s.air = {1234.5, 45.1, 46.2, 0.05, -0.01};
  s.vanes_present = true;
  s.gnss.fix_type = 3;
  s.gnss.satellites = 14;
  s.gnss.fix_time_ns = 2469135680240000LL;
  s.gnss.position = {48.1000123456789, 11.6000987654321, 620.5};
  s.gnss.vel_ned_mps = Vec3(50.0, 1.0, -0.5);
  s.gnss.horizontal_accuracy_m = 1.0;
  s.gnss.vertical_accuracy_m = 2.0;
  s.gnss.speed_accuracy_mps = 0.05;
  return s;
}

TEST(Conversions, SensorSampleSurvivesTheWireBitForBit) {
  const SensorFrame s = sample_frame();
  const msg::SensorSample m = through_cdr<msg::SensorSamplePubSubType>(to_msg(s, 7));
  EXPECT_EQ(m.vehicle_id(), 7u);
  const SensorFrame r = from_msg(m);
  EXPECT_EQ(r.frame, s.frame);
  EXPECT_EQ(r.time_ns, s.time_ns);
  EXPECT_EQ(r.new_mask, s.new_mask);
  EXPECT_EQ(r.imu.specific_force_body_mps2, s.imu.specific_force_body_mps2);
  EXPECT_EQ(r.imu.angular_rate_body_radps, s.imu.angular_rate_body_radps);
  EXPECT_EQ(r.magnetic_field_body_gauss, s.magnetic_field_body_gauss);
  EXPECT_EQ(r.baro.pressure_pa, s.baro.pressure_pa);
  EXPECT_EQ(r.baro.temperature_k, s.baro.temperature_k);
  EXPECT_EQ(r.baro.pressure_altitude_m, s.baro.pressure_altitude_m);
  EXPECT_EQ(r.air.differential_pressure_pa, s.air.differential_pressure_pa);
  EXPECT_EQ(r.air.indicated_airspeed_mps, s.air.indicated_airspeed_mps);
  EXPECT_EQ(r.air.true_airspeed_mps, s.air.true_airspeed_mps);
  EXPECT_EQ(r.air.angle_of_attack_rad, s.air.angle_of_attack_rad);
  EXPECT_EQ(r.air.sideslip_rad, s.air.sideslip_rad);
  EXPECT_EQ(r.vanes_present, true);
  EXPECT_EQ(r.gnss.fix_type, 3);
  EXPECT_EQ(r.gnss.satellites, 14);
  EXPECT_EQ(r.gnss.fix_time_ns, s.gnss.fix_time_ns);
  EXPECT_EQ(r.gnss.position.latitude_deg, s.gnss.position.latitude_deg);
  EXPECT_EQ(r.gnss.position.longitude_deg, s.gnss.position.longitude_deg);
  EXPECT_EQ(r.gnss.position.altitude_msl_m, s.gnss.position.altitude_msl_m);
  EXPECT_EQ(r.gnss.vel_ned_mps, s.gnss.vel_ned_mps);
  EXPECT_EQ(r.gnss.vertical_accuracy_m, 2.0);
}

TEST(Conversions, VehicleStateCarriesTruthAndPerPartLoads) {
  VehicleTruth t;
  t.frame = 42;
  t.time_ns = 840000000;
  t.q_ned_body = quat_from_euler({0.1, 0.2, 0.3});
  t.euler = {0.1, 0.2, 0.3};
  t.pos_ned_m = Vec3(1, 2, -3);
  t.rotor_speed_radps = {100, 101, 102, 103, 104, 105};
  t.rotor_thrust_n = {3000, 3001, 3002, 3003, 3004, 3005};
  t.tilt_rad = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  t.surface_deflection_rad = {0.01, -0.01, 0.02, -0.02};
  t.loads.rotors.force_body_n = Vec3(0, 0, -18000);
  t.loads.gear.force_body_n = Vec3(0, 0, -1613);
  t.loads.weight_on_wheels = true;
  const msg::VehicleState m = through_cdr<msg::VehicleStatePubSubType>(to_msg(t, 1));
  EXPECT_EQ(m.frame(), 42u);
  EXPECT_EQ(m.q_ned_body().w(), t.q_ned_body.w());
  EXPECT_EQ(m.q_ned_body().z(), t.q_ned_body.z());
  EXPECT_EQ(m.yaw_rad(), 0.3);
  EXPECT_EQ(m.position_ned_m().z(), -3.0);
  EXPECT_EQ(m.rotor_speed_radps(), t.rotor_speed_radps);
  EXPECT_EQ(m.rotor_thrust_n(), t.rotor_thrust_n);
  EXPECT_EQ(m.surface_deflection_rad(), t.surface_deflection_rad);
  EXPECT_EQ(m.total().force_body_n().z(), -18000.0 - 1613.0);
  EXPECT_EQ(m.gear().force_body_n().z(), -1613.0);
  EXPECT_TRUE(m.weight_on_wheels());
  // Back to the truth's kinematics (what the MAVLink adapter sends as HIL_STATE_QUATERNION).
  const VehicleTruth back = from_msg(m);
  EXPECT_EQ(back.frame, 42u);
  EXPECT_EQ(back.time_ns, t.time_ns);
  EXPECT_EQ(back.q_ned_body.coeffs(), t.q_ned_body.coeffs());
  EXPECT_EQ(back.pos_ned_m, t.pos_ned_m);
  EXPECT_EQ(back.euler.pitch_rad, 0.2);
  EXPECT_EQ(back.rotor_thrust_n, t.rotor_thrust_n);
  EXPECT_EQ(back.tilt_rad, t.tilt_rad);
}

// Every field through the wire and back, bit for bit; the in-place form gives the same
// sample and keeps the sequences' storage (the sim's per-frame writer relies on it).
TEST(Conversions, PowertrainStateRoundTripsEveryFieldBitForBit) {
  PowertrainTruth t;
  t.frame = 123456789012ULL;
  t.time_ns = 2469135780240000LL;
  t.bus_voltage_v = 683.91234567890123;
  t.pack_current_a = 512.25;
  t.pack_power_w = 350331.0625;
  t.available_power_w = 1.0e6 / 3.0;
  t.pack_limited = true;
  t.state_of_charge = 0.6543210987654321;
  t.energy_delivered_j = 1.3385e8 + 0.1;
  t.rotor_speed_radps = {100, 100.5, 99.25, 101, 98.75, 100.125};
  t.motor_current_a = {80.1, 80.2, 80.3, 80.4, 80.5, 80.6};
  t.rotor_torque_nm = {510.5, -511.25, 512, -513.5, 514, -515.75};  // counter-rotating pairs
  t.shaft_power_w = {51050, 51380.6, 50816, 51863.5, 50757.5, 51639.4};
  t.bus_power_w = {58000.1, 58000.2, 58000.3, 58000.4, 58000.5, 58000.6};
  const msg::PowertrainState m = through_cdr<msg::PowertrainStatePubSubType>(to_msg(t, 7));
  EXPECT_EQ(m.vehicle_id(), 7u);
  EXPECT_EQ(m.sim_time_ns(), t.time_ns);
  const PowertrainTruth r = from_msg(m);
  EXPECT_EQ(r.frame, t.frame);
  EXPECT_EQ(r.time_ns, t.time_ns);
  EXPECT_EQ(r.bus_voltage_v, t.bus_voltage_v);
  EXPECT_EQ(r.pack_current_a, t.pack_current_a);
  EXPECT_EQ(r.pack_power_w, t.pack_power_w);
  EXPECT_EQ(r.available_power_w, t.available_power_w);
  EXPECT_TRUE(r.pack_limited);
  EXPECT_EQ(r.state_of_charge, t.state_of_charge);
  EXPECT_EQ(r.energy_delivered_j, t.energy_delivered_j);
  EXPECT_EQ(r.rotor_speed_radps, t.rotor_speed_radps);
  EXPECT_EQ(r.motor_current_a, t.motor_current_a);
  EXPECT_EQ(r.rotor_torque_nm, t.rotor_torque_nm);
  EXPECT_EQ(r.shaft_power_w, t.shaft_power_w);
  EXPECT_EQ(r.bus_power_w, t.bus_power_w);

  msg::PowertrainState into;
  to_msg(t, 7, into);
  EXPECT_EQ(into, to_msg(t, 7));
  const double* storage = into.bus_power_w().data();
  t.bus_power_w[0] = 1.0;
  t.pack_limited = false;
  to_msg(t, 7, into);
  EXPECT_EQ(into.bus_power_w().data(), storage) << "the same rotor count reuses the sequence";
  EXPECT_EQ(into.bus_power_w()[0], 1.0);
  EXPECT_FALSE(into.pack_limited());
}

class CommandTest : public ::testing::Test {
 protected:
  const ActuatorLayout aircraft = load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml");
  AircraftControls controls() const {
    AircraftControls c = aircraft.make_controls();
    for (std::size_t i = 0; i < c.rotor_speed_radps.size(); ++i) {
      c.rotor_speed_radps[i] = 100.0 + static_cast<double>(i);
      c.rotor_collective_rad[i] = 0.1 + 0.01 * static_cast<double>(i);
      c.tilt_cmd_rad[i] = 0.3;
    }
    c.deflection_rad[1] = -0.05;
    return c;
  }
};

TEST_F(CommandTest, ControlsRoundTripThroughTheWire) {
  const AircraftControls c = controls();
  const msg::ActuatorCommand m =
      through_cdr<msg::ActuatorCommandPubSubType>(to_msg(c, 1, 77, 1540000000, true, "stub"));
  EXPECT_EQ(m.answers_frame(), 77u);
  EXPECT_EQ(m.controller(), "stub");
  AircraftControls out = aircraft.make_controls();
  std::string error;
  ASSERT_TRUE(from_msg(m, aircraft, out, &error)) << error;
  EXPECT_EQ(out.rotor_speed_radps, c.rotor_speed_radps);
  EXPECT_EQ(out.rotor_collective_rad, c.rotor_collective_rad);
  EXPECT_EQ(out.tilt_cmd_rad, c.tilt_cmd_rad);
  EXPECT_EQ(out.deflection_rad, c.deflection_rad);
}

TEST_F(CommandTest, DisarmedCommandStopsTheRotors) {
  AircraftControls out = aircraft.make_controls();
  ASSERT_TRUE(from_msg(to_msg(controls(), 1, 0, 0, false, "stub"), aircraft, out, nullptr));
  for (double w : out.rotor_speed_radps) EXPECT_EQ(w, 0.0);
  EXPECT_DOUBLE_EQ(out.rotor_collective_rad[2], 0.12);  // the rest as commanded
}

TEST_F(CommandTest, MalformedCommandsAreRejectedWithTheFieldNamed) {
  const AircraftControls good = controls();
  AircraftControls out = aircraft.make_controls();
  const AircraftControls before = out;
  std::string error;
  msg::ActuatorCommand m = to_msg(good, 1, 0, 0, true, "x");
  m.rotor_collective_rad().pop_back();
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error, "ActuatorCommand.rotor_collective_rad: 5 entries, the aircraft 'paper_evtol' has 6");
  m = to_msg(good, 1, 0, 0, true, "x");
  m.surface_deflection_rad()[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error, "ActuatorCommand.surface_deflection_rad[3] is not finite");
  m = to_msg(good, 1, 0, 0, true, "x");
  m.rotor_speed_radps()[4] = -1.0;
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error,
            "ActuatorCommand.rotor_speed_radps[4] = -1 outside 0..157, the aircraft file's "
            "command_limits.rotor_speed_radps");
  EXPECT_EQ(out.rotor_speed_radps, before.rotor_speed_radps);  // nothing applied
}

// Finite commands beyond what the aircraft file allows (the echo controller at 600 rad/s once
// crashed the sim inside the tip-loss factor; collective 1e6 deg was applied as a wrapped
// angle): refused whole, naming the field, its value and the limit with its key.
TEST_F(CommandTest, CommandsOutsideTheAircraftsLimitsAreRefusedNamingTheLimit) {
  const AircraftControls good = controls();
  AircraftControls out = aircraft.make_controls();
  const AircraftControls before = out;
  std::string error;
  msg::ActuatorCommand m = to_msg(good, 1, 0, 0, true, "x");
  m.rotor_speed_radps()[0] = 600.0;
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error,
            "ActuatorCommand.rotor_speed_radps[0] = 600 outside 0..157, the aircraft file's "
            "command_limits.rotor_speed_radps");
  m = to_msg(good, 1, 0, 0, true, "x");
  m.rotor_collective_rad()[5] = deg_to_rad(1e6);
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error,
            "ActuatorCommand.rotor_collective_rad[5] = 17453.3 (1e+06 deg) outside -10..50 deg, the aircraft "
            "file's command_limits.collective_deg");
  m = to_msg(good, 1, 0, 0, true, "x");
  m.tilt_rad()[2] = deg_to_rad(96.0);
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_EQ(error, "ActuatorCommand.tilt_rad[2] = 1.67552 (96 deg) outside -10..95 deg, the aircraft file's the "
                   "rotor's tilt.range_deg");
  m = to_msg(good, 1, 0, 0, true, "x");
  m.surface_deflection_rad()[1] = -1e6;
  EXPECT_FALSE(from_msg(m, aircraft, out, &error));
  EXPECT_NE(error.find("ActuatorCommand.surface_deflection_rad[1] = -1e+06"), std::string::npos) << error;
  EXPECT_EQ(out.rotor_speed_radps, before.rotor_speed_radps);  // nothing applied
  // The ends themselves are commands the aircraft takes, also as the degrees a wire carries.
  m = to_msg(good, 1, 0, 0, true, "x");
  m.rotor_speed_radps()[0] = 157.0;
  m.rotor_collective_rad()[0] = deg_to_rad(50.0);
  m.tilt_rad()[0] = deg_to_rad(-10.0);
  m.surface_deflection_rad()[0] = deg_to_rad(25.0);
  EXPECT_TRUE(from_msg(m, aircraft, out, &error)) << error;
}

// The registered names are the IDL's scoped names, what any conforming IDL compiler (Cyclone's
// idlc, RTI's rtiddsgen) registers, so a peer built from idl/ as published pairs with us.
TEST(DdsContract, TypeNamesAreTheIdlScopedNames) {
  EXPECT_STREQ(msg::SensorSamplePubSubType().getName(), "evtol_msgs::msg::SensorSample");
  EXPECT_STREQ(msg::ActuatorCommandPubSubType().getName(), "evtol_msgs::msg::ActuatorCommand");
  EXPECT_STREQ(msg::SimStatusPubSubType().getName(), "evtol_msgs::msg::SimStatus");
  EXPECT_STREQ(msg::PowertrainStatePubSubType().getName(), "evtol_msgs::msg::PowertrainState");
  EXPECT_EQ(std::string(dds::kPowertrainTopic), "rt/evtol/powertrain");
  EXPECT_TRUE(msg::PowertrainStatePubSubType().m_isGetKeyDefined) << "vehicle_id is the key";
  EXPECT_EQ(std::string(dds::kSensorsTopic), "rt/evtol/sensors");
  EXPECT_TRUE(msg::SensorSamplePubSubType().m_isGetKeyDefined) << "vehicle_id is the key";
}

TEST(DdsProfiles, DefaultProfileIsLoopbackAndSharedMemoryOnlyWithoutMulticast) {
  using namespace eprosima::fastdds::dds;
  using namespace eprosima::fastdds::rtps;
  auto* f = DomainParticipantFactory::get_instance();
  ASSERT_EQ(f->load_XML_profiles_file(dds::default_profiles_file()), ReturnCode_t::RETCODE_OK);
  DomainParticipantQos q;
  ASSERT_EQ(f->get_participant_qos_from_profile(dds::kParticipantProfile, q), ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(q.transport().use_builtin_transports);
  ASSERT_EQ(q.transport().user_transports.size(), 2u);
  int udp = 0, shm = 0;
  for (const auto& t : q.transport().user_transports) {
    if (auto u = std::dynamic_pointer_cast<UDPv4TransportDescriptor>(t)) {
      ++udp;
      EXPECT_EQ(u->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
    } else if (std::dynamic_pointer_cast<SharedMemTransportDescriptor>(t)) {
      ++shm;
    }
  }
  EXPECT_EQ(udp, 1);
  EXPECT_EQ(shm, 1);
  const auto& b = q.wire_protocol().builtin;
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(q.wire_protocol().default_multicast_locator_list.empty());
  ASSERT_FALSE(b.initialPeersList.empty());
  for (const auto& loc : b.initialPeersList) {
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(loc), "127.0.0.1");
  }
  EXPECT_EQ(b.discovery_config.leaseDuration.seconds, 2);
}

TEST(DdsProfiles, BenchLanProfileDefinesTheSameProfilesOffLoopbackWithoutMulticast) {
  // Not loaded into this process's factory beside the default (the profile names are
  // the same); read as text: every profile the processes ask for is there.
  const std::string text = [] {
    std::ifstream f(std::string(EVTOL_SOURCE_DIR) + "/config/dds/evtol_bench_lan.xml");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }();
  for (const char* p : {dds::kParticipantProfile, dds::kSensorsWriter, dds::kSensorsReader, dds::kActuatorsWriter,
                        dds::kActuatorsReader, dds::kStateWriter, dds::kStateReader, dds::kPowertrainWriter,
                        dds::kPowertrainReader, dds::kControlWriter, dds::kControlReader, dds::kStatusWriter,
                        dds::kStatusReader}) {
    EXPECT_NE(text.find(std::string("profile_name=\"") + p + "\""), std::string::npos) << p;
  }
  EXPECT_EQ(text.find("<multicast"), std::string::npos);
  EXPECT_EQ(text.find("127.0.0.1"), std::string::npos) << "a LAN profile, not loopback";
}

}  // namespace
}  // namespace evtol
