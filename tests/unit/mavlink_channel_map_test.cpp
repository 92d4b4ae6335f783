// HIL_ACTUATOR_CONTROLS -> aircraft controls through the shipped channel map
// (config/mavlink/paper_evtol_channels.yaml; io_adapters/mavlink/channel_map.h).

#include "io_adapters/mavlink/channel_map.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"
#include "support/config_error.h"
#include "support/paper_actuators.h"

namespace evtol::mavlink {
namespace {

const std::string kMap = std::string(EVTOL_SOURCE_DIR) + "/config/mavlink/paper_evtol_channels.yaml";

TEST(MavlinkChannelMap, MapsEveryControlWithScaleOffsetAndLimits) {
  const ChannelMap map = load_channel_map(kMap);
  Message m(hil_actuator_controls());
  m.set("controls", -0.25, 0);  // collective 0: 20 - 6.25 = 13.75 deg
  m.set("controls", 1.0, 5);    // collective 5: 45 deg
  m.set("controls", -1.0, 6);   // tilt 0: -10 deg
  m.set("controls", 1.0, 7);    // tilt 1: 95 deg
  m.set("controls", -0.5, 14);  // ruddervator right -7.5 deg
  m.set("controls", 3.0, 15);   // beyond 1: clamped to 15 deg
  m.set("mode", 128 + 1);       // armed
  const MappedCommand c = map_actuator_controls(map, m, test::paper_actuators());
  EXPECT_TRUE(c.armed);
  EXPECT_NEAR(c.controls.rotor_collective_rad[0], deg_to_rad(13.75), 1e-6);
  EXPECT_NEAR(c.controls.rotor_collective_rad[1], deg_to_rad(20.0), 1e-6);  // control 1 is 0
  EXPECT_NEAR(c.controls.rotor_collective_rad[5], deg_to_rad(45.0), 1e-6);
  for (double w : c.controls.rotor_speed_radps) EXPECT_DOUBLE_EQ(w, 100.0);  // no channel: the default
  EXPECT_NEAR(c.controls.tilt_cmd_rad[0], deg_to_rad(-10.0), 1e-6);
  EXPECT_NEAR(c.controls.tilt_cmd_rad[1], deg_to_rad(95.0), 1e-6);
  EXPECT_NEAR(c.controls.tilt_cmd_rad[2], deg_to_rad(42.5), 1e-6);
  EXPECT_NEAR(c.controls.deflection_rad[2], deg_to_rad(-7.5), 1e-6);
  EXPECT_NEAR(c.controls.deflection_rad[3], deg_to_rad(15.0), 1e-9);
  m.set("mode", 1);  // disarmed: the rotors stop
  for (double w : map_actuator_controls(map, m, test::paper_actuators()).controls.rotor_speed_radps) EXPECT_EQ(w, 0.0);
}

TEST(MavlinkChannelMap, BadMapsAreRefusedWithTheKeyNamed) {
  std::ifstream in(kMap);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    const std::string p = (std::filesystem::temp_directory_path() / ("evtol_map_" + std::to_string(getpid()) + ".yaml")).string();
    std::ofstream(p) << t;
    return test::config_error_of([&] { load_channel_map(p); });
  };
  EXPECT_NE(with("{control: 11,", "{control: 16,").find("channel_map.channels[11].control: must be 0..15"),
            std::string::npos);
  EXPECT_NE(with("index: [5]", "index: [4]").find("collective_deg 4 is driven by two channels"), std::string::npos);
  EXPECT_NE(with("{control: 1,", "{control: 0,").find("control 0 is mapped twice"), std::string::npos);
  EXPECT_NE(with("drives: tilt_deg", "drives: flaps").find("drives: must be one of"), std::string::npos);
  EXPECT_NE(with("scale: 52.5", "scale: 0").find("channel_map.channels[6].scale: must not be 0"), std::string::npos);
  // A map for another aircraft is refused when used.
  ChannelMap other = load_channel_map(kMap);
  other.rotors = 4;
  EXPECT_THROW(map_actuator_controls(other, Message(hil_actuator_controls()), test::paper_actuators()), std::invalid_argument);
}

// The controller side (the stub as a flight controller): what it encodes, the sim side
// maps back to the same controls, within the float32 resolution of the wire.
TEST(MavlinkChannelMap, EncodedControlsMapBackToTheSameActuators) {
  const ChannelMap map = load_channel_map(kMap);
  AircraftControls u = test::paper_actuators().make_controls();
  for (std::size_t i = 0; i < u.rotor_collective_rad.size(); ++i) {
    u.rotor_speed_radps[i] = 100.0;
    u.rotor_collective_rad[i] = deg_to_rad(30.0 + static_cast<double>(i));
    u.tilt_cmd_rad[i] = deg_to_rad(88.0 + 0.5 * static_cast<double>(i));
  }
  for (std::size_t k = 0; k < u.deflection_rad.size(); ++k) u.deflection_rad[k] = deg_to_rad(-3.0 + 2.0 * static_cast<double>(k));
  const Message m = encode_actuator_controls(map, u, true, 1234567);
  EXPECT_EQ(m.get_u64("time_usec"), 1234567u);
  EXPECT_EQ(m.get("mode"), 129.0);
  EXPECT_EQ(m.get_u64("flags"), 1u);
  const MappedCommand back = map_actuator_controls(map, m, test::paper_actuators());
  EXPECT_TRUE(back.armed);
  for (std::size_t i = 0; i < u.rotor_collective_rad.size(); ++i) {
    EXPECT_NEAR(back.controls.rotor_collective_rad[i], u.rotor_collective_rad[i], 1e-7);
    EXPECT_NEAR(back.controls.tilt_cmd_rad[i], u.tilt_cmd_rad[i], 1e-7);
    EXPECT_EQ(back.controls.rotor_speed_radps[i], 100.0);
  }
  for (std::size_t k = 0; k < u.deflection_rad.size(); ++k) EXPECT_NEAR(back.controls.deflection_rad[k], u.deflection_rad[k], 1e-7);
  // Beyond a channel's range: the wire carries the limit.
  u.rotor_collective_rad[0] = deg_to_rad(60.0);
  const ActuatorLayout& layout = test::paper_actuators();
  EXPECT_NEAR(map_actuator_controls(map, encode_actuator_controls(map, u, true, 0), layout).controls.rotor_collective_rad[0],
              deg_to_rad(45.0), 1e-7);
  EXPECT_EQ(encode_actuator_controls(map, u, false, 0).get("mode"), 1.0);
}

// PX4's outputs for the quad tilt-rotor (config/mavlink/quad_tiltrotor_px4_channels.yaml):
// motors 0..1 as throttle, tilt servos -1..1 onto -10..90 deg; PX4's disarmed all-zero
// controls leave the motors off and the tilts upright (a 0 read as armed would be 40 deg).
TEST(MavlinkChannelMap, Px4OutputsDriveThrottlesAndTiltsAndDisarmedZerosAreSafe) {
  const ActuatorLayout quad =
      load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/quad_tiltrotor_px4.yaml");
  ASSERT_TRUE(quad.limits.throttle_rotors);
  const ChannelMap m = load_channel_map(std::string(EVTOL_SOURCE_DIR) + "/config/mavlink/quad_tiltrotor_px4_channels.yaml");
  Message msg(hil_actuator_controls());
  MappedCommand c = map_actuator_controls(m, msg, quad);  // mode 0: disarmed, all zero
  EXPECT_FALSE(c.armed);
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(c.controls.rotor_throttle[k], 0.0);
    EXPECT_EQ(c.controls.rotor_speed_radps[k], 0.0);
    EXPECT_EQ(c.controls.tilt_cmd_rad[k], 0.0) << "upright while disarmed";
    EXPECT_NEAR(c.controls.rotor_collective_rad[k], deg_to_rad(12.0), 1e-12) << "the fixed pitch";
  }
  EXPECT_EQ(quad.command_error(c.controls), "");
  // Armed, motors at 0 (PX4's idle without MPC idle set): nothing spins.
  msg.set("mode", 129);
  c = map_actuator_controls(m, msg, quad);
  EXPECT_TRUE(c.armed);
  EXPECT_EQ(c.controls.rotor_throttle[0], 0.0);
  EXPECT_NEAR(c.controls.tilt_cmd_rad[0], deg_to_rad(40.0), 1e-9) << "armed, a 0 servo is mid-range";
  // Motor1 at 0.7 is rotor 0's throttle; Servo5 at -1 tilts rotor 0 to -10 deg, +1 to 90;
  // Servo3 (the elevator) moves both elevator halves.
  msg.set("controls", 0.7, 0);
  msg.set("controls", -0.2, 1);  // a negative motor control is 0
  msg.set("controls", -1.0, 4);
  msg.set("controls", 1.0, 5);
  msg.set("controls", 0.5, 10);
  c = map_actuator_controls(m, msg, quad);
  EXPECT_NEAR(c.controls.rotor_throttle[0], 0.7, 1e-7);
  EXPECT_EQ(c.controls.rotor_throttle[1], 0.0);
  EXPECT_NEAR(c.controls.tilt_cmd_rad[0], deg_to_rad(-10.0), 1e-9);
  EXPECT_NEAR(c.controls.tilt_cmd_rad[1], deg_to_rad(90.0), 1e-9);
  EXPECT_NEAR(c.controls.deflection_rad[2], deg_to_rad(10.0), 1e-7);
  EXPECT_NEAR(c.controls.deflection_rad[3], deg_to_rad(10.0), 1e-7);
  EXPECT_EQ(quad.command_error(c.controls), "");
  // A map of the other kind is refused: the paper map drives speeds (a throttle aircraft's
  // map cannot), the PX4 map throttles (the paper aircraft takes speed).
  ChannelMap speeds = m;
  speeds.channels[0].drives = Actuator::kRotorSpeed;
  EXPECT_THROW(check_channel_map(speeds, quad), std::invalid_argument);
  ChannelMap six = load_channel_map(kMap);
  six.channels[0].drives = Actuator::kThrottle;
  EXPECT_THROW(check_channel_map(six, test::paper_actuators()), std::invalid_argument);
}

TEST(MavlinkChannelMap, ADisarmedValueOutsideTheChannelsRangeOrOnARotorIsRefused) {
  const std::string file = std::string(EVTOL_SOURCE_DIR) + "/config/mavlink/quad_tiltrotor_px4_channels.yaml";
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = ss.str();
    t.replace(t.find(from), from.size(), to);
    const std::string p = (std::filesystem::temp_directory_path() / ("evtol_px4map_" + std::to_string(getpid()) + ".yaml")).string();
    std::ofstream(p) << t;
    return test::config_error_of([&] { load_channel_map(p); });
  };
  EXPECT_NE(with("max: 90.0, disarmed: 0.0}", "max: 90.0, disarmed: 95.0}").find("disarmed: must lie within min..max"),
            std::string::npos);
  EXPECT_NE(with("min: 0.0, max: 1.0}", "min: 0.0, max: 1.0, disarmed: 0.0}").find("no disarmed value to give"),
            std::string::npos);
  EXPECT_NE(with("min: 0.0, max: 1.0}", "min: 0.0, max: 1.5}").find("a throttle is 0..1"), std::string::npos);
}

}  // namespace
}  // namespace evtol::mavlink
