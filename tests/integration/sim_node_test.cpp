// evtol_sim as a process on loopback DDS, judged by what crosses the wire: a probe
// participant in this test reads the sim's topics (and sends SimControl), the echo
// controller (tests/tools) answers the sensor samples. Each test runs in its own
// process (gtest_discover_tests) and uses its own DDS domain, so tests can run in
// parallel without hearing each other.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kAircraft = kSource + "/config/aircraft/paper_evtol.yaml";

using test::test_domain;

template <class T>
class Collector : public DataReaderListener {
 public:
  struct Item {
    T sample;
    Clock::time_point at;
  };
  void on_data_available(DataReader* r) override {
    T s;
    SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m_);
      items_.push_back({s, Clock::now()});
    }
  }
  std::vector<Item> items() {
    std::lock_guard<std::mutex> lock(m_);
    return items_;
  }
  std::optional<T> last() {
    std::lock_guard<std::mutex> lock(m_);
    if (items_.empty()) return std::nullopt;
    return items_.back().sample;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(m_);
    items_.clear();
  }

 private:
  std::mutex m_;
  std::vector<Item> items_;
};

// The test's own participant: reads sensors, state and status, writes SimControl.
struct Probe {
  Collector<msg::SensorSample> sensors;
  Collector<msg::VehicleState> state;
  Collector<msg::SimStatus> status;
  dds::Participant p{dds::default_profiles_file(), test_domain(), "test_probe"};
  DataWriter* control = p.writer(p.topic<msg::SimControlPubSubType>(dds::kSimControlTopic), dds::kControlWriter);
  std::uint32_t request = 0;
  Probe() {
    p.reader(p.topic<msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsReader, &sensors);
    p.reader(p.topic<msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateReader, &state);
    p.reader(p.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  }
  void send(msg::SimCommand command, std::function<void(msg::SimControl&)> fill = {}) {
    msg::SimControl c;
    c.vehicle_id(1);
    c.request_id(++request);
    c.command(command);
    c.reset_trim_airspeed_mps(-1.0);
    if (fill) fill(c);
    control->write(&c);
  }
  // Waits until the latest status satisfies pred. On a time-out it says what it last saw.
  bool wait_status(std::function<bool(const msg::SimStatus&)> pred, double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      if (auto s = status.last(); s && pred(*s)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto s = status.last();
    std::cerr << "wait_status: timed out after " << timeout_s << " s; " << status.items().size()
              << " statuses received, the last: "
              << (s ? "run state " + std::to_string(static_cast<int>(s->run_state())) + " frame " +
                          std::to_string(s->frame()) + " '" + s->message() + "'"
                    : std::string("none"))
              << "\n";
    return false;
  }
};

struct ScenarioOptions {
  std::string initial = "{kind: ground, heading_deg: 0, rotor_speed_radps: 100, collective_deg: 0}";
  std::string mode = "lockstep";
  double timeout_s = 1.0;
  std::string policy = "hold_last";
  std::string no_controller = "hold";
};

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("evtol_it_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_scenario(const ScenarioOptions& o) {
    const std::string file = path("scenario.yaml");
    std::ofstream f(file);
    f << "scenario:\n"
         "  name: it\n  vehicle_id: 1\n"
      << "  aircraft: " << kAircraft << "\n"
      << "  sensors: " << kSource << "/config/sensors/hil_default.yaml\n"
      << "  seed: 7\n  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}\n"
      << "  initial: " << o.initial << "\n"
      << "  wind_ned_mps: [0, 0, 0]\n  temperature_offset_k: 0\n"
      << "  timing: {mode: " << o.mode << ", frame_s: 0.02, steps_per_frame: 4}\n"
      << "  lockstep: {command_timeout_s: " << o.timeout_s << ", timeout_policy: " << o.policy << "}\n"
      << "  no_controller: " << o.no_controller << "\n  status_period_frames: 5\n";
    return file;
  }

  std::unique_ptr<test::Process> start_sim(const std::string& scenario, std::vector<std::string> extra,
                                           const std::string& log = "sim.log") {
    std::vector<std::string> a = {EVTOL_SIM_EXE, "--scenario", scenario, "--domain", std::to_string(test_domain())};
    a.insert(a.end(), extra.begin(), extra.end());
    return std::make_unique<test::Process>(a, path(log));
  }

  std::unique_ptr<test::Process> start_echo(const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> a = {EVTOL_ECHO_EXE, "--aircraft", kAircraft, "--domain", std::to_string(test_domain()),
                                  "--name", name};
    a.insert(a.end(), extra.begin(), extra.end());
    return std::make_unique<test::Process>(a, path(name + ".log"));
  }

  fs::path dir_;
};

TEST_F(SimNodeTest, RealtimeSensorsStateAndStatusCrossTheWireAtTheFrameRate) {
  Probe probe;
  ScenarioOptions o;
  o.mode = "realtime";
  auto sim = start_sim(write_scenario(o), {"--wall-s", "6"});
  auto echo = start_echo("echo_controller", {"--wall-s", "8"});
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_RUNNING; }, 20.0))
      << sim->log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  probe.sensors.clear();
  probe.state.clear();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto sensors = probe.sensors.items();
  const auto state = probe.state.items();
  // 50 Hz for 2 s: 100 samples (a few lost or at the window edges are allowed).
  EXPECT_GE(sensors.size(), 90u);
  EXPECT_LE(sensors.size(), 102u);
  EXPECT_GE(state.size(), 90u);
  int gnss = 0;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const msg::SensorSample& s = sensors[i].sample;
    EXPECT_EQ(s.vehicle_id(), 1u);
    EXPECT_EQ(s.sim_time_ns(), static_cast<long long>(s.frame()) * 20000000LL);
    if (i > 0) {
      EXPECT_GT(s.frame(), sensors[i - 1].sample.frame());
    }
    EXPECT_TRUE(s.new_mask() & msg::SENSOR_IMU);
    // At rest on the gear: specific force (0, 0, -g) within the IMU noise and bias.
    EXPECT_NEAR(s.specific_force_body_mps2().z(), -9.80665, 0.15);
    EXPECT_NEAR(s.specific_force_body_mps2().x(), 0.0, 0.15);
    // The origin is 520 m MSL; the barometer's bias is 50 Pa (about 4 m) 1-sigma.
    EXPECT_NEAR(s.pressure_altitude_m(), 521.0, 20.0);
    if (s.new_mask() & msg::SENSOR_GNSS) {
      ++gnss;
      EXPECT_EQ(s.frame() % 5, 0u);  // 10 Hz
      EXPECT_EQ(s.gnss_fix_type(), 3);
      EXPECT_NEAR(s.latitude_deg(), 48.1, 1e-4);
      EXPECT_EQ(s.gnss_fix_time_ns(), s.sim_time_ns() - 100000000LL);  // 100 ms latency
    }
  }
  EXPECT_NEAR(gnss, 20, 3);
  // Frames come every 20 ms of wall time.
  const double span = std::chrono::duration<double>(sensors.back().at - sensors.front().at).count();
  const double frames = static_cast<double>(sensors.back().sample.frame() - sensors.front().sample.frame());
  EXPECT_NEAR(span / frames, 0.020, 0.002);
  const msg::VehicleState& v = state.back().sample;
  EXPECT_TRUE(v.weight_on_wheels());
  ASSERT_EQ(v.rotor_speed_radps().size(), 6u);
  EXPECT_NEAR(v.rotor_speed_radps()[0], 100.0, 0.05);  // its governor holds it
  // At rest: the gear and the idling rotors together carry the weight.
  EXPECT_NEAR(v.total().force_body_n().z(), -2000.0 * 9.80665, 20.0);
  EXPECT_LT(v.gear().force_body_n().z(), -0.8 * 2000.0 * 9.80665);
  EXPECT_NEAR(v.altitude_msl_m(), 520.0 + 1.1, 0.1);
  const auto status = probe.status.last();
  ASSERT_TRUE(status);
  EXPECT_EQ(status->mode(), msg::SIM_MODE_REALTIME);
  EXPECT_GE(status->controllers(), 1u);
  const auto& peers = status->peers();
  EXPECT_NE(std::find(peers.begin(), peers.end(), "echo_controller"), peers.end());
  EXPECT_NE(std::find(peers.begin(), peers.end(), "test_probe"), peers.end());
  const msg::PartTimes& c = status->compute_mean();
  EXPECT_GT(c.rotor_aero_ms(), 0.0);
  EXPECT_GT(c.lattice_ms(), 0.0);
  // Everything the sim does for a frame is counted: the steps, the truth, the sample, the
  // publishing (the log is off here).
  EXPECT_NEAR(c.steps_ms(), c.rotor_aero_ms() + c.interference_ms() + c.lattice_ms() + c.model_solution_ms(), 1e-9);
  EXPECT_GT(c.sensors_ms(), 0.0);
  EXPECT_GT(c.publish_ms(), 0.0);
  EXPECT_NEAR(c.frame_ms(), c.steps_ms() + c.truth_ms() + c.sensors_ms() + c.publish_ms() + c.log_ms(), 1e-9);
  EXPECT_EQ(sim->wait(10.0), 0) << sim->log();
}

TEST_F(SimNodeTest, LockstepRunsAreBitIdentical) {
  ScenarioOptions o;
  const std::string scenario = write_scenario(o);
  std::string logs[2];
  for (int run = 0; run < 2; ++run) {
    auto echo = start_echo("echo" + std::to_string(run), {"--collective-deg", "9.7", "--climb-to", "10"});
    auto sim = start_sim(scenario, {"--frames", "400", "--state-log", path("state" + std::to_string(run) + ".csv")},
                         "sim" + std::to_string(run) + ".log");
    ASSERT_EQ(sim->wait(60.0), 0) << sim->log();
    logs[run] = test::read_file(path("state" + std::to_string(run) + ".csv"));
    EXPECT_NE(sim->log().find("timeouts 0"), std::string::npos) << sim->log();
  }
  // 400 frames plus the header, and the aircraft really flew (the controller's
  // answers depend on the noisy sensors, so the noise seed is in the loop).
  EXPECT_EQ(std::count(logs[0].begin(), logs[0].end(), '\n'), 401);
  const std::string last = logs[0].substr(logs[0].rfind('\n', logs[0].size() - 2) + 1);
  std::vector<double> cols;
  std::stringstream ss(last);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(std::strtod(c.c_str(), nullptr));  // strtod: subnormals at rest
  EXPECT_LT(cols[4], -5.0) << "climbed above 5 m";  // d_m
  EXPECT_EQ(logs[0], logs[1]);
}

TEST_F(SimNodeTest, ControllerJoinsLateCrashesAndIsReplaced) {
  Probe probe;
  ScenarioOptions o;
  auto sim = start_sim(write_scenario(o), {"--frames", "300"});
  // No controller: the sim holds frame 0 and keeps publishing it.
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_HOLDING; }, 20.0))
      << sim->log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(probe.sensors.last());
  EXPECT_EQ(probe.sensors.last()->frame(), 0u);
  EXPECT_GE(probe.sensors.items().size(), 10u) << "frame 0 republished while holding";

  auto first = start_echo("first_controller", {"--exit-after", "100"});
  EXPECT_EQ(first->wait(20.0), 9) << first->log();  // it crashed on purpose
  // The sim stops advancing without its controller, and holds (after the timeout
  // policy has carried it at most a few frames, until liveliness is lost).
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_HOLDING; }, 20.0))
      << sim->log();
  // Of its 100 answers, the first go to frame 0, republished while the sim holds until it
  // has the controller's first command (a loaded machine: 15 copies seen), the rest each
  // answer a frame; the timeout policy may carry it a few frames more.
  const std::uint64_t held = probe.status.last()->frame();
  EXPECT_GE(held, 50u);
  EXPECT_LT(held, 300u);

  auto second = start_echo("second_controller", {});
  EXPECT_EQ(sim->wait(30.0), 0) << sim->log();
  EXPECT_NE(sim->log().find("peer joined: second_controller"), std::string::npos);
  const auto s = probe.status.last();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->run_state(), msg::RUN_STATE_STOPPED);
  EXPECT_EQ(s->frame(), 300u);
}

TEST_F(SimNodeTest, LockstepTimeoutPolicyStopEndsTheRun) {
  Probe probe;
  ScenarioOptions o;
  o.timeout_s = 0.3;
  o.policy = "stop";
  auto sim = start_sim(write_scenario(o), {"--frames", "1000"});
  // The probe first sees the sim (holding): the run then lasts about a second, which on a
  // loaded machine can be shorter than discovery.
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus&) { return true; }, 15.0)) << sim->log();
  auto echo = start_echo("silent", {"--silent-after", "50"});
  EXPECT_EQ(sim->wait(30.0), 3) << sim->log();
  // 50 frames answered (frame 0's republished copies count once).
  // The first silent frame waits one liveliness lease more for DDS's verdict (the echo stays
  // alive), and says what it received meanwhile.
  EXPECT_NE(sim->log().find("no command for frame"), std::string::npos) << sim->log();
  EXPECT_NE(sim->log().find("within 0.3 s and one liveliness lease more (the controller stays alive to DDS), nothing "
                            "received: stopping (timeout policy 'stop')"),
            std::string::npos)
      << sim->log();
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_STOPPED; }, 20.0));
  EXPECT_NEAR(static_cast<double>(probe.status.last()->frame()), 50.0, 2.0);
  EXPECT_NE(probe.status.last()->message().find("command timeout"), std::string::npos);
}

TEST_F(SimNodeTest, LockstepTimeoutPolicyHoldLastKeepsGoing) {
  Probe probe;
  ScenarioOptions o;
  o.timeout_s = 0.25;  // long enough that an answer on a loaded 2-core machine is not late
  o.policy = "hold_last";
  auto echo = start_echo("silent", {"--silent-after", "20"});
  auto sim = start_sim(write_scenario(o), {"--frames", "40"});
  EXPECT_EQ(sim->wait(30.0), 0) << sim->log();
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_STOPPED; }, 20.0));
  const auto s = probe.status.last();
  EXPECT_EQ(s->frame(), 40u);
  // Every frame after the last answered one (20 frames answered) timed out once.
  EXPECT_NEAR(static_cast<double>(s->timeouts()), 20.0, 1.0);
  EXPECT_EQ(s->missed_commands(), s->timeouts());
  EXPECT_TRUE(s->on_fallback());
  EXPECT_NE(sim->log().find("holding the last command"), std::string::npos);
}

TEST_F(SimNodeTest, SimControlPausesStepsInjectsFaultsAndResets) {
  Probe probe;
  ScenarioOptions o;
  auto echo = start_echo("echo_controller", {});
  auto sim = start_sim(write_scenario(o), {"--wall-s", "40"});
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.frame() > 50; }, 20.0)) << sim->log();
  probe.send(msg::SIM_COMMAND_PAUSE);
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_PAUSED; }, 20.0));
  const std::uint64_t paused = probe.status.last()->frame();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  probe.sensors.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(probe.sensors.last()->frame(), paused) << "no frame advances while paused";
  // Paused, the sim republishes the frame at the frame rate (20 in 0.4 s), not in a loop.
  EXPECT_LE(probe.sensors.items().size(), 30u);
  EXPECT_GE(probe.sensors.items().size(), 10u);
  probe.send(msg::SIM_COMMAND_STEP, [](msg::SimControl& c) { c.step_frames(5); });
  ASSERT_TRUE(probe.wait_status(
      [&](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_PAUSED && s.frame() == paused + 5; }, 20.0))
      << "frame " << probe.status.last()->frame() << " after stepping 5 from " << paused;
  probe.send(msg::SIM_COMMAND_INJECT_FAULT, [](msg::SimControl& c) {
    c.fault(msg::FAULT_ROTOR_FAILURE);
    c.fault_index(2);
  });
  probe.send(msg::SIM_COMMAND_RESUME);
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return !s.active_faults().empty(); }, 20.0));
  EXPECT_NE(probe.status.last()->active_faults()[0].find("rotor_failure"), std::string::npos);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto v = probe.state.last();
  ASSERT_TRUE(v);
  EXPECT_EQ(v->rotor_speed_radps()[2], 0.0);
  EXPECT_NEAR(v->rotor_thrust_n()[2], 0.0, 1.0);  // a stopped rotor: only what the slow air does to it
  EXPECT_NEAR(v->rotor_speed_radps()[1], 100.0, 0.05);  // its governor holds it
  // The air at run time: a 6 m/s wind reaches the state's airspeed within a few frames.
  const double still_airspeed = v->true_airspeed_mps();
  probe.send(msg::SIM_COMMAND_SET_WIND, [](msg::SimControl& c) {
    c.wind_speed_mps(6.0);
    c.wind_from_deg(90.0);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto windy = probe.state.last();
  ASSERT_TRUE(windy);
  EXPECT_GT(std::abs(windy->true_airspeed_mps() - still_airspeed), 3.0)
      << still_airspeed << " m/s in still air, " << windy->true_airspeed_mps() << " in the wind";
  probe.send(msg::SIM_COMMAND_RESET);
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.frame() < 20; }, 20.0));
  probe.send(msg::SIM_COMMAND_STOP);
  EXPECT_EQ(sim->wait(10.0), 0) << sim->log();
}

TEST_F(SimNodeTest, SigtermShutsDownCleanlyAndFlushesTheLog) {
  Probe probe;
  ScenarioOptions o;
  o.mode = "realtime";
  auto echo = start_echo("echo_controller", {});
  auto sim = start_sim(write_scenario(o), {"--state-log", path("state.csv")});
  ASSERT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.frame() > 25; }, 20.0)) << sim->log();
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait(5.0), 0) << sim->log();
  const std::string log = test::read_file(path("state.csv"));
  EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 25);
  EXPECT_TRUE(probe.wait_status([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_STOPPED; }, 20.0));
}

TEST_F(SimNodeTest, FreeRunsOnItsInitialControlsUntilAControllerComes) {
  // no_controller: free_run: frames advance at the frame rate with nobody answering.
  Probe probe;
  ScenarioOptions o;
  o.no_controller = "free_run";
  auto sim = start_sim(write_scenario(o), {"--frames", "60"});
  EXPECT_EQ(sim->wait(20.0), 0) << sim->log();
  EXPECT_NE(sim->log().find("free run on the initial controls"), std::string::npos) << sim->log();
  ASSERT_TRUE(probe.sensors.last());
  EXPECT_GE(probe.sensors.last()->frame(), 50u);
}

TEST_F(SimNodeTest, BadScenarioIsReportedWithFileAndKey) {
  const std::string file = path("bad.yaml");
  std::ofstream(file) << "scenario:\n  name: x\n  vehicle_id: 0\n";
  auto sim = start_sim(file, {});
  EXPECT_EQ(sim->wait(20.0), 1);
  EXPECT_NE(sim->log().find("bad.yaml: scenario.vehicle_id: must be >= 1"), std::string::npos) << sim->log();
}

}  // namespace
}  // namespace evtol
