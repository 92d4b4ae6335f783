// Another DDS vendor on the far side of the contract: Eclipse Cyclone DDS 0.10, in C, with
// types from its own idlc run on idl/*.idl (tests/peers/cyclone, none of our code). Its
// controller flies evtol_sim in lockstep and its listener reads the state topic; the sim's
// state log says what happened. Then our echo controller, with the same law and options,
// flies the same scenario: the same samples and the same floating-point operations in the
// same order (climb_law.h) must give byte-identical state logs.
//
// Every Cyclone process gets CYCLONEDDS_URI=file://tests/peers/cyclone/loopback.xml
// (loopback only, no multicast) through env(1), for that process alone.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "idl/dds_context.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/state_log_csv.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
namespace fs = std::filesystem;

const std::string kAircraft = kSource + "/config/aircraft/paper_evtol.yaml";
const std::string kCycloneController = EVTOL_CYCLONE_CONTROLLER_EXE;
const std::string kCycloneListener = EVTOL_CYCLONE_LISTENER_EXE;
const std::string kCycloneStub = EVTOL_CYCLONE_STUB_EXE;
const std::string kCycloneConfig = "file://" + kSource + "/tests/peers/cyclone/loopback.xml";

// The paper aircraft's actuators (config/aircraft/paper_evtol.yaml): 6 rotors, each on a
// tilt joint, 4 control surfaces. The sim refuses a command of other sizes.
const std::vector<std::string> kPaperSizes = {"--rotors", "6", "--tilts", "6", "--surfaces", "4"};
// The law's options, the same for both controllers: climb to 10 m (about 300 frames) and
// hold it; the aircraft has no attitude control, and 600 frames end before it diverges.
const std::vector<std::string> kLaw = {"--collective-deg", "9.7", "--climb-to", "10"};
constexpr int kFrames = 600;

// A participant of ours: every SimStatus the sim published, and SimControl requests to it.
class SimProbe : public DataReaderListener {
 public:
  SimProbe() { p_.reader(p_.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, this); }
  void send(msg::SimCommand command) {
    msg::SimControl c;
    c.vehicle_id(1);
    c.request_id(++request_);
    c.command(command);
    c.reset_trim_airspeed_mps(-1.0);  // RESET: the scenario's initial condition
    control_->write(&c);
  }
  // Waits (up to timeout_s) for a status that satisfies pred.
  bool wait_for(const std::function<bool(const msg::SimStatus&)>& pred, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard<std::mutex> lock(m_);
        if (!items_.empty() && pred(items_.back())) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  void on_data_available(DataReader* r) override {
    msg::SimStatus s;
    SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m_);
      items_.push_back(s);
    }
  }
  std::vector<msg::SimStatus> items() {
    std::lock_guard<std::mutex> lock(m_);
    return items_;
  }

 private:
  std::mutex m_;
  std::vector<msg::SimStatus> items_;
  dds::Participant p_{dds::default_profiles_file(), test::test_domain(), "test_status_probe"};
  DataWriter* control_ = p_.writer(p_.topic<msg::SimControlPubSubType>(dds::kSimControlTopic), dds::kControlWriter);
  std::uint32_t request_ = 0;
};

class CyclonePeer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kCycloneController.empty()) {
      GTEST_SKIP() << "Cyclone DDS was not found when CMake ran (deploy/bootstrap.sh installs cyclonedds-dev and "
                      "cyclonedds-tools); reconfigure once it is installed";
    }
    dir_ = fs::temp_directory_path() / ("evtol_cyclone_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    // Kept when the test failed: the processes' logs and the state logs say why.
    if (dir_.empty()) return;
    if (HasFailure()) {
      std::cerr << "logs kept in " << dir_ << "\n";
    } else {
      fs::remove_all(dir_);
    }
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A ground start in lockstep, as tests/integration/sim_node_test.cpp writes it.
  std::string write_scenario() {
    const std::string file = path("scenario.yaml");
    std::ofstream f(file);
    f << "scenario:\n  name: cyclone\n  vehicle_id: 1\n"
      << "  aircraft: " << kAircraft << "\n"
      << "  sensors: " << kSource << "/config/sensors/hil_default.yaml\n"
      << "  seed: 7\n  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}\n"
      << "  initial: {kind: ground, heading_deg: 0, rotor_speed_radps: 100, collective_deg: 0}\n"
      << "  wind_ned_mps: [0, 0, 0]\n  temperature_offset_k: 0\n"
      << "  timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}\n"
      << "  lockstep: {command_timeout_s: 1.0, timeout_policy: hold_last}\n"
      << "  no_controller: hold\n  status_period_frames: 5\n";
    return file;
  }

  // A Cyclone program, with the loopback configuration in its environment only.
  std::unique_ptr<test::Process> start_cyclone(const std::string& exe, std::vector<std::string> args,
                                               const std::string& log) {
    std::vector<std::string> a = {"/usr/bin/env", "CYCLONEDDS_URI=" + kCycloneConfig, exe, "--domain",
                                  std::to_string(test::test_domain())};
    a.insert(a.end(), args.begin(), args.end());
    return std::make_unique<test::Process>(a, path(log));
  }

  std::unique_ptr<test::Process> start_cyclone_controller(const std::string& log) {
    std::vector<std::string> a = kPaperSizes;
    a.insert(a.end(), kLaw.begin(), kLaw.end());
    a.insert(a.end(), {"--frames-then-exit", std::to_string(kFrames), "--wall-s", "60"});
    return start_cyclone(kCycloneController, a, log);
  }

  std::unique_ptr<test::Process> start_sim(const std::string& scenario, const std::string& state_log,
                                           std::vector<std::string> extra, const std::string& log) {
    std::vector<std::string> a = {EVTOL_SIM_EXE, "--scenario", scenario, "--mode", "lockstep", "--domain",
                                  std::to_string(test::test_domain()), "--frames", std::to_string(kFrames),
                                  "--state-log", state_log};
    a.insert(a.end(), extra.begin(), extra.end());
    return std::make_unique<test::Process>(a, path(log));
  }

  fs::path dir_;
};

// The sim's closing report: "... late L, missed M, timeouts T, rejected R; ..." (frame_stats.cpp).
void expect_clean_run_of(const std::string& sim_log, int frames) {
  EXPECT_NE(sim_log.find("frames run " + std::to_string(frames) + ","), std::string::npos) << sim_log;
  EXPECT_NE(sim_log.find("missed 0, timeouts 0, rejected 0;"), std::string::npos) << sim_log;
  EXPECT_EQ(sim_log.find("peer writer cannot match"), std::string::npos) << sim_log;
}
void expect_clean_run(const std::string& sim_log) { expect_clean_run_of(sim_log, kFrames); }

TEST_F(CyclonePeer, ControllerFliesTheSimInLockstepAndTheListenerReadsEveryState) {
  SimProbe probe;
  auto listener = start_cyclone(kCycloneListener, {"--out", path("listener.csv"), "--wall-s", "60"}, "listener.log");
  auto controller = start_cyclone_controller("controller.log");
  // The run starts once the listener's reader is matched, so it sees frame 0 on.
  auto sim = start_sim(write_scenario(), path("state.csv"), {"--wait-state-readers", "1"}, "sim.log");
  ASSERT_EQ(sim->wait(60.0), 0) << sim->log();
  EXPECT_EQ(controller->wait(20.0), 0) << controller->log();
  EXPECT_EQ(listener->wait(20.0), 0) << listener->log();
  expect_clean_run(sim->log());

  // What the sim said about the run and its peers.
  const auto statuses = probe.items();
  ASSERT_FALSE(statuses.empty());
  const msg::SimStatus& last = statuses.back();
  EXPECT_EQ(last.frame(), static_cast<unsigned long long>(kFrames));
  EXPECT_EQ(last.timeouts(), 0u);
  EXPECT_EQ(last.missed_commands(), 0u);
  EXPECT_EQ(last.rejected_commands(), 0u) << last.last_rejection();
  EXPECT_EQ(last.rejected_samples(), 0u) << last.last_rejection();
  std::set<std::string> peers, mismatches;
  for (const auto& s : statuses) {
    peers.insert(s.peers().begin(), s.peers().end());
    mismatches.insert(s.qos_mismatches().begin(), s.qos_mismatches().end());
  }
  EXPECT_TRUE(peers.count("cyclone_controller")) << "Cyclone's participant name reached the sim";
  EXPECT_TRUE(peers.count("cyclone_state_listener"));
  EXPECT_TRUE(mismatches.empty()) << (mismatches.empty() ? "" : *mismatches.begin());

  // The aircraft climbed: from the ground to above 8 m (target 10 m).
  const test::StateLogCsv log = test::read_state_log_csv(path("state.csv"));
  ASSERT_EQ(log.rows.size(), static_cast<std::size_t>(kFrames));
  const std::size_t frame = log.col("frame"), d = log.col("d_m"), wow = log.col("wow");
  EXPECT_EQ(log.rows.front()[wow], 1.0);
  double lowest_d = 0.0;
  for (const auto& r : log.rows) lowest_d = std::min(lowest_d, r[d]);
  EXPECT_LT(lowest_d - log.rows.front()[d], -8.0) << "climbed more than 8 m";

  // Every VehicleState the Cyclone listener read is the sim's state of that frame. The log's
  // row k is the state after frame k-1's steps, which the sim publishes as frame k; frame 0
  // (the initial condition) has no row. Position, body velocity and rates are the integrated
  // state printed with 17 digits: equal to the bit. The quaternion is normalised for the wire
  // (Simulation::compute_truth), the log's is the integrator's, so they agree to rounding.
  const test::StateLogCsv got = test::read_state_log_csv(path("listener.csv"));
  const std::size_t time_ns = got.col("sim_time_ns"), time_s = log.col("time_s");
  const std::vector<std::pair<std::string, std::string>> exact = {
      {"n_m", "n_m"},     {"e_m", "e_m"},     {"d_m", "d_m"},         {"u_mps", "u_mps"},     {"v_mps", "v_mps"},
      {"w_mps", "w_mps"}, {"p_radps", "p_radps"}, {"q_radps", "q_radps"}, {"r_radps", "r_radps"}};
  std::set<long> frames;
  int compared = 0;
  for (const auto& r : got.rows) {
    const long k = std::lround(r[got.col("frame")]);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, kFrames) << "the sim publishes frames 0.." << kFrames - 1;
    frames.insert(k);
    if (k == 0) continue;
    const auto& want = log.rows[static_cast<std::size_t>(k - 1)];
    ASSERT_EQ(want[frame], static_cast<double>(k));
    EXPECT_EQ(r[time_ns], static_cast<double>(k) * 20e6) << "frame " << k;
    EXPECT_NEAR(r[time_ns] * 1e-9, want[time_s], 1e-9) << "frame " << k;
    for (const auto& [ours, theirs] : exact) {
      EXPECT_EQ(r[got.col(ours)], want[log.col(theirs)]) << ours << " of frame " << k;
    }
    for (const char* q : {"qw", "qx", "qy", "qz"}) {
      EXPECT_NEAR(r[got.col(q)], want[log.col(q)], 1e-12) << q << " of frame " << k;
    }
    EXPECT_EQ(r[got.col("weight_on_wheels")], want[wow]) << "frame " << k;
    ++compared;
  }
  // Best effort on loopback: a datagram may be dropped on a loaded machine, not 1 in 100.
  EXPECT_GE(frames.size(), static_cast<std::size_t>(kFrames * 99 / 100)) << listener->log();
  EXPECT_GE(compared, kFrames * 99 / 100);
}

TEST_F(CyclonePeer, FliesTheSameBitsAsOurEchoControllerWithTheSameLaw) {
  const std::string scenario = write_scenario();
  std::string logs[2];
  {
    auto controller = start_cyclone_controller("cyclone_controller.log");
    auto sim = start_sim(scenario, path("state_cyclone.csv"), {}, "sim_cyclone.log");
    ASSERT_EQ(sim->wait(60.0), 0) << sim->log();
    EXPECT_EQ(controller->wait(20.0), 0) << controller->log();
    expect_clean_run(sim->log());
    logs[0] = test::read_file(path("state_cyclone.csv"));
  }
  {
    std::vector<std::string> a = {EVTOL_ECHO_EXE, "--aircraft", kAircraft, "--domain",
                                  std::to_string(test::test_domain()), "--name", "echo_controller", "--wall-s", "60"};
    a.insert(a.end(), kLaw.begin(), kLaw.end());
    test::Process echo(a, path("echo.log"));
    auto sim = start_sim(scenario, path("state_echo.csv"), {}, "sim_echo.log");
    ASSERT_EQ(sim->wait(60.0), 0) << sim->log();
    expect_clean_run(sim->log());
    logs[1] = test::read_file(path("state_echo.csv"));
  }
  EXPECT_EQ(std::count(logs[0].begin(), logs[0].end(), '\n'), kFrames + 1);
  // Byte for byte: the controls of every frame are in the log, so one differing bit of a
  // collective would show (and the state after it).
  EXPECT_TRUE(logs[0] == logs[1]) << "the Cyclone and echo controllers' flights differ\n"
                                  << test::read_file(path("cyclone_controller.log")) << "\n"
                                  << test::read_file(path("echo.log"));
}

TEST_F(CyclonePeer, AfterASimResetFliesTheFlightFromTheStartAgain) {
  // A reset starts the frames again from 0 (idl/README.md, "Lockstep"): the Cyclone
  // controller must answer frame 0 as a new start, not drop it as a stale sample (the sim
  // would wait on it). The sim's state and sensor noise restart from the scenario and its
  // seed, and the controller starts over, so the flight after the reset is the flight from
  // the start, row for row.
  SimProbe probe;
  std::vector<std::string> a = kPaperSizes;
  a.insert(a.end(), kLaw.begin(), kLaw.end());
  a.insert(a.end(), {"--wall-s", "60"});
  auto controller = start_cyclone(kCycloneController, a, "controller.log");
  auto sim = start_sim(write_scenario(), path("state.csv"), {}, "sim.log");
  ASSERT_TRUE(probe.wait_for([](const msg::SimStatus& s) { return s.frame() >= 150; }, 30.0)) << sim->log();
  probe.send(msg::SIM_COMMAND_RESET);
  ASSERT_EQ(sim->wait(60.0), 0) << sim->log();
  expect_clean_run(sim->log());
  controller->signal(SIGTERM);
  EXPECT_EQ(controller->wait(20.0), 0) << controller->log();
  EXPECT_NE(controller->log().find("the sim was reset"), std::string::npos) << controller->log();

  // The log: frames 1..k before the reset, then 1..(kFrames - k) after it.
  const std::string text = test::read_file(path("state.csv"));
  std::vector<std::string> rows;
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kFrames) + 1);
  std::size_t k = 1;
  while (k + 1 < rows.size() && rows[k + 1].rfind("1,", 0) != 0) ++k;
  ASSERT_LT(k + 1, rows.size()) << "no reset in the state log";
  ASSERT_GE(k, 150u);
  const std::size_t after = rows.size() - 1 - k;
  ASSERT_GE(after, 100u);
  for (std::size_t i = 1; i <= std::min(k, after); ++i) {
    ASSERT_EQ(rows[k + i], rows[i]) << "row " << i << " after the reset";
  }
}

TEST_F(CyclonePeer, ProgramsRefuseToStartWithoutTheLoopbackConfiguration) {
  // No CYCLONEDDS_URI: Cyclone's defaults would send multicast on every interface.
  for (const std::string& exe : {kCycloneController, kCycloneListener}) {
    std::vector<std::string> a = {"/usr/bin/env", "-u", "CYCLONEDDS_URI", exe};
    if (exe == kCycloneController) a.insert(a.end(), kPaperSizes.begin(), kPaperSizes.end());
    test::Process p(a, path("no_config.log"));
    EXPECT_EQ(p.wait(20.0), 2) << p.log();
    EXPECT_NE(p.log().find("CYCLONEDDS_URI is not set"), std::string::npos) << p.log();
  }
  // A command line that is wrong is named, before any participant exists.
  test::Process bad({"/usr/bin/env", "CYCLONEDDS_URI=" + kCycloneConfig, kCycloneController, "--rotors", "6",
                     "--tilts", "six", "--surfaces", "4"},
                    path("bad.log"));
  EXPECT_EQ(bad.wait(20.0), 2) << bad.log();
  EXPECT_NE(bad.log().find("--tilts: expected an integer from 0 to 64, got 'six'"), std::string::npos) << bad.log();
}

// The hover hop (config/missions/hover_hop.yaml) with the stub's controller in the
// controller's seat on Cyclone (cyclone_stub: Cyclone's API and idlc types, our controller
// library) against the shipped ground scenario in lockstep, then the same with evtol_stub on
// Fast DDS: the samples carry the same bits both ways, so the flights are byte-identical up
// to the touchdown (docs/design.md, "Behaviour fingerprint": frames 0..2163), and the hop
// lands.
TEST_F(CyclonePeer, TheStubsLawOnCycloneFliesTheHoverHopBitForBitAsEvtolStub) {
  constexpr int kHopFrames = 2170;
  const std::string scenario = kSource + "/config/scenarios/paper_ground.yaml";
  const std::vector<std::string> law = {"--controller", kSource + "/config/controllers/paper_evtol_stub.yaml",
                                        "--mission", kSource + "/config/missions/hover_hop.yaml"};
  const auto fly = [&](const std::string& tag, std::unique_ptr<test::Process> controller) {
    test::Process sim({EVTOL_SIM_EXE, "--scenario", scenario, "--mode", "lockstep", "--domain",
                       std::to_string(test::test_domain()), "--frames", std::to_string(kHopFrames), "--state-log",
                       path("state_" + tag + ".csv")},
                      path("sim_" + tag + ".log"));
    EXPECT_EQ(sim.wait(120.0), 0) << sim.log();
    expect_clean_run_of(sim.log(), kHopFrames);
    controller->signal(SIGTERM);
    EXPECT_EQ(controller->wait(20.0), 0) << controller->log();
    return test::read_file(path("state_" + tag + ".csv"));
  };
  std::vector<std::string> cyclone = law;
  cyclone.insert(cyclone.end(), {"--wall-s", "120"});
  const std::string on_cyclone = fly("cyclone", start_cyclone(kCycloneStub, cyclone, "cyclone_stub.log"));
  std::vector<std::string> stub = {EVTOL_STUB_EXE};
  stub.insert(stub.end(), law.begin(), law.end());
  stub.insert(stub.end(), {"--domain", std::to_string(test::test_domain()), "--wall-s", "120"});
  const std::string on_fast_dds = fly("stub", std::make_unique<test::Process>(stub, path("stub.log")));
  EXPECT_EQ(std::count(on_cyclone.begin(), on_cyclone.end(), '\n'), kHopFrames + 1);
  EXPECT_TRUE(on_cyclone == on_fast_dds) << "the hop on Cyclone and on Fast DDS differ\n"
                                         << test::read_file(path("cyclone_stub.log"));
  // On the gear again at the end: the CG at rest is 1.1 m above the ground (d = -1.1 m).
  const test::StateLogCsv log = test::read_state_log_csv(path("state_cyclone.csv"));
  ASSERT_FALSE(log.rows.empty());
  EXPECT_EQ(log.rows.back()[log.col("wow")], 1.0);
  double highest = 0.0;
  for (const auto& r : log.rows) highest = std::max(highest, -r[log.col("d_m")]);
  EXPECT_GT(highest, 8.0) << "the hop climbs to 10 m";
}

}  // namespace
}  // namespace evtol
