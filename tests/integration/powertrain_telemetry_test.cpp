// The powertrain's telemetry on rt/evtol/powertrain (idl/powertrain_state.idl), judged by
// what crosses the wire: evtol_sim flies paper_ground in lockstep with the echo controller
// (tests/tools) answering, a reader in this test takes every PowertrainState, and the sim's
// state log (sim_core/sim/state_log.h, 17 significant digits) says what each frame's values
// were. An aircraft without a powertrain has no such writer.

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/powertrain_statePubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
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
using Clock = std::chrono::steady_clock;

constexpr int kFrames = 100;  // 2 s of the paper aircraft on its gear, rotors at 100 rad/s

// Every valid sample of one topic, and how many writers are matched.
template <class T>
class TopicCollector : public DataReaderListener {
 public:
  void on_data_available(DataReader* r) override {
    T s;
    SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m_);
      items_.push_back(s);
    }
  }
  void on_subscription_matched(DataReader*, const SubscriptionMatchedStatus& s) override {
    writers_.store(s.current_count);
  }
  std::vector<T> items() {
    std::lock_guard<std::mutex> lock(m_);
    return items_;
  }
  int writers() const { return writers_.load(); }
  bool wait_samples(std::size_t n, double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (items().size() < n && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return items().size() >= n;
  }
  bool wait_writers(int n, double timeout_s) const {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (writers() < n && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return writers() >= n;
  }

 private:
  std::mutex m_;
  std::vector<T> items_;
  std::atomic<int> writers_{0};
};

// The test's participant: reads the powertrain and the state topics, with a deeper history
// than the profiles' keep-last 1 (as evtol_record's), so a listener that is late on a loaded
// machine does not lose a sample the wire delivered.
struct PowertrainProbe {
  TopicCollector<msg::PowertrainState> powertrain;
  TopicCollector<msg::VehicleState> state;
  dds::Participant p{dds::default_profiles_file(), test::test_domain(), "powertrain_probe"};
  PowertrainProbe() {
    const auto deep = [](DataReaderQos& q) { q.history().depth = 256; };
    p.reader(p.topic<msg::PowertrainStatePubSubType>(dds::kPowertrainTopic), dds::kPowertrainReader, &powertrain,
             deep);
    p.reader(p.topic<msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateReader, &state, deep);
  }
};

class PowertrainTelemetry : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("evtol_pt_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::unique_ptr<test::Process> start_sim(const std::string& scenario, const std::string& state_log) {
    return std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_SIM_EXE, "--scenario", scenario, "--mode", "lockstep", "--domain",
                                 std::to_string(test::test_domain()), "--frames", std::to_string(kFrames),
                                 "--state-log", state_log},
        path("sim.log"));
  }
  std::unique_ptr<test::Process> start_echo(const std::string& aircraft) {
    return std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_ECHO_EXE, "--aircraft", aircraft, "--domain",
                                 std::to_string(test::test_domain()), "--name", "echo_controller", "--wall-s", "60"},
        path("echo.log"));
  }

  fs::path dir_;
};

TEST_F(PowertrainTelemetry, EveryFrameArrivesWithTheStateLogsValuesToTheBit) {
  PowertrainProbe probe;
  auto sim = start_sim(kSource + "/config/scenarios/paper_ground.yaml", path("state.csv"));
  // The sim holds frame 0, published each frame period, until a controller answers. The echo
  // starts once frame 0 has reached this reader: then the sim's writer has matched it (a
  // best-effort writer sends only to the readers it has matched), and every frame is sent here.
  ASSERT_TRUE(probe.powertrain.wait_samples(1, 20.0)) << sim->log();
  auto echo = start_echo(kSource + "/config/aircraft/paper_evtol.yaml");
  ASSERT_EQ(sim->wait(60.0), 0) << sim->log() << echo->log();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last frame's sample in flight
  echo->signal(SIGTERM);
  echo->wait(10.0);

  const test::StateLogCsv log = test::read_state_log_csv(path("state.csv"));
  ASSERT_EQ(log.rows.size(), static_cast<std::size_t>(kFrames));
  const std::size_t frame = log.col("frame"), bus_v = log.col("bus_v"), pack_a = log.col("pack_a"),
                    pack_w = log.col("pack_power_w"), soc = log.col("soc"), energy = log.col("energy_j");
  constexpr std::size_t kRotors = 6;  // config/aircraft/paper_evtol.yaml
  struct RotorColumns {
    std::size_t speed, current, torque, bus_power;
  };
  std::vector<RotorColumns> rotor;
  for (std::size_t i = 0; i < kRotors; ++i) {
    const std::string n = std::to_string(i);
    rotor.push_back({log.col("speed" + n + "_radps"), log.col("current" + n + "_a"), log.col("torque" + n + "_nm"),
                     log.col("bus_power" + n + "_w")});
  }

  // The sim publishes frames 0..kFrames-1. The log's row k is the state after frame k-1's
  // steps, which the sim publishes as frame k (frame 0, the initial condition, has no row);
  // the log prints 17 significant digits, so a double read back from it is the same double.
  std::map<unsigned long long, msg::PowertrainState> first;  // frame 0 went out more than once
  for (const auto& s : probe.powertrain.items()) first.emplace(s.frame(), s);
  int compared = 0;
  for (const auto& [k, s] : first) {
    ASSERT_LT(k, static_cast<unsigned long long>(kFrames));
    EXPECT_EQ(s.vehicle_id(), 1u);
    EXPECT_EQ(s.sim_time_ns(), static_cast<long long>(k) * 20000000LL) << "frame " << k;
    ASSERT_EQ(s.rotor_speed_radps().size(), kRotors) << "frame " << k;
    ASSERT_EQ(s.motor_current_a().size(), kRotors);
    ASSERT_EQ(s.rotor_torque_nm().size(), kRotors);
    ASSERT_EQ(s.shaft_power_w().size(), kRotors);
    ASSERT_EQ(s.bus_power_w().size(), kRotors);
    if (k == 0) {
      // The initial condition: no energy delivered yet (Powertrain::initial_state).
      EXPECT_EQ(s.energy_delivered_j(), 0.0);
      continue;
    }
    const auto& want = log.rows[static_cast<std::size_t>(k - 1)];
    ASSERT_EQ(want[frame], static_cast<double>(k));
    EXPECT_EQ(s.bus_voltage_v(), want[bus_v]) << "frame " << k;
    EXPECT_EQ(s.state_of_charge(), want[soc]) << "frame " << k;
    EXPECT_EQ(s.energy_delivered_j(), want[energy]) << "frame " << k;
    EXPECT_EQ(s.pack_current_a(), want[pack_a]) << "frame " << k;
    EXPECT_EQ(s.pack_power_w(), want[pack_w]) << "frame " << k;
    for (std::size_t i = 0; i < kRotors; ++i) {
      EXPECT_EQ(s.rotor_speed_radps()[i], want[rotor[i].speed]) << "rotor " << i << " frame " << k;
      EXPECT_EQ(s.motor_current_a()[i], want[rotor[i].current]) << "rotor " << i << " frame " << k;
      EXPECT_EQ(s.rotor_torque_nm()[i], want[rotor[i].torque]) << "rotor " << i << " frame " << k;
      EXPECT_EQ(s.bus_power_w()[i], want[rotor[i].bus_power]) << "rotor " << i << " frame " << k;
    }
    EXPECT_FALSE(s.pack_limited()) << "idling on the gear is far inside the pack's limits, frame " << k;
    ++compared;
  }
  // Best effort on loopback: a datagram may be dropped on a loaded machine, not 1 in 100.
  std::string missing;
  for (int k = 0; k < kFrames; ++k) {
    if (!first.count(static_cast<unsigned long long>(k))) missing += " " + std::to_string(k);
  }
  EXPECT_GE(first.size(), static_cast<std::size_t>(kFrames * 99 / 100)) << "frames missing:" << missing;
  EXPECT_GE(compared, kFrames * 99 / 100 - 1);
  // The idling rotors draw from the pack: energy was delivered by the last frame.
  EXPECT_GT(log.rows.back()[energy], 0.0);
}

TEST_F(PowertrainTelemetry, AnAircraftWithoutAPowertrainHasNoPowertrainWriter) {
  // paper_ground with the quad tilt-rotor, whose aircraft file has no powertrain section.
  std::string scenario;
  {
    std::ifstream f(kSource + "/config/scenarios/paper_ground.yaml");
    scenario.assign(std::istreambuf_iterator<char>(f), {});
  }
  const std::string aircraft = "aircraft: ../aircraft/paper_evtol.yaml";
  const std::string sensors = "sensors: ../sensors/hil_default.yaml";
  ASSERT_NE(scenario.find(aircraft), std::string::npos);
  ASSERT_NE(scenario.find(sensors), std::string::npos);
  scenario.replace(scenario.find(aircraft), aircraft.size(),
                   "aircraft: " + kSource + "/config/aircraft/quad_tiltrotor.yaml");
  scenario.replace(scenario.find(sensors), sensors.size(), "sensors: " + kSource + "/config/sensors/hil_default.yaml");
  std::ofstream(path("quad_ground.yaml")) << scenario;

  PowertrainProbe probe;
  auto sim = start_sim(path("quad_ground.yaml"), path("state.csv"));
  ASSERT_TRUE(probe.state.wait_samples(1, 20.0)) << sim->log();
  auto echo = start_echo(kSource + "/config/aircraft/quad_tiltrotor.yaml");
  ASSERT_EQ(sim->wait(60.0), 0) << sim->log() << echo->log();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  echo->signal(SIGTERM);
  echo->wait(10.0);
  // The sim flew its frames and this participant has all of the sim's endpoints (its state
  // arrived): there is no powertrain writer among them.
  const auto states = probe.state.items();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().frame(), static_cast<unsigned long long>(kFrames - 1));
  EXPECT_EQ(probe.powertrain.writers(), 0);
  EXPECT_TRUE(probe.powertrain.items().empty());
}

}  // namespace
}  // namespace evtol
