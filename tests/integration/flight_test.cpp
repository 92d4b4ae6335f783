// The whole flight over DDS (issue acceptance, paper 5.2): evtol_sim in lockstep and
// evtol_stub as two processes on a private loopback domain fly the paper profile;
// the assertions read what the sim applied and integrated (its state log) and the
// stub's mode and targets (its log), joined on the frame number.

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "io_adapters/recording/cdr_codec.h"
#include "io_adapters/recording/mcap_reader.h"
#include "support/data_file.h"
#include "support/process.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using test::test_domain;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  // strtod, not stod: a state at rest decays to subnormal numbers, which stod refuses.
  double num(std::size_t row, int c) const { return std::strtod(rows[row][static_cast<std::size_t>(c)].c_str(), nullptr); }
};

Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream f(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(f, line)) c.header = split(line);
  while (std::getline(f, line)) {
    if (!line.empty()) c.rows.push_back(split(line));
  }
  return c;
}

struct FlightRecord {
  std::vector<double> t, h, speed, pitch_rate_deg_s, yaw_deg, climb;
  std::vector<int> wow;
  std::vector<std::string> mode;
  std::vector<double> target_speed, target_height, target_heading;
  std::vector<int> leg;
  // The powertrain (the state log's columns, every row): the slowest and fastest rotor
  // against the commanded speed, the pack's power and the energy it has delivered.
  std::vector<double> rotor_min_radps, rotor_max_radps, rotor_cmd_radps, pack_power_w, energy_j, all_t;
};

// Joins the state log (frame k: state at the end of frame k) with the controller log
// (frame k: the cycle that answered frame k's sample).
FlightRecord join(const Csv& s, const Csv& c) {
  std::map<long, std::size_t> ctl;
  const int cf = c.col("frame");
  for (std::size_t i = 0; i < c.rows.size(); ++i) ctl[std::stol(c.rows[i][static_cast<std::size_t>(cf)])] = i;
  FlightRecord r;
  const int f = s.col("frame"), t = s.col("time_s"), d = s.col("d_m"), u = s.col("u_mps"), v = s.col("v_mps"),
            w = s.col("w_mps"), qw = s.col("qw"), qx = s.col("qx"), qy = s.col("qy"), qz = s.col("qz"),
            q = s.col("q_radps"), wow = s.col("wow");
  const int mode = c.col("mode"), ts = c.col("target_speed_mps"), th = c.col("target_height_m"),
            tp = c.col("target_heading_deg"), leg = c.col("leg");
  const double d0 = s.num(0, d);
  const int pp = s.col("pack_power_w"), en = s.col("energy_j"), cmd0 = s.col("speed0_cmd_radps");
  int speed_col[6];
  for (int k = 0; k < 6; ++k) speed_col[k] = s.col("speed" + std::to_string(k) + "_radps");
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < 6; ++k) {
      const double w_k = s.num(i, speed_col[k]);
      lo = std::min(lo, w_k);
      hi = std::max(hi, w_k);
    }
    r.rotor_min_radps.push_back(lo);
    r.rotor_max_radps.push_back(hi);
    r.rotor_cmd_radps.push_back(s.num(i, cmd0));
    r.pack_power_w.push_back(s.num(i, pp));
    r.energy_j.push_back(s.num(i, en));
    r.all_t.push_back(s.num(i, t));
  }
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const auto it = ctl.find(std::stol(s.rows[i][static_cast<std::size_t>(f)]));
    if (it == ctl.end()) continue;
    const double a = s.num(i, qw), b = s.num(i, qx), cc = s.num(i, qy), dd = s.num(i, qz);
    const double uu = s.num(i, u), vv = s.num(i, v), ww = s.num(i, w);
    // Vertical (NED down) component of the body velocity.
    const double vd = 2 * (b * dd - a * cc) * uu + 2 * (cc * dd + a * b) * vv + (1 - 2 * (b * b + cc * cc)) * ww;
    r.t.push_back(s.num(i, t));
    r.h.push_back(d0 - s.num(i, d));
    r.speed.push_back(std::sqrt(uu * uu + vv * vv + ww * ww));
    r.climb.push_back(-vd);
    r.pitch_rate_deg_s.push_back(s.num(i, q) * 180.0 / M_PI);
    r.yaw_deg.push_back(std::atan2(2 * (a * dd + b * cc), 1 - 2 * (cc * cc + dd * dd)) * 180.0 / M_PI);
    r.wow.push_back(std::stoi(s.rows[i][static_cast<std::size_t>(wow)]));
    const std::size_t k = it->second;
    r.mode.push_back(c.rows[k][static_cast<std::size_t>(mode)]);
    r.target_speed.push_back(c.num(k, ts));
    r.target_height.push_back(c.num(k, th));
    r.target_heading.push_back(c.num(k, tp));
    r.leg.push_back(std::stoi(c.rows[k][static_cast<std::size_t>(leg)]));
  }
  return r;
}

struct Flight {
  int stub_rc = -1;
  std::string stub_log, adapter_log;
  FlightRecord rec;
};

// How the controller reaches the sim: the stub on DDS, or the stub as a flight
// controller behind mavlink_serial_adapter on a pseudo-terminal (921600 baud) or TCP, or
// behind can_adapter (CAN frames by config/can/paper_evtol.dbc, SLCAN on a pty).
enum class Chain { kDds, kMavlinkPty, kMavlinkTcp, kMavlinkUdp, kCanPty };

Flight fly(const std::string& tag, bool interference, const std::string& mode = "lockstep",
           const std::string& mission = "config/missions/paper_profile.yaml", Chain chain = Chain::kDds,
           const std::vector<std::string>& adapter_extra = {}) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_flight_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string domain = std::to_string(test_domain());
  const std::string controller = test::source_path("config/controllers/paper_evtol_stub.yaml");
  const std::string channels = test::source_path("config/mavlink/paper_evtol_channels.yaml");
  std::unique_ptr<test::Process> stub, adapter;
  if (chain == Chain::kDds) {
    stub = std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_STUB_EXE, "--controller", controller, "--mission", test::source_path(mission),
                                 "--domain", domain, "--log", dir + "/controller.csv", "--exit-when-done", "--wall-s",
                                 "400"},
        dir + "/stub.log");
  } else if (chain == Chain::kCanPty) {
    const std::string pty = dir + "/ttyCAN", dbc = test::source_path("config/can/paper_evtol.dbc");
    stub = std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_STUB_FC_EXE, "--controller", controller, "--mission", test::source_path(mission),
                                 "--protocol", "can", "--dbc", dbc, "--link", "pty:" + pty, "--log",
                                 dir + "/controller.csv", "--exit-when-done", "--wall-s", "400"},
        dir + "/stub.log");
    std::vector<std::string> args{EVTOL_CAN_ADAPTER_EXE, "--link", "serial:" + pty + ":921600", "--dbc", dbc,
                                  "--aircraft", test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain};
    args.insert(args.end(), adapter_extra.begin(), adapter_extra.end());
    adapter = std::make_unique<test::Process>(args, dir + "/adapter.log");
  } else {
    // A port of our own for TCP (PX4's 4560 may be taken on a shared machine).
    const std::string tcp = "127.0.0.1:" + std::to_string(test::test_port(0));
    const std::string pty = dir + "/ttyFC";
    const std::string fc_link = chain == Chain::kMavlinkPty   ? "pty:" + pty
                                : chain == Chain::kMavlinkTcp ? "tcp:" + tcp
                                                              : "udp-bind:" + tcp;
    const std::string sim_link = chain == Chain::kMavlinkPty   ? "serial:" + pty + ":921600"
                                 : chain == Chain::kMavlinkTcp ? "tcp-listen:" + tcp
                                                               : "udp:" + tcp;
    stub = std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_STUB_FC_EXE, "--controller", controller, "--mission", test::source_path(mission),
                                 "--channel-map", channels, "--link", fc_link, "--log",
                                 dir + "/controller.csv", "--exit-when-done", "--wall-s", "400"},
        dir + "/stub.log");
    std::vector<std::string> args{EVTOL_ADAPTER_EXE, "--link", sim_link, "--channel-map", channels, "--aircraft",
                                  test::source_path("config/aircraft/paper_evtol.yaml"), "--domain", domain};
    args.insert(args.end(), adapter_extra.begin(), adapter_extra.end());
    adapter = std::make_unique<test::Process>(args, dir + "/adapter.log");
  }
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     mode, "--domain", domain, "--interference", interference ? "on" : "off", "--state-log",
                     dir + "/state.csv", "--frames", "40000"},
                    dir + "/sim.log");
  Flight f;
  f.stub_rc = stub->wait(420.0);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  if (adapter) {
    adapter->signal(SIGTERM);
    EXPECT_EQ(adapter->wait(10.0), 0) << adapter->log();
    f.adapter_log = adapter->log();
  }
  f.stub_log = stub->log();
  f.rec = join(read_csv(dir + "/state.csv"), read_csv(dir + "/controller.csv"));
  std::filesystem::remove_all(dir);
  return f;
}

// The warning and error lines of a process log (what to see when a flight ends wrong,
// e.g. a controller that started over on what it took for a sim reset).
std::string warnings_of(const std::string& log) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find("warn") != std::string::npos || line.find("error") != std::string::npos ||
        line.find("reset") != std::string::npos) {
      out += line + "\n";
    }
  }
  return out;
}

// The acceptance on the paper profile (paper 5.2, Fig. 21).
void check_paper_profile(const Flight& f) {
  ASSERT_EQ(f.stub_rc, 0) << f.stub_log;
  const FlightRecord& r = f.rec;
  ASSERT_GT(r.t.size(), 10000u);
  // Fixed-wing cruise at 80 +- 2 m/s, height within 5 m of the target once there.
  double cruise_min = 1e9, cruise_max = 0.0, band = 0.0, max_transition_q = 0.0;
  bool reached = false;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.mode[i] == "fixed_wing" && r.target_speed[i] == 80.0) {
      if (r.speed[i] > 79.0) reached = true;
      if (reached) {
        cruise_min = std::min(cruise_min, r.speed[i]);
        cruise_max = std::max(cruise_max, r.speed[i]);
        band = std::max(band, std::abs(r.h[i] - r.target_height[i]));
      }
    }
    if (r.mode[i] == "transition" || r.mode[i] == "back_transition") {
      max_transition_q = std::max(max_transition_q, std::abs(r.pitch_rate_deg_s[i]));
    }
  }
  std::printf("  cruise %.2f-%.2f m/s, height within %.2f m; transition |q| max %.2f deg/s\n", cruise_min, cruise_max,
              band, max_transition_q);
  EXPECT_TRUE(reached);
  EXPECT_GT(cruise_min, 78.0);
  EXPECT_LT(cruise_max, 82.0);
  EXPECT_LT(band, 5.0);
  EXPECT_LT(max_transition_q, 5.0) << "paper 5.2: |pitch rate| under 5 deg/s through the transition";
  // Heading hold and the heading-change leg: the leg to 90 deg ends with the aircraft there.
  bool heading_done = false;
  double hold_error = 0.0;
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (r.leg[i - 1] == 3 && r.leg[i] == 4) {
      std::printf("  heading leg done at t %.1f s, heading %.2f deg\n", r.t[i], r.yaw_deg[i]);
      EXPECT_NEAR(r.yaw_deg[i], 90.0, 3.5);
      heading_done = true;
    }
    if (r.leg[i] == 2 && r.mode[i] == "fixed_wing") hold_error = std::max(hold_error, std::abs(r.yaw_deg[i]));
  }
  EXPECT_TRUE(heading_done);
  std::printf("  heading hold in the cruise leg within %.2f deg of 0\n", hold_error);
  EXPECT_LT(hold_error, 3.5);
  // Touchdown under 1 m/s of sink (the first contact after 2 m up), then at rest on the gear.
  bool airborne = false, touched = false;
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (!r.wow[i] && r.h[i] > 2.0) airborne = true;  // 2 m up: not a bounce of the gear at lift-off
    if (airborne && r.wow[i] && !touched) {
      touched = true;
      std::printf("  touchdown at t %.1f s, sink %.3f m/s\n", r.t[i], -r.climb[i - 1]);
      EXPECT_LT(-r.climb[i - 1], 1.0);
    }
  }
  EXPECT_TRUE(touched);
  // The stub's modes (issue 23): each once, in the flight's order (docs/flight_control.md,
  // "Mode manager"). The log starts at the first answered frame.
  std::vector<std::string> modes;
  for (const std::string& m : r.mode) {
    if (modes.empty() || modes.back() != m) modes.push_back(m);
  }
  const std::vector<std::string> expected{"takeoff", "climb", "hover", "transition", "fixed_wing", "deceleration",
                                          "back_transition", "hover", "descent", "landing", "on_ground"};
  if (!modes.empty() && modes.front() == "on_ground") modes.erase(modes.begin());
  EXPECT_EQ(modes, expected);
  EXPECT_EQ(r.wow.back(), 1);
  EXPECT_LT(r.speed.back(), 0.05) << "at rest on the gear";
  EXPECT_EQ(r.mode.back(), "on_ground") << warnings_of(f.stub_log) << warnings_of(f.adapter_log);
  // The powertrain (docs/model/powertrain.md): the governors hold every rotor within 1.5 rad/s
  // of the commanded 100 rad/s through every collective change of the flight, and the energy
  // the pack delivered (its integrator state) is the integral of its power as logged once a
  // frame (the trapezoid rule), to 0.1 %.
  double governor_band = 0.0, trapezoid_j = 0.0;
  for (std::size_t i = 0; i < r.all_t.size(); ++i) {
    if (r.rotor_cmd_radps[i] == 100.0) {
      governor_band = std::max({governor_band, 100.0 - r.rotor_min_radps[i], r.rotor_max_radps[i] - 100.0});
    }
    if (i > 0) trapezoid_j += 0.5 * (r.pack_power_w[i] + r.pack_power_w[i - 1]) * (r.all_t[i] - r.all_t[i - 1]);
  }
  const double delivered_j = r.energy_j.back() - r.energy_j.front();
  std::printf("  rotor speed within %.2f rad/s of the command; pack energy %.2f kWh (trapezoid %.2f)\n",
              governor_band, delivered_j / 3.6e6, trapezoid_j / 3.6e6);
  EXPECT_LT(governor_band, 1.5);
  EXPECT_NEAR(trapezoid_j, delivered_j, 1e-3 * delivered_j);
  EXPECT_GT(delivered_j, 0.0);
}

// config/missions/hover_hop.yaml: up to 20 m and back onto the gear.
void check_hop(const Flight& f) {
  ASSERT_EQ(f.stub_rc, 0) << f.stub_log;
  EXPECT_EQ(f.rec.wow.back(), 1);
  EXPECT_EQ(f.rec.mode.back(), "on_ground") << warnings_of(f.stub_log) << warnings_of(f.adapter_log);
  double hmax = 0.0;
  for (double h : f.rec.h) hmax = std::max(hmax, h);
  EXPECT_NEAR(hmax, 20.0, 2.0);
}

TEST(WholeFlight, PaperProfileInLockstepOverDds) { check_paper_profile(fly("on", true)); }

// Issue 7's HIL chain: evtol_sim -> DDS -> mavlink_serial_adapter -> pseudo-terminal at
// 921600 baud -> the stub as a flight controller (MAVLink only) -> back. The same flight
// and the same acceptance; the adapter saw no bad frames and answered every sample.
TEST(WholeFlight, PaperProfileThroughTheMavlinkSerialChain) {
  const Flight f = fly("mavlink", true, "lockstep", "config/missions/paper_profile.yaml", Chain::kMavlinkPty);
  check_paper_profile(f);
  EXPECT_NE(f.adapter_log.find("crc errors 0, unknown ids 0"), std::string::npos) << f.adapter_log;
  EXPECT_NE(f.stub_log.find("crc errors 0, unknown ids 0"), std::string::npos) << f.stub_log;
}

// The CAN chain: evtol_sim -> DDS -> can_adapter -> SLCAN on a pseudo-terminal -> the stub
// as a flight controller decoding the DBC's frames -> back.
TEST(WholeFlight, PaperProfileThroughTheCanChain) {
  const Flight f = fly("can", true, "lockstep", "config/missions/paper_profile.yaml", Chain::kCanPty);
  check_paper_profile(f);
  EXPECT_NE(f.adapter_log.find("stale 0, incomplete 0, unknown ids 0, wrong lengths 0, saturated 0, bad lines 0, BEL errors 0"),
            std::string::npos)
      << f.adapter_log;
  EXPECT_NE(f.stub_log.find("bad lines 0, unknown ids 0, wrong lengths 0, saturated 0"), std::string::npos) << f.stub_log;
}

// The PX4 simulator convention over TCP (the adapter listens, the controller connects), a
// hop in a realtime sim.
TEST(WholeFlight, AHopThroughMavlinkOverTcpInARealtimeSim) {
  check_hop(fly("tcp", true, "realtime", "config/missions/hover_hop.yaml", Chain::kMavlinkTcp));
}

// PX4's UDP mode (the autopilot binds, the simulator sends first), a hop in lockstep.
TEST(WholeFlight, AHopThroughMavlinkOverUdpInLockstep) {
  check_hop(fly("udp", true, "lockstep", "config/missions/hover_hop.yaml", Chain::kMavlinkUdp));
}

// A bad wire on purpose (issue 21's link impairments, io_adapters/link/impaired_link.h): the
// adapter delays each write by 2 +- 1 ms, drops 3 % of them and flips a bit in one byte in
// 10^4 both ways. The MAVLink CRC catches every flipped frame (counted by both ends), the
// lockstep resend (50 ms here) makes up for what was lost, and the hop lands.
std::uint64_t counter_after(const std::string& log, const std::string& label) {
  const auto at = log.rfind(label);
  return at == std::string::npos ? 0 : std::stoull(log.substr(at + label.size()));
}

TEST(WholeFlight, AHopThroughAnImpairedMavlinkWireLands) {
  const Flight f = fly("impaired", true, "lockstep", "config/missions/hover_hop.yaml", Chain::kMavlinkPty,
                       {"--resend-ms", "50", "--impair-latency-ms", "2", "--impair-jitter-ms", "1", "--impair-drop",
                        "0.03", "--impair-corrupt", "1e-4", "--impair-seed", "7"});
  check_hop(f);
  std::printf("  adapter: %s\n", f.adapter_log.substr(f.adapter_log.rfind("impaired link:")).c_str());
  EXPECT_GT(counter_after(f.adapter_log, "writes, "), 20u) << "dropped:\n" << f.adapter_log;
  EXPECT_GT(counter_after(f.adapter_log, "delayed, "), 10u) << "corrupted out:\n" << f.adapter_log;
  EXPECT_GT(counter_after(f.adapter_log, "crc errors "), 0u) << f.adapter_log;
  EXPECT_GT(counter_after(f.stub_log, "crc errors "), 0u) << f.stub_log;
}

// A busy CAN bus (--bus-load-fps): 2000 foreign frames a second among ours (at 500 kbit/s
// about half the bus); the flight controller counts them as unknown ids and ignores them, and
// the hop lands.
TEST(WholeFlight, AHopThroughABusyCanBusLands) {
  const Flight f =
      fly("busload", true, "lockstep", "config/missions/hover_hop.yaml", Chain::kCanPty, {"--bus-load-fps", "2000"});
  check_hop(f);
  std::printf("  %llu foreign frames sent, %llu unknown ids at the flight controller\n",
              static_cast<unsigned long long>(counter_after(f.adapter_log, "bus load: ")),
              static_cast<unsigned long long>(counter_after(f.stub_log, "unknown ids ")));
  EXPECT_GT(counter_after(f.adapter_log, "bus load: "), 100u) << f.adapter_log;
  EXPECT_GT(counter_after(f.stub_log, "unknown ids "), 100u) << f.stub_log;
}

TEST(WholeFlight, SameFlightWithoutInterferenceCompletes) {
  const Flight f = fly("off", false);
  ASSERT_EQ(f.stub_rc, 0) << f.stub_log;
  EXPECT_EQ(f.rec.wow.back(), 1);
  EXPECT_EQ(f.rec.mode.back(), "on_ground");
  double vmax = 0.0;
  for (double v : f.rec.speed) vmax = std::max(vmax, v);
  EXPECT_NEAR(vmax, 80.0, 2.0);
}

TEST(WholeFlight, AHopInARealtimeSim) {
  // The stub in a realtime sim (50 Hz wall clock): a 45 s hop lands.
  const Flight f = fly("rt", true, "realtime", "config/missions/hover_hop.yaml");
  check_hop(f);
  EXPECT_GT(f.rec.t.back(), 40.0);
}

TEST(WholeFlight, AMissionTheAircraftCannotFlyIsRefusedBeforeTakeOff) {
  const std::string dir = std::filesystem::temp_directory_path() / ("evtol_badmission_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string too_fast = dir + "/too_fast.yaml", too_low = dir + "/too_low.yaml";
  std::ofstream(too_fast) << "mission:\n  name: fast\n  start: ground\n  legs:\n    - {takeoff: {height_m: 30}}\n"
                             "    - {fly: {speed_mps: 95}}\n    - {land: {}}\n";
  std::ofstream(too_low) << "mission:\n  name: low\n  start: ground\n  legs:\n    - {takeoff: {height_m: 30}}\n"
                            "    - {fly: {speed_mps: 60, height_m: -5}}\n    - {land: {}}\n";
  for (const auto& [file, expect] : {std::pair{too_fast, std::string("speed_mps 95")},
                                     std::pair{too_low, std::string("below the lowest flight height")}}) {
    test::Process stub({EVTOL_STUB_EXE, "--controller", test::source_path("config/controllers/paper_evtol_stub.yaml"),
                        "--mission", file, "--domain", std::to_string(test_domain())},
                       dir + "/stub.log");
    EXPECT_EQ(stub.wait(20.0), 2);
    const std::string log = stub.log();
    EXPECT_NE(log.find("refused before take-off"), std::string::npos) << log;
    EXPECT_NE(log.find(expect), std::string::npos) << log;
    EXPECT_NE(log.find("legs[1]"), std::string::npos) << log;
  }
  std::filesystem::remove_all(dir);
}

// Issue 8's multi-machine test: the sim in one network namespace, the stub in another, the
// recorder in a third, joined by veth pairs and a bridge the test creates and removes
// itself; DDS over UDP on those addresses with the profiles deploy/dds_bench_profile.sh
// writes (unicast discovery through initial peers, no multicast, no shared memory).
// Nothing leaves the machine: the namespaces have no other interface. Needs root (ip
// netns); skipped otherwise.
namespace netns {

int sh(const std::string& cmd) { return std::system(("(" + cmd + ") > /dev/null 2>&1").c_str()); }

std::string out(const std::string& cmd) {
  std::string s;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[256];
  while (p && std::fgets(buf, sizeof buf, p)) s += buf;
  if (p) pclose(p);
  return s;
}

// Three namespaces on one link: a bridge in the sim's namespace (10.213.0.1 on the
// bridge) with a veth pair to each of the others (stub 10.213.0.2, recorder 10.213.0.3).
struct Net {
  std::string sim, fc, rec, veth_fc, veth_rec;
  bool up = false;
  Net() {
    const std::string id = std::to_string(getpid());
    sim = "evtol_sim_" + id;
    fc = "evtol_fc_" + id;
    rec = "evtol_rec_" + id;
    veth_fc = "ev" + id + "f";
    veth_rec = "ev" + id + "r";
    const std::string in_sim = "ip -n " + sim + " ";
    up = sh("ip netns add " + sim) == 0 && sh("ip netns add " + fc) == 0 && sh("ip netns add " + rec) == 0 &&
         sh(in_sim + "link add br0 type bridge") == 0 && sh(in_sim + "addr add 10.213.0.1/24 dev br0") == 0 &&
         sh(in_sim + "link set lo up") == 0 && sh(in_sim + "link set br0 up") == 0 &&
         attach(fc, veth_fc, "10.213.0.2") && attach(rec, veth_rec, "10.213.0.3");
  }
  ~Net() { remove(); }
  // A veth pair: one end a port of the sim namespace's bridge, the other in `ns`.
  bool attach(const std::string& ns, const std::string& veth, const std::string& address) {
    const std::string port = veth + "b";
    return sh("ip link add " + veth + " type veth peer name " + port) == 0 &&
           sh("ip link set " + veth + " netns " + ns) == 0 && sh("ip link set " + port + " netns " + sim) == 0 &&
           sh("ip -n " + sim + " link set " + port + " master br0") == 0 &&
           sh("ip -n " + sim + " link set " + port + " up") == 0 &&
           sh("ip -n " + ns + " addr add " + address + "/24 dev " + veth) == 0 &&
           sh("ip -n " + ns + " link set lo up") == 0 && sh("ip -n " + ns + " link set " + veth + " up") == 0;
  }
  void remove() {
    // Deleting a namespace deletes the veth ends in it, and with them the pairs. Retried:
    // a namespace whose last process is still being reaped can refuse for a moment.
    for (int i = 0; i < 50; ++i) {
      for (const auto& ns : {sim, fc, rec}) sh("ip netns del " + ns);
      if (!left_behind()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    sh("ip link del " + veth_fc);
    sh("ip link del " + veth_rec);
  }
  bool left_behind() const {
    const std::string list = out("ip netns list");
    const std::string links = out("ip link show");
    return list.find(sim) != std::string::npos || list.find(fc) != std::string::npos ||
           list.find(rec) != std::string::npos || links.find(veth_fc) != std::string::npos ||
           links.find(veth_rec) != std::string::npos;
  }
  long rx_bytes(const std::string& ns, const std::string& dev) const {
    return std::atol(out("ip netns exec " + ns + " cat /sys/class/net/" + dev + "/statistics/rx_bytes").c_str());
  }
};

}  // namespace netns

// The recorder's file from the third namespace: complete, (nearly) every command and
// state, and the states are the sim's to the bit (positions against its state log).
void check_recording(const std::string& mcap, const std::string& state_csv, const std::string& rec_log) {
  recording::McapContents c;
  try {
    c = recording::read_mcap(mcap);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << rec_log;
    return;
  }
  EXPECT_TRUE(c.complete) << rec_log;
  const auto* state = c.channel(dds::kStateTopic);
  const auto* cmd = c.channel(dds::kActuatorsTopic);
  ASSERT_TRUE(state && cmd) << rec_log;
  std::map<long, std::vector<double>> log;  // frame -> n, e, d
  {
    const Csv rows = read_csv(state_csv);
    const int f = rows.col("frame"), n = rows.col("n_m"), e = rows.col("e_m"), d = rows.col("d_m");
    for (std::size_t i = 0; i < rows.rows.size(); ++i) {
      log[std::stol(rows.rows[i][static_cast<std::size_t>(f)])] = {rows.num(i, n), rows.num(i, e), rows.num(i, d)};
    }
  }
  std::size_t states = 0, commands = 0, matched = 0;
  for (const auto& m : c.messages) {
    if (m.channel_id == cmd->id) ++commands;
    if (m.channel_id != state->id) continue;
    ++states;
    evtol_msgs::msg::VehicleState v;
    ASSERT_TRUE(recording::from_cdr<evtol_msgs::msg::VehicleStatePubSubType>(m.data, v));
    const auto it = log.find(static_cast<long>(v.frame()));
    if (it == log.end()) continue;
    EXPECT_EQ(v.position_ned_m().x(), it->second[0]) << v.frame();
    EXPECT_EQ(v.position_ned_m().y(), it->second[1]) << v.frame();
    EXPECT_EQ(v.position_ned_m().z(), it->second[2]) << v.frame();
    ++matched;
  }
  EXPECT_GE(static_cast<double>(commands), 0.98 * static_cast<double>(log.size())) << rec_log;
  EXPECT_GE(static_cast<double>(matched), 0.98 * static_cast<double>(log.size())) << states << " states\n" << rec_log;
}

// discovery: "peers" (SIMPLE discovery, the other namespace's address as an initial
// peer) or "server" (a Fast DDS Discovery Server in the sim's namespace, both CLIENTs).
Flight fly_across_namespaces(const std::string& discovery, const std::string& mission, long min_rx_fc,
                             long min_rx_sim) {
  Flight f;
  netns::Net net;
  if (!net.up) {
    ADD_FAILURE() << "could not set up the network namespaces";
    return f;
  }
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("evtol_flight_netns_" + discovery + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string script = test::source_path("deploy/dds_bench_profile.sh");
  const std::string all = " 10.213.0.1 10.213.0.2 10.213.0.3";
  auto profile = [&](const std::string& host, const std::string& file) {
    const std::string args = discovery == "server" ? "--server " + host + " 10.213.0.1" : host + all;
    EXPECT_EQ(netns::sh(script + " " + args + " > " + dir + "/" + file), 0);
  };
  profile("10.213.0.1", "sim.xml");
  profile("10.213.0.2", "fc.xml");
  profile("10.213.0.3", "rec.xml");
  const std::string domain = std::to_string(test_domain());
  std::string rec_log;
  {
    std::unique_ptr<test::Process> server;
    if (discovery == "server") {
      server = std::make_unique<test::Process>(
          std::vector<std::string>{"/usr/sbin/ip", "netns", "exec", net.sim, test::source_path("deploy/discovery_server.sh"),
                                   "10.213.0.1"},
          dir + "/server.log");
    }
    test::Process rec({"/usr/sbin/ip", "netns", "exec", net.rec, EVTOL_RECORD_EXE, "--out", dir + "/flight.mcap",
                       "--domain", domain, "--dds-profiles", dir + "/rec.xml", "--until-stopped", "--wall-s", "450"},
                      dir + "/rec.log");
    test::Process sim({"/usr/sbin/ip", "netns", "exec", net.sim, EVTOL_SIM_EXE, "--scenario",
                       test::source_path("config/scenarios/paper_ground.yaml"), "--mode", "lockstep", "--domain", domain,
                       "--dds-profiles", dir + "/sim.xml", "--state-log", dir + "/state.csv", "--frames", "40000",
                       "--wait-state-readers", "1"},
                      dir + "/sim.log");
    // The sim holds until the recorder reads its state; the stub starts once the sim has
    // seen the recorder, so the recorder has the stub's first commands too.
    for (int i = 0; i < 300 && sim.log().find("peer joined: evtol_record") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_NE(sim.log().find("peer joined: evtol_record"), std::string::npos) << sim.log() << rec.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    test::Process stub({"/usr/sbin/ip", "netns", "exec", net.fc, EVTOL_STUB_EXE, "--controller",
                        test::source_path("config/controllers/paper_evtol_stub.yaml"), "--mission",
                        test::source_path(mission), "--domain", domain, "--dds-profiles", dir + "/fc.xml", "--log",
                        dir + "/controller.csv", "--exit-when-done", "--wall-s", "400"},
                       dir + "/stub.log");
    f.stub_rc = stub.wait(420.0);
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
    f.stub_log = stub.log();
    EXPECT_NE(sim.log().find("missed 0, timeouts 0"), std::string::npos) << sim.log();
    EXPECT_EQ(rec.wait(60.0), 0) << rec.log();
    rec_log = rec.log();
    if (server) {
      server->signal(SIGTERM);
      server->wait(10.0);
    }
  }
  // What crossed the wire: the samples one way, the commands the other; the recorder's
  // namespace got both.
  EXPECT_GT(net.rx_bytes(net.fc, net.veth_fc), min_rx_fc);
  EXPECT_GT(net.rx_bytes(net.sim, "br0"), min_rx_sim);
  EXPECT_GT(net.rx_bytes(net.rec, net.veth_rec), min_rx_fc + min_rx_sim);
  f.rec = join(read_csv(dir + "/state.csv"), read_csv(dir + "/controller.csv"));
  check_recording(dir + "/flight.mcap", dir + "/state.csv", rec_log);
  net.remove();
  EXPECT_FALSE(net.left_behind()) << "namespaces or veth links left behind";
  std::filesystem::remove_all(dir);
  return f;
}

bool netns_available() {
  if (geteuid() != 0) return false;
  const std::string probe = "evtol_probe_" + std::to_string(getpid());
  const bool ok = netns::sh("ip netns add " + probe) == 0;
  netns::sh("ip netns del " + probe);
  return ok;
}

// The paper's whole flight (23800 frames: a sensor sample is about 400 bytes on the
// wire, a command about 200).
TEST(WholeFlight, AcrossNetworkNamespaces) {
  if (!netns_available()) GTEST_SKIP() << "needs root and network namespaces (ip netns)";
  check_paper_profile(fly_across_namespaces("peers", "config/missions/paper_profile.yaml", 5'000'000, 2'000'000));
}

// The same wiring found through a Fast DDS Discovery Server (deploy/discovery_server.sh in
// the sim's namespace): the hop (2400 frames).
TEST(WholeFlight, AcrossNetworkNamespacesWithADiscoveryServer) {
  if (!netns_available()) GTEST_SKIP() << "needs root and network namespaces (ip netns)";
  check_hop(fly_across_namespaces("server", "config/missions/hover_hop.yaml", 500'000, 200'000));
}

}  // namespace
}  // namespace evtol
