// flightgear_bridge as a pluggable client of a running sim: the datagrams it sends are
// FGNetFDM version 24 as FlightGear reads them (408 bytes, network byte order), unpacked
// by Python's struct from the header's field list (tests/peers/fgnetfdm_listen.py), with
// the aircraft where the sim has it: at rest on the gear at the scenario's origin.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io_adapters/flightgear/net_fdm.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

TEST(FlightGearBridge, PacketsAreFgNetFdmV24WithTheAircraftWhereTheSimHasIt) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_fg_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test::test_domain());
  const std::string port = std::to_string(test::test_port(0));
  test::Process listener({"/usr/bin/python3", test::source_path("tests/peers/fgnetfdm_listen.py"), port, "40",
                          dir + "/fg.json"},
                         dir + "/listener.log");
  test::Process bridge({EVTOL_FG_BRIDGE_EXE, "--port", port, "--every", "2", "--domain", domain}, dir + "/bridge.log");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--frames", "3000"},
                    dir + "/sim.log");
  test::Process controller({EVTOL_ECHO_EXE, "--aircraft", test::source_path("config/aircraft/paper_evtol.yaml"),
                            "--domain", domain},
                           dir + "/controller.log");
  ASSERT_EQ(listener.wait(90.0), 0) << listener.log() << bridge.log();
  sim.signal(SIGTERM);
  controller.signal(SIGTERM);
  bridge.signal(SIGTERM);
  EXPECT_EQ(bridge.wait(10.0), 0) << bridge.log();
  sim.wait(30.0);
  controller.wait(10.0);
  const std::string json = test::read_text_file(dir + "/fg.json");
  EXPECT_EQ(test::peer_number(json, "format_size"), 408.0);
  EXPECT_EQ(test::peer_number(json, "count"), 40.0);
  EXPECT_NE(json.find("\"all_408\": true"), std::string::npos) << json.substr(0, 200);
  EXPECT_EQ(test::peer_number(json, "version"), 24.0);
  EXPECT_NEAR(test::peer_number(json, "latitude"), deg_to_rad(48.1), 1e-6);
  EXPECT_NEAR(test::peer_number(json, "longitude"), deg_to_rad(11.6), 1e-6);
  EXPECT_NEAR(test::peer_number(json, "altitude"), 520.0, 3.0);
  EXPECT_NEAR(test::peer_number(json, "phi"), 0.0, 0.02);
  EXPECT_NEAR(test::peer_number(json, "theta"), 0.0, 0.05);
  EXPECT_EQ(test::peer_number(json, "num_engines"), 4.0);
  EXPECT_EQ(test::peer_number(json, "wow0"), 1.0) << "at rest on the gear";
  EXPECT_NEAR(test::peer_number(json, "A_Z_pilot"), -9.81 / 0.3048, 1.0) << "gravity's reaction, ft/s^2";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evtol
