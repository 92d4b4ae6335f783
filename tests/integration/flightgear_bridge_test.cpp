// flightgear_bridge as a pluggable client of a running sim: the datagrams it sends are
// FGNetFDM version 24 as FlightGear 2020.3 reads them (408 bytes, network byte order),
// unpacked by Python's struct from the header's field list (tests/peers/fgnetfdm_listen.py),
// with the aircraft where the sim has it: at rest on the gear at the scenario's origin, or,
// with --origin, at that point. Its command line: --help, --version, and a bad --origin
// refused with exit 2. (What each field means to FlightGear: tests/unit/net_fdm_test.cpp.)

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/flightgear/net_fdm.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

std::string test_dir(const std::string& name) {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("evtol_fg_" + name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FlightGearBridge, PacketsAreFgNetFdmV24WithTheAircraftWhereTheSimHasIt) {
  const std::string dir = test_dir("flight");
  const std::string domain = std::to_string(test::test_domain());
  const std::string port = std::to_string(test::test_port(0)), port_ksfo = std::to_string(test::test_port(1));
  const std::string listen = test::source_path("tests/peers/fgnetfdm_listen.py");
  test::Process listener({"/usr/bin/python3", listen, port, "40", dir + "/fg.json"}, dir + "/listener.log");
  test::Process listener_ksfo({"/usr/bin/python3", listen, port_ksfo, "40", dir + "/fg_ksfo.json"},
                              dir + "/listener_ksfo.log");
  test::Process bridge({EVTOL_FG_BRIDGE_EXE, "--port", port, "--every", "2", "--domain", domain}, dir + "/bridge.log");
  // The same flight drawn at KSFO's reference point (13 ft), where Debian's scenery is.
  test::Process bridge_ksfo({EVTOL_FG_BRIDGE_EXE, "--port", port_ksfo, "--every", "2", "--domain", domain, "--origin",
                             "37.6189,-122.3750,4"},
                            dir + "/bridge_ksfo.log");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--frames", "3000"},
                    dir + "/sim.log");
  test::Process controller({EVTOL_ECHO_EXE, "--aircraft", test::source_path("config/aircraft/paper_evtol.yaml"),
                            "--domain", domain},
                           dir + "/controller.log");
  ASSERT_EQ(listener.wait(90.0), 0) << listener.log() << bridge.log();
  ASSERT_EQ(listener_ksfo.wait(30.0), 0) << listener_ksfo.log() << bridge_ksfo.log();
  sim.signal(SIGTERM);
  controller.signal(SIGTERM);
  bridge.signal(SIGTERM);
  bridge_ksfo.signal(SIGTERM);
  EXPECT_EQ(bridge.wait(10.0), 0) << bridge.log();
  EXPECT_EQ(bridge_ksfo.wait(10.0), 0) << bridge_ksfo.log();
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
  EXPECT_NEAR(test::peer_number(json, "v_body_u"), 0.0, 0.5) << "at rest, ft/s";

  const std::string ksfo = test::read_text_file(dir + "/fg_ksfo.json");
  EXPECT_EQ(test::peer_number(ksfo, "count"), 40.0);
  EXPECT_NE(ksfo.find("\"all_408\": true"), std::string::npos) << ksfo.substr(0, 200);
  EXPECT_NEAR(test::peer_number(ksfo, "latitude"), deg_to_rad(37.6189), 1e-6);
  EXPECT_NEAR(test::peer_number(ksfo, "longitude"), deg_to_rad(-122.375), 1e-6);
  // The same height above the origin as the scenario's flight: 4 m instead of 520 m MSL.
  EXPECT_NEAR(test::peer_number(ksfo, "altitude") - 4.0, test::peer_number(json, "altitude") - 520.0, 0.05);
  EXPECT_NEAR(test::peer_number(ksfo, "agl"), test::peer_number(json, "agl"), 0.05);
  EXPECT_NEAR(test::peer_number(ksfo, "phi"), test::peer_number(json, "phi"), 0.01);
  EXPECT_EQ(test::peer_number(ksfo, "wow0"), 1.0);
  EXPECT_NE(bridge_ksfo.log().find("drawn at --origin 37.6189,-122.375,4"), std::string::npos) << bridge_ksfo.log();
  std::filesystem::remove_all(dir);
}

// Runs the bridge with `args` and no DDS; its stdout alone in `out`, stdout and stderr in
// `all`; the exit status.
int run_bridge(const std::vector<std::string>& args, const std::string& dir, std::string& out, std::string& all) {
  std::vector<std::string> argv = {"/bin/sh", "-c", "err=$1; shift; exec \"$0\" \"$@\" 2>\"$err\"",
                                   EVTOL_FG_BRIDGE_EXE, dir + "/stderr.log"};
  argv.insert(argv.end(), args.begin(), args.end());
  test::Process p(argv, dir + "/stdout.log");
  const int rc = p.wait(20.0);
  out = test::read_text_file(dir + "/stdout.log");
  all = out + test::read_text_file(dir + "/stderr.log");
  return rc;
}

TEST(FlightGearBridge, AnswersHelpAndVersionOnStdout) {
  const std::string dir = test_dir("cli");
  std::string out, all;
  EXPECT_EQ(run_bridge({"--help"}, dir, out, all), 0) << all;
  EXPECT_EQ(out.rfind("usage: flightgear_bridge", 0), 0u) << out;
  EXPECT_NE(out.find("[--origin LAT_DEG,LON_DEG,ALT_M]"), std::string::npos) << out;
  EXPECT_EQ(out, all) << "nothing on stderr";
  EXPECT_EQ(run_bridge({"--port", "5502", "--version"}, dir, out, all), 0) << all;
  EXPECT_EQ(out.rfind("flightgear_bridge ", 0), 0u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  std::filesystem::remove_all(dir);
}

TEST(FlightGearBridge, RefusesABadOriginWithExit2AndTheUsage) {
  const std::string dir = test_dir("origin");
  const std::pair<const char*, const char*> cases[] = {
      {"48.1,11.6", "flightgear_bridge: --origin: expected LAT_DEG,LON_DEG,ALT_M"},
      {"48.1,11.6,520m", "flightgear_bridge: --origin: expected LAT_DEG,LON_DEG,ALT_M"},
      {"95,11.6,520", "flightgear_bridge: --origin: latitude 95 is outside -89..89 deg"},
      {"48.1,200,520", "flightgear_bridge: --origin: longitude 200 is outside -180..180 deg"},
  };
  for (const auto& [value, error] : cases) {
    std::string out, all;
    EXPECT_EQ(run_bridge({"--origin", value, "--wall-s", "1"}, dir, out, all), 2) << value << ": " << all;
    EXPECT_TRUE(out.empty()) << value << ": errors go to stderr: " << out;
    EXPECT_NE(all.find(error), std::string::npos) << value << ": " << all;
    EXPECT_NE(all.find("usage: flightgear_bridge"), std::string::npos) << value << ": " << all;
  }
  std::string out, all;
  EXPECT_EQ(run_bridge({"--origin"}, dir, out, all), 2) << all;
  EXPECT_NE(all.find("flightgear_bridge: --origin needs a value"), std::string::npos) << all;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evtol
