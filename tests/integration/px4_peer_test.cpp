// PX4's simulator conventions end to end (issue 22; docs/px4.md): evtol_sim with the
// PX4-flyable quad tilt-rotor (4 ms lockstep frames, IMU at 250 Hz) <-> mavlink_serial_adapter
// <-> tests/peers/px4_sim_peer.js, a peer that behaves on the wire as PX4's
// SimulatorMavlink does (node-mavlink's codec, PX4's boot sequence, heartbeat,
// SET_MESSAGE_INTERVAL, output ranges, disarmed zeros, lockstep stamps; or a HITL board's
// own clock) and flies a 20 m hop with a multicopter cascade of its own. What crossed the
// wire is what the peer decoded (its JSON) and what the sim flew (its state log).

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/state_log_csv.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

struct Px4Flight {
  std::string json, adapter_log, sim_log, peer_log;
  test::StateLogCsv state;
};

Px4Flight fly_px4(const std::string& tag, bool hitl) {
  Px4Flight f;
  EXPECT_FALSE(std::string(EVTOL_NODE_EXE).empty()) << "node was not found when the build was configured";
  const std::string peers = test::source_path("tests/peers");
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_px4_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test::test_domain());
  const std::string port = std::to_string(test::test_port(0));
  std::vector<std::string> adapter_args{EVTOL_ADAPTER_EXE,
                                        "--link",
                                        "tcp-listen:127.0.0.1:" + port,
                                        "--channel-map",
                                        test::source_path("config/mavlink/quad_tiltrotor_px4_channels.yaml"),
                                        "--aircraft",
                                        test::source_path("config/aircraft/quad_tiltrotor_px4.yaml"),
                                        "--domain",
                                        domain};
  // HITL, as docs/px4.md says: PX4's conventions named, no truth competing with the board's
  // own estimator. SITL: the default (auto: the heartbeat says PX4).
  if (hitl) adapter_args.insert(adapter_args.end(), {"--profile", "px4", "--state-every", "0"});
  test::Process adapter(adapter_args, dir + "/adapter.log");
  std::vector<std::string> peer_args{EVTOL_NODE_EXE, peers + "/px4_sim_peer.js", port, dir + "/peer.json",
                                     "--max-wall", "240"};
  if (hitl) peer_args.push_back("--hitl");
  test::Process peer(peer_args, dir + "/peer.log");
  // The sim free-runs in real time until the autopilot answers (the scenario's no_controller:
  // free_run), as Gazebo does; the peer is connected first so the test does not wait on it.
  for (int i = 0; i < 300 && adapter.log().find("link up") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_NE(adapter.log().find("link up"), std::string::npos) << adapter.log() << peer.log();
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/quad_px4_ground.yaml"), "--domain",
                     domain, "--state-log", dir + "/state.csv", "--frames", "15000"},
                    dir + "/sim.log");
  EXPECT_EQ(peer.wait(250.0), 0) << peer.log() << adapter.log();
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  adapter.signal(SIGTERM);
  EXPECT_EQ(adapter.wait(10.0), 0) << adapter.log();
  f.json = test::read_text_file(dir + "/peer.json");
  f.adapter_log = adapter.log();
  f.sim_log = sim.log();
  f.peer_log = peer.log();
  f.state = test::read_state_log_csv(dir + "/state.csv");
  return f;
}

// The hop in the sim's own state log: up to the peer's 20 m, back on the gear, and nothing
// moved while PX4 was disarmed (its all-zero controls: motors off, tilts upright).
void check_hop(const Px4Flight& f) {
  const test::StateLogCsv& s = f.state;
  ASSERT_GT(s.rows.size(), 2000u) << f.sim_log;
  const std::size_t t = s.col("time_s"), d = s.col("d_m"), wow = s.col("wow");
  EXPECT_NEAR(s.rows[1][t] - s.rows[0][t], 0.004, 1e-9) << "a 4 ms frame per HIL_SENSOR";
  const double d0 = s.rows[0][d];
  double h_max = 0.0;
  for (const auto& r : s.rows) h_max = std::max(h_max, d0 - r[d]);
  EXPECT_NEAR(h_max, 20.0, 2.5) << f.json;
  EXPECT_EQ(s.rows.back()[wow], 1.0) << "landed\n" << f.json;
  EXPECT_NEAR(s.rows.back()[d], d0, 0.1);
  const double armed_at = test::peer_number(f.json, "armed_at_s");
  ASSERT_GT(armed_at, 1.9) << f.json;
  EXPECT_GT(test::peer_number(f.json, "disarmed_at_s"), armed_at + 20.0) << f.json;
  std::size_t disarmed_rows = 0;
  for (const auto& r : s.rows) {
    if (r[t] > armed_at - 0.1) break;
    ++disarmed_rows;
    EXPECT_NEAR(r[d], d0, 1e-3) << "at " << r[t] << " s, disarmed";
    for (int i = 0; i < 4; ++i) {
      const std::string n = std::to_string(i);
      EXPECT_EQ(r[s.col("throttle" + n + "_cmd")], 0.0) << "disarmed: motor " << i << " off";
      EXPECT_EQ(r[s.col("tilt" + n + "_cmd_rad")], 0.0) << "disarmed: tilt " << i << " upright, not 40 deg";
    }
  }
  EXPECT_GT(disarmed_rows, 400u) << "the sim ran the disarmed seconds";
  EXPECT_NE(f.sim_log.find("timeouts 0"), std::string::npos) << f.sim_log;
}

TEST(Px4Peer, APx4InSitlFliesTheQuadTiltRotorsHopInLockstepWithTheImuAt250Hz) {
  const Px4Flight f = fly_px4("sitl", false);
  check_hop(f);
  const std::string& j = f.json;
  // The wire, as node-mavlink read it: whole, in order, never a zero stamp, always forward.
  EXPECT_EQ(test::peer_number(j, "crc_errors"), 0.0);
  EXPECT_EQ(test::peer_number(j, "seq_gaps"), 0.0) << "fresh sequence numbers, resends included";
  EXPECT_EQ(test::peer_number(j, "zero_stamps"), 0.0);
  EXPECT_EQ(test::peer_number(j, "stamps_not_increasing"), 0.0);
  EXPECT_GT(test::peer_number(j, "first_sensor_usec"), 0.0);
  // 250 Hz IMU, 50 Hz baro and magnetometer, 10 Hz GNSS, each flagged when new.
  const double sensors = test::peer_number(j, "HIL_SENSOR", "counts");
  EXPECT_GT(sensors, 6000.0);
  EXPECT_EQ(test::peer_number(j, "imu_updates"), sensors);
  EXPECT_NEAR(test::peer_number(j, "baro_updates"), sensors / 5.0, 2.0);
  EXPECT_NEAR(test::peer_number(j, "mag_updates"), sensors / 5.0, 2.0);
  EXPECT_NEAR(test::peer_number(j, "gps_fixes"), sensors / 25.0, 2.0);
  const double seconds = (test::peer_number(j, "last_sensor_usec") - test::peer_number(j, "first_sensor_usec")) * 1e-6;
  EXPECT_NEAR(sensors / seconds, 250.0, 1.0);
  // GNSS time in UTC: the scenario's start_utc, 2026-06-21T10:00:00Z, plus the fix's sim time.
  EXPECT_NEAR(test::peer_number(j, "gps_time_usec_first"), 1782036000e6, 60e6);
  // PX4's SET_MESSAGE_INTERVAL for HIL_STATE_QUATERNION (5000 us) acknowledged and honoured
  // (the nearest whole number of 4 ms frames: every frame).
  EXPECT_NE(j.find("\"command\": 511"), std::string::npos) << j.substr(0, 600);
  EXPECT_NE(j.find("\"result\": 0"), std::string::npos) << j.substr(0, 600);
  EXPECT_GT(test::peer_number(j, "state_quaternions"), 0.9 * sensors);
  // Lockstep: every answer matched its sample by its stamp.
  EXPECT_NE(f.adapter_log.find("the peer's heartbeat says PX4"), std::string::npos) << f.adapter_log;
  EXPECT_NE(f.adapter_log.find("by arrival 0,"), std::string::npos) << f.adapter_log;
  EXPECT_NE(f.adapter_log.find("commands acknowledged 1"), std::string::npos) << f.adapter_log;
}

TEST(Px4Peer, AHitlBoardOnItsOwnClockFliesTheHop) {
  const Px4Flight f = fly_px4("hitl", true);
  check_hop(f);
  const std::string& j = f.json;
  EXPECT_EQ(test::peer_number(j, "crc_errors"), 0.0);
  EXPECT_EQ(test::peer_number(j, "state_quaternions"), 0.0) << "--state-every 0: no truth for a board";
  // Every answer stamped by the board's clock, matched by arrival.
  const auto at = f.adapter_log.rfind("by arrival ");
  ASSERT_NE(at, std::string::npos) << f.adapter_log;
  EXPECT_GT(std::stod(f.adapter_log.substr(at + 11)), 5000.0) << f.adapter_log;
}

}  // namespace
}  // namespace evtol
