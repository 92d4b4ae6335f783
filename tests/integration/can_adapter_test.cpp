// can_adapter as a process between evtol_sim (lockstep, loopback DDS) and an independent
// CAN peer: python-can's slcan interface on the pseudo-terminal the adapter offers (the
// adapter plays the dongle) with canmatrix reading config/can/paper_evtol.dbc
// (tests/peers/can_fc_peer.py). canmatrix decodes every frame we send to the values the
// sim's sensors hold; the command frames it encodes are what the sim applies.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/math/units.h"
#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/test_domain.h"
#include "support/state_log_csv.h"

namespace evtol {
namespace {

TEST(CanAdapter, PythonCanAndCanmatrixDecodeOurFramesAndTheirCommandsReachTheSim) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_canpeer_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test::test_domain());
  const std::string tty = dir + "/ttyCAN", dbc = test::source_path("config/can/paper_evtol.dbc");
  constexpr int kSamples = 150;  // 3 s of sim time
  test::Process adapter({EVTOL_CAN_ADAPTER_EXE, "--link", "pty:" + tty, "--dbc", dbc, "--aircraft",
                         test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain},
                        dir + "/adapter.log");
  test::Process peer({"/usr/bin/python3", test::source_path("tests/peers/can_fc_peer.py"), tty, dbc,
                      std::to_string(kSamples), dir + "/peer.json"},
                     dir + "/peer.log");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--state-log", dir + "/state.csv", "--frames",
                     std::to_string(kSamples)},
                    dir + "/sim.log");
  ASSERT_EQ(peer.wait(150.0), 0) << peer.log() << adapter.log();
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  adapter.signal(SIGTERM);
  EXPECT_EQ(adapter.wait(10.0), 0) << adapter.log();
  const std::string json = test::read_text_file(dir + "/peer.json");
  EXPECT_NE(json.find("\"unknown\": []"), std::string::npos) << json.substr(0, 600);
  EXPECT_NE(json.find("\"wrong_length\": 0"), std::string::npos) << json.substr(0, 600);
  EXPECT_GE(test::peer_number(json, "SimSync"), kSamples);
  EXPECT_GE(test::peer_number(json, "ImuAccel"), kSamples);
  EXPECT_GE(test::peer_number(json, "GnssPosition"), kSamples / 5 - 1) << "the DBC's 100 ms cycle";
  EXPECT_LE(test::peer_number(json, "GnssPosition"), kSamples / 5 + 2);
  // On the ground at the origin (48.1 N, 11.6 E, 520 m, ISA 952.3 hPa, 284.8 K).
  EXPECT_NEAR(test::peer_number(json, "specific_force_z_mps2"), -9.81, 0.3);
  EXPECT_NEAR(test::peer_number(json, "static_pressure_pa"), 95232.0, 150.0);
  EXPECT_NEAR(test::peer_number(json, "static_temperature_k"), 284.77, 1.5);
  EXPECT_NEAR(test::peer_number(json, "pressure_altitude_m"), 520.0, 15.0);
  EXPECT_NEAR(test::peer_number(json, "latitude_deg"), 48.1, 2e-4);
  EXPECT_NEAR(test::peer_number(json, "longitude_deg"), 11.6, 2e-4);
  EXPECT_EQ(test::peer_number(json, "fix_type"), 3.0);
  // Sync times: sim time, 20 ms apart.
  const std::vector<long> t = test::peer_list(json, "sync_times_us");
  ASSERT_GE(t.size(), static_cast<std::size_t>(kSamples));
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] != t[i - 1]) {
      EXPECT_EQ(t[i] - t[i - 1], 20000) << i;
    }
  }
  // What the sim applied: the peer's commands, at the DBC's resolution (frame 0 ran before
  // the first answer).
  const test::StateLogCsv s = test::read_state_log_csv(dir + "/state.csv");
  std::size_t rows = 0;
  for (std::size_t k = 1; k < s.rows.size(); ++k, ++rows) {
    const std::vector<double>& r = s.rows[k];
    for (int i = 0; i < 6; ++i) {
      const std::string n = std::to_string(i);
      ASSERT_NEAR(r[s.col("coll" + n + "_cmd_rad")], deg_to_rad(2.0 + i), deg_to_rad(0.001)) << "frame " << k;
      ASSERT_NEAR(r[s.col("tilt" + n + "_cmd_rad")], deg_to_rad(2.0 * i), deg_to_rad(0.0025));
      ASSERT_EQ(r[s.col("speed" + n + "_cmd_radps")], 100.0);
    }
    for (int j = 0; j < 4; ++j) {
      ASSERT_NEAR(r[s.col("defl" + std::to_string(j) + "_cmd_rad")], deg_to_rad(j + 1.0), deg_to_rad(0.0005));
    }
  }
  EXPECT_GE(rows, static_cast<std::size_t>(kSamples - 2));
  const std::string log = adapter.log();
  EXPECT_NE(log.find("stale 0, incomplete 0, unknown ids 0, wrong lengths 0, saturated 0, bad lines 0, BEL errors 0"), std::string::npos)
      << log;
  std::filesystem::remove_all(dir);
}

// A DBC with an error is refused at start, naming the file and line; nothing is opened.
TEST(CanAdapter, ADbcWithAnErrorIsRefusedAtStartWithFileAndLine) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_baddbc_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string text = test::read_text_file(test::source_path("config/can/paper_evtol.dbc"));
  const std::string from = " SG_ specific_force_y_mps2 : 16|16@1-";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), " SG_ specific_force_y_mps2 : 40|16@1-");  // past the 6 bytes
  std::ofstream(dir + "/bad.dbc") << text;
  test::Process adapter({EVTOL_CAN_ADAPTER_EXE, "--link", "pty:" + dir + "/tty", "--dbc", dir + "/bad.dbc", "--aircraft",
                         test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", std::to_string(test::test_domain())},
                        dir + "/adapter.log");
  EXPECT_EQ(adapter.wait(30.0), 2);
  const std::string log = adapter.log();
  EXPECT_NE(log.find("bad.dbc:18: signal specific_force_y_mps2 reaches bit 48, outside the 6 bytes of ImuAccel"),
            std::string::npos)
      << log;
  EXPECT_FALSE(std::filesystem::exists(dir + "/tty"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evtol
