// mavlink_serial_adapter as a process between evtol_sim (lockstep, loopback DDS) and a
// flight controller on the wire, judged by what crossed it:
//   - an independent MAVLink implementation (node-mavlink, tests/peers/mavlink_fc_peer.js)
//     decodes every frame we send, with the values the sim's sensors hold, and its
//     HIL_ACTUATOR_CONTROLS become exactly the commands the sim applies;
//   - a board on a pseudo-terminal that sends garbage, goes away and comes back: the
//     adapter counts the garbage, reconnects by itself, and the sim applies its
//     no-command policy meanwhile.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/link/pty_link.h"
#include "io_adapters/mavlink/channel_map.h"
#include "io_adapters/mavlink/frame.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/test_domain.h"
#include "support/state_log_csv.h"
#include "support/uart_model.h"

namespace evtol {
namespace {

using test::test_domain;

TEST(MavlinkAdapter, AnIndependentPeerDecodesEverythingWeSendAndItsCommandsReachTheSim) {
  ASSERT_FALSE(std::string(EVTOL_NODE_EXE).empty()) << "node was not found when the build was configured";
  const std::string peers = test::source_path("tests/peers");
  ASSERT_TRUE(std::filesystem::exists(peers + "/node_modules/node-mavlink"))
      << "node-mavlink is not installed in tests/peers (deploy/bootstrap.sh runs npm ci there)";
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_peer_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test_domain());
  const std::string port = std::to_string(test::test_port(0));
  constexpr int kSamples = 250;  // 5 s of sim time
  test::Process adapter({EVTOL_ADAPTER_EXE, "--link", "tcp-listen:127.0.0.1:" + port, "--channel-map",
                         test::source_path("config/mavlink/paper_evtol_channels.yaml"), "--aircraft",
                         test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain},
                        dir + "/adapter.log");
  test::Process peer({EVTOL_NODE_EXE, peers + "/mavlink_fc_peer.js", port, std::to_string(kSamples), dir + "/peer.json"},
                     dir + "/peer.log");
  // The sim starts once the peer is connected: a sim that started earlier would find the
  // adapter (its controller on DDS) with nobody on the wire, and its first samples would be lost.
  for (int i = 0; i < 300 && adapter.log().find("link up") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_NE(adapter.log().find("link up"), std::string::npos) << adapter.log() << peer.log();
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--state-log", dir + "/state.csv", "--frames",
                     std::to_string(kSamples)},
                    dir + "/sim.log");
  ASSERT_EQ(peer.wait(120.0), 0) << peer.log() << adapter.log();
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  adapter.signal(SIGTERM);
  EXPECT_EQ(adapter.wait(10.0), 0) << adapter.log();
  const std::string json = test::read_text_file(dir + "/peer.json");

  // Every frame decoded by the other implementation: no CRC (or CRC_EXTRA) errors, no
  // unknown ids, no sequence gaps.
  EXPECT_NE(json.find("\"crc_errors\": 0"), std::string::npos) << json.substr(0, 400);
  EXPECT_NE(json.find("\"unknown\": []"), std::string::npos) << json.substr(0, 400);
  EXPECT_NE(json.find("\"seq_gaps\": 0"), std::string::npos) << json.substr(0, 400);
  EXPECT_GE(test::peer_number(json, "HIL_SENSOR", "counts"), kSamples);
  EXPECT_GE(test::peer_number(json, "HIL_GPS", "counts"), kSamples / 5 - 1);  // 10 Hz
  EXPECT_GE(test::peer_number(json, "HIL_STATE_QUATERNION", "counts"), kSamples - 1);
  EXPECT_GE(test::peer_number(json, "SYSTEM_TIME", "counts"), 4);
  EXPECT_GE(test::peer_number(json, "HEARTBEAT", "counts"), 4);
  // The values: on the ground at the origin (48.1 N, 11.6 E, 520 m MSL, ISA): gravity's
  // reaction on the z axis, 952.3 hPa and 11.6 degC at 520 m, the fix at the origin.
  EXPECT_NEAR(test::peer_number(json, "zacc", "last"), -9.81, 0.3);
  EXPECT_NEAR(test::peer_number(json, "absPressure", "last"), 952.3, 1.5);
  EXPECT_NEAR(test::peer_number(json, "temperature", "last"), 11.6, 1.5);
  EXPECT_NEAR(test::peer_number(json, "pressureAlt", "last"), 520.0, 15.0);
  EXPECT_EQ(static_cast<int>(test::peer_number(json, "fieldsUpdated", "first")) & 0x1FFF, 0x1FFF)
      << "the first sample has every sensor new";
  EXPECT_EQ(test::peer_number(json, "fixType", "last"), 3.0);
  EXPECT_NEAR(test::peer_number(json, "lat", "last"), 48.1e7, 2e3);
  EXPECT_NEAR(test::peer_number(json, "lon", "last"), 11.6e7, 2e3);
  EXPECT_NEAR(test::peer_number(json, "alt", "last"), 520e3, 6e3);
  EXPECT_EQ(test::peer_number(json, "type", "last"), 21.0);  // HEARTBEAT: MAV_TYPE_VTOL_TILTROTOR
  // Sample times: sim time, one frame (20 ms) apart.
  const std::vector<long> t = test::peer_list(json, "sensor_times_usec");
  ASSERT_GE(t.size(), static_cast<std::size_t>(kSamples));
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] != t[i - 1]) {
      EXPECT_EQ(t[i] - t[i - 1], 20000) << i;
    }
  }

  // The sim applied the peer's commands (rotor i collective 2 + i deg, tilt 2 i deg,
  // surface k (k + 1) deg, armed at the map's 100 rad/s) from the first answered frame on.
  const test::StateLogCsv s = test::read_state_log_csv(dir + "/state.csv");
  ASSERT_GE(s.rows.size(), static_cast<std::size_t>(kSamples - 1));
  for (std::size_t r = 1; r < s.rows.size(); ++r) {
    for (int i = 0; i < 6; ++i) {
      const std::string n = std::to_string(i);
      ASSERT_NEAR(s.rows[r][s.col("coll" + n + "_cmd_rad")], deg_to_rad(2.0 + i), 1e-6) << "frame " << r;
      ASSERT_NEAR(s.rows[r][s.col("tilt" + n + "_cmd_rad")], deg_to_rad(2.0 * i), 1e-6);
      ASSERT_EQ(s.rows[r][s.col("speed" + n + "_cmd_radps")], 100.0);
    }
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(s.rows[r][s.col("defl" + std::to_string(k) + "_cmd_rad")], deg_to_rad(k + 1.0), 1e-6);
  }
  EXPECT_NE(sim.log().find("rejected 0"), std::string::npos) << sim.log();
  std::filesystem::remove_all(dir);
}

// A board on a pseudo-terminal: answers, sends garbage, disappears, comes back.
class Board {
 public:
  explicit Board(const std::string& path)
      : link_(path), map_(mavlink::load_channel_map(test::source_path("config/mavlink/paper_evtol_channels.yaml"))),
        aircraft_(load_aircraft_file(test::source_path("config/aircraft/paper_evtol.yaml"))) {}

  // Answers `samples` HIL_SENSORs (hover collective, disarmed is not needed: armed at
  // 5 deg stays on the ground); returns the last sample time seen.
  std::uint64_t answer(int samples, double timeout_s) {
    std::uint8_t buf[4096];
    int answered = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (answered < samples && std::chrono::steady_clock::now() < until) {
      const std::size_t n = link_.read(buf, 20);
      for (const mavlink::ParsedFrame& f : parser_.push({buf, n})) {
        if (f.header.message_id != mavlink::hil_sensor().id) continue;
        last_ = f.message.get_u64("time_usec");
        AircraftControls u = aircraft_.make_controls();
        for (double& c : u.rotor_collective_rad) c = deg_to_rad(5.0);
        const auto bytes = mavlink::encode_v2(mavlink::encode_actuator_controls(map_, u, true, last_), seq_.next(), 1, 1);
        link_.write(bytes);
        ++answered;
      }
    }
    return last_;
  }
  void write(const std::vector<std::uint8_t>& b) { link_.write(b); }
  // The answer for a sample time, as bytes.
  std::vector<std::uint8_t> answer_bytes(std::uint64_t time_usec) {
    AircraftControls u = aircraft_.make_controls();
    for (double& c : u.rotor_collective_rad) c = deg_to_rad(5.0);
    return mavlink::encode_v2(mavlink::encode_actuator_controls(map_, u, true, time_usec), seq_.next(), 1, 1);
  }
  // Reads for timeout_s; the sample times seen (parsed at the right baud).
  std::vector<std::uint64_t> listen(double timeout_s) {
    std::vector<std::uint64_t> times;
    std::uint8_t buf[4096];
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < until) {
      const std::size_t n = link_.read(buf, 20);
      for (const mavlink::ParsedFrame& f : parser_.push({buf, n})) {
        if (f.header.message_id == mavlink::hil_sensor().id) times.push_back(f.message.get_u64("time_usec"));
      }
    }
    return times;
  }

 private:
  io::PtyLink link_;
  mavlink::ChannelMap map_;
  Aircraft aircraft_;
  mavlink::Parser parser_;
  mavlink::SequenceCounter seq_;
  std::uint64_t last_ = 0;
};

TEST(MavlinkAdapter, GarbageIsCountedAndAVanishedSerialDeviceIsReconnected) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_reconnect_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test_domain());
  const std::string tty = dir + "/ttyFC";
  auto board = std::make_unique<Board>(tty);
  test::Process adapter({EVTOL_ADAPTER_EXE, "--link", "serial:" + tty + ":921600", "--channel-map",
                         test::source_path("config/mavlink/paper_evtol_channels.yaml"), "--aircraft",
                         test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain, "--reconnect-ms",
                         "200"},
                        dir + "/adapter.log");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--frames", "100000"},
                    dir + "/sim.log");
  const std::uint64_t first = board->answer(100, 60.0);
  ASSERT_GT(first, 0u) << adapter.log();
  // Garbage: noise, a frame with a wrong CRC, an oversize length, an unknown id.
  std::mt19937 rng(3);
  std::vector<std::uint8_t> junk(2000);
  for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
  junk.insert(junk.end(), {0xFD, 0x05, 0, 0, 1, 1, 1, 93, 0, 0, 1, 2, 3, 4, 5, 0xAA, 0xBB});  // bad CRC
  junk.insert(junk.end(), {0xFD, 0x02, 0, 0, 2, 1, 1, 0xEE, 0xEE, 0, 1, 2, 0x11, 0x22});     // unknown id
  board->write(junk);
  const std::uint64_t before = board->answer(50, 30.0);
  EXPECT_GT(before, first) << "the adapter resynchronised after the garbage";
  board.reset();  // the device vanishes (the link path too)
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // the sim times out meanwhile
  board = std::make_unique<Board>(tty);
  const std::uint64_t after = board->answer(50, 30.0);
  EXPECT_GT(after, before + 20000) << "the sim went on under its no-command policy while the device was gone";
  board.reset();
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0);
  adapter.signal(SIGTERM);
  EXPECT_EQ(adapter.wait(10.0), 0);
  const std::string log = adapter.log();
  EXPECT_NE(log.find("link lost"), std::string::npos) << log;
  EXPECT_NE(log.find("link reconnects 1"), std::string::npos) << log;
  EXPECT_EQ(log.find("crc errors 0,"), std::string::npos) << "the garbage was counted: " << log;
  EXPECT_NE(sim.log().find("no command for frame"), std::string::npos) << sim.log();
  std::filesystem::remove_all(dir);
}

// The controller's UART at 115200 while the adapter's runs at 921600: every answer arrives
// as what a UART at the wrong rate makes of it (tests/support/uart_model.h). The adapter
// counts the garbage, publishes no command from it, stays up; the sim runs on its
// no-command policy.
TEST(MavlinkAdapter, ABaudMismatchIsCountedGarbageNeverACommand) {
  // The model first: the same rate is the identity, a mismatch is not.
  const std::vector<std::uint8_t> probe{0xFD, 0x00, 0x55, 0xAA, 0x7E, 0x81};
  EXPECT_EQ(test::uart_as_received(probe, 921600, 921600), probe);
  EXPECT_NE(test::uart_as_received(probe, 115200, 921600), probe);
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_baud_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test_domain());
  const std::string tty = dir + "/ttyFC";
  Board board(tty);
  test::Process adapter({EVTOL_ADAPTER_EXE, "--link", "serial:" + tty + ":921600", "--channel-map",
                         test::source_path("config/mavlink/paper_evtol_channels.yaml"), "--aircraft",
                         test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain},
                        dir + "/adapter.log");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--frames", "100000"},
                    dir + "/sim.log");
  const std::vector<std::uint64_t> seen = board.listen(4.0);
  ASSERT_FALSE(seen.empty()) << adapter.log();
  for (int burst = 0; burst < 20; ++burst) {  // answers to every sample seen, garbled by the baud mismatch
    std::vector<std::uint8_t> sent;
    for (std::uint64_t t : seen) {
      const std::vector<std::uint8_t> a = board.answer_bytes(t);
      sent.insert(sent.end(), a.begin(), a.end());
    }
    board.write(test::uart_as_received(sent, 115200, 921600));
    board.listen(0.05);
  }
  board.listen(1.0);
  EXPECT_EQ(adapter.wait(0.0), -1) << "the adapter is still up";
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0);
  adapter.signal(SIGTERM);
  EXPECT_EQ(adapter.wait(10.0), 0);
  const std::string log = adapter.log();
  EXPECT_NE(log.find("samples sent, 0 commands published"), std::string::npos) << log;
  EXPECT_EQ(log.find("skipped bytes 0,"), std::string::npos) << "the garbage was counted: " << log;
  // An adapter whose board has sent no command is no controller: the sim holds frame 0 and
  // never applies anything (sim_core/node/command_inbox.h).
  EXPECT_NE(sim.log().find("frames run 0,"), std::string::npos) << sim.log();
  EXPECT_EQ(sim.log().find("controller present"), std::string::npos) << sim.log();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evtol
