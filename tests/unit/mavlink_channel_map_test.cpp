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

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/math/units.h"
#include "support/config_error.h"

namespace evtol::mavlink {
namespace {

const std::string kMap = std::string(EVTOL_SOURCE_DIR) + "/config/mavlink/paper_evtol_channels.yaml";

const Aircraft& paper() {
  static const Aircraft a(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml"));
  return a;
}

TEST(MavlinkChannelMap, MapsEveryControlWithScaleOffsetAndLimits) {
  const ChannelMap map = load_channel_map(kMap);
  Message m(hil_actuator_controls());
  m.set("controls", -0.25, 0);  // collective 0: 15 - 5 = 10 deg
  m.set("controls", 1.0, 5);    // collective 5: 35 deg
  m.set("controls", 0.0, 6);    // rotor speed 100 rad/s
  m.set("controls", 1.0, 7);    // tilt 90 deg
  m.set("controls", -0.5, 10);  // ruddervator right -7.5 deg
  m.set("controls", 3.0, 11);   // beyond 1: clamped to 15 deg
  m.set("mode", 128 + 1);       // armed
  const MappedCommand c = map_actuator_controls(map, m, paper());
  EXPECT_TRUE(c.armed);
  EXPECT_NEAR(c.controls.rotor_collective_rad[0], deg_to_rad(10.0), 1e-6);
  EXPECT_NEAR(c.controls.rotor_collective_rad[1], deg_to_rad(15.0), 1e-6);  // control 1 is 0
  EXPECT_NEAR(c.controls.rotor_collective_rad[5], deg_to_rad(35.0), 1e-6);
  for (double w : c.controls.rotor_speed_radps) EXPECT_DOUBLE_EQ(w, 100.0);
  for (double t : c.controls.tilt_cmd_rad) EXPECT_NEAR(t, deg_to_rad(90.0), 1e-9);
  EXPECT_NEAR(c.controls.deflection_rad[2], deg_to_rad(-7.5), 1e-6);
  EXPECT_NEAR(c.controls.deflection_rad[3], deg_to_rad(15.0), 1e-9);
  m.set("mode", 1);  // disarmed: the rotors stop
  for (double w : map_actuator_controls(map, m, paper()).controls.rotor_speed_radps) EXPECT_EQ(w, 0.0);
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
  // A map for another aircraft is refused when used.
  ChannelMap other = load_channel_map(kMap);
  other.rotors = 4;
  EXPECT_THROW(map_actuator_controls(other, Message(hil_actuator_controls()), paper()), std::invalid_argument);
}

}  // namespace
}  // namespace evtol::mavlink
