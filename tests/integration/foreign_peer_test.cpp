// Peers we did not write, as the sim meets them on a shared domain.
// MalformedSamples: no sample can crash the sim. A peer on the domain writes ActuatorCommand payloads that are
// not the contract's (an extra field, a truncated sample, garbage, a bool that is not 0 or
// 1, XCDR2's encapsulation, a lone header) and then good commands, all from a raw writer
// registered under the contract's type name. The sim must refuse each bad one without
// throwing (idl/sample_guard.h), count it in SimStatus.rejected_samples, and go on to run
// the frames the good commands answer. Commands that read but cannot be right (a NaN, a
// sequence of the wrong length) are refused with the field named (rejected_commands); one
// for another vehicle is not this sim's, and one answering a frame far from the sim's (ahead
// of it, or older than the command timeout) is refused with the frames named, in lockstep and
// in realtime. Every refusal is put on its writer in SimStatus.rejections. Before the guard,
// the bool case terminated evtol_sim with fastcdr's BadParamException from Fast DDS's receive
// thread.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "idl/dds_context.h"
#include "support/latest_sample.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/state_log_csv.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace msg = evtol_msgs::msg;
namespace fs = std::filesystem;

// Bytes as the payload, under another type's name: what a peer with another idea of the type
// puts on the wire. Keyed like the contract's types (vehicle_id 1: the key hash is the key's
// big-endian CDR, zero-padded to 16 bytes, RTPS 2.3 9.6.3.8).
struct RawSample {
  std::vector<unsigned char> bytes;
};

class RawType : public TopicDataType {
 public:
  explicit RawType(const char* name) {
    setName(name);
    m_typeSize = 4096;
    m_isGetKeyDefined = true;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& b = static_cast<RawSample*>(data)->bytes;
    if (b.size() > payload->max_size) return false;
    std::memcpy(payload->data, b.data(), b.size());
    payload->length = static_cast<std::uint32_t>(b.size());
    return true;
  }
  bool deserialize(SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, InstanceHandle_t* handle, bool) override {
    std::memset(handle->value, 0, 16);
    handle->value[3] = 1;  // vehicle_id 1, big endian
    return true;
  }
};

std::vector<unsigned char> serialized(msg::ActuatorCommand c) {
  msg::ActuatorCommandPubSubType t;
  SerializedPayload_t p(4096);
  EXPECT_TRUE(t.serialize(&c, &p));
  return {p.data, p.data + p.length};
}

msg::ActuatorCommand command(std::uint64_t frame, bool armed) {
  msg::ActuatorCommand c;
  c.vehicle_id(1);
  c.answers_frame(frame);
  c.rotor_speed_radps(std::vector<double>(6, 100.0));
  c.rotor_collective_rad(std::vector<double>(6, 0.0));
  c.tilt_rad(std::vector<double>(6, 0.0));
  c.surface_deflection_rad(std::vector<double>(4, 0.0));
  c.armed(armed);
  c.controller("raw_peer");
  return c;
}

using test::Latest;

std::string write_scenario(const fs::path& dir, double command_timeout_s = 30.0) {
  const std::string scenario = (dir / "scenario.yaml").string();
  std::ofstream f(scenario);
  f << "scenario:\n  name: foreign\n  vehicle_id: 1\n"
    << "  aircraft: " << kSource << "/config/aircraft/paper_evtol.yaml\n"
    << "  sensors: " << kSource << "/config/sensors/hil_default.yaml\n"
    << "  seed: 7\n  origin: {latitude_deg: 48.1, longitude_deg: 11.6, altitude_msl_m: 520}\n"
    << "  initial: {kind: ground, heading_deg: 0, rotor_speed_radps: 100, collective_deg: 0}\n"
    << "  wind_ned_mps: [0, 0, 0]\n  temperature_offset_k: 0\n"
    << "  timing: {mode: lockstep, frame_s: 0.02, steps_per_frame: 4}\n"
    << "  lockstep: {command_timeout_s: " << command_timeout_s << ", timeout_policy: hold_last}\n"
    << "  no_controller: hold\n  status_period_frames: 1\n";
  return scenario;
}

bool until(const std::function<bool()>& pred, double s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(MalformedSamples, AreRefusedCountedAndTheSimFliesOn) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_malformed_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string scenario = write_scenario(dir);
  test::Process sim({EVTOL_SIM_EXE, "--scenario", scenario, "--domain", std::to_string(test::test_domain()),
                     "--frames", "4"},
                    (dir / "sim.log").string());

  dds::Participant p(dds::default_profiles_file(), test::test_domain(), "raw_peer");
  TypeSupport raw(new RawType(msg::ActuatorCommandPubSubType().getName()));
  ASSERT_EQ(raw.register_type(p.get()), ReturnCode_t::RETCODE_OK);
  Topic* topic = p.get()->create_topic(dds::kActuatorsTopic, raw.get_type_name(), TOPIC_QOS_DEFAULT);
  ASSERT_NE(topic, nullptr);
  DataWriter* w = p.writer(topic, dds::kActuatorsWriter);
  Latest<msg::SensorSample> sensors;
  Latest<msg::SimStatus> status;
  p.reader(p.topic<msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsReader, &sensors);
  p.reader(p.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);

  // The sim holds frame 0 (a writer is not a controller until it has commanded this
  // vehicle) and publishes it; the raw writer is matched.
  ASSERT_TRUE(until([&] {
    PublicationMatchedStatus m;
    w->get_publication_matched_status(m);
    return m.current_count > 0 && sensors.last();
  }, 30.0)) << sim.log();

  const std::vector<unsigned char> good = serialized(command(0, true));
  std::vector<std::vector<unsigned char>> bad;
  {
    std::vector<unsigned char> extra = good;  // one extra double after the type's end
    extra.insert(extra.end(), 8, 0x40);
    bad.push_back(extra);
    bad.emplace_back(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.size() / 2));  // truncated
    std::vector<unsigned char> garbage = {0x00, 0x01, 0x00, 0x00};
    garbage.insert(garbage.end(), 64, 0xFF);  // every sequence length 0xFFFFFFFF
    bad.push_back(garbage);
    // armed is the only byte where the armed and the disarmed command differ: make it 7.
    const std::vector<unsigned char> off = serialized(command(0, false));
    std::vector<unsigned char> bool7 = good;
    for (std::size_t i = 0; i < good.size(); ++i) {
      if (good[i] != off[i]) bool7[i] = 7;
    }
    bad.push_back(bool7);
    std::vector<unsigned char> xcdr2 = good;
    xcdr2[1] = 0x07;  // PLAIN_CDR2_LE (DDS-XTypes 1.3, 7.6.3.1.2)
    bad.push_back(xcdr2);
    bad.push_back({0x00, 0x01});  // a lone, short header
  }
  for (auto& b : bad) {
    RawSample s{b};
    ASSERT_TRUE(w->write(&s));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(sensors.last()->frame(), 0u) << "no bad sample may answer a frame";
  ASSERT_TRUE(status.last());
  EXPECT_EQ(status.last()->run_state(), msg::RUN_STATE_HOLDING) << "a writer of garbage is no controller";

  // Commands that read but cannot be right answer frames 0 and 1: refused with the field
  // named, the frame runs on the last good controls (the scenario's initial ones). Another
  // vehicle's command is not this sim's: frame 2 waits for its own. Good commands answer
  // frames 2 and 3, and the sim ends (--frames 4).
  for (std::uint64_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(until([&] { auto s = sensors.last(); return s && s->frame() == k; }, 20.0)) << sim.log();
    msg::ActuatorCommand c = command(k, true);
    if (k == 0) c.rotor_speed_radps()[2] = std::nan("");
    if (k == 1) c.rotor_collective_rad().pop_back();
    if (k == 2) {
      msg::ActuatorCommand other = c;
      other.vehicle_id(2);
      RawSample s{serialized(other)};
      ASSERT_TRUE(w->write(&s));
      // Far from frame 2: a frame not yet published, and (the window is the scenario's 30 s
      // timeout: 1500 frames) none older is possible this early, so only the future one.
      RawSample ahead{serialized(command(2 + 1000000000ull, true))};
      ASSERT_TRUE(w->write(&ahead));
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      EXPECT_EQ(sensors.last()->frame(), 2u) << "vehicle 2's or a future frame's command answered frame 2";
    }
    RawSample s{serialized(c)};
    ASSERT_TRUE(w->write(&s));
  }
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  // The final status counts every refusal (a lockstep sim publishes status between frames).
  ASSERT_TRUE(until([&] { auto s = status.last(); return s && s->run_state() == msg::RUN_STATE_STOPPED; }, 10.0));
  EXPECT_EQ(status.last()->rejected_samples(), bad.size()) << status.last()->last_rejection();
  EXPECT_EQ(status.last()->rejected_commands(), 3u);
  EXPECT_EQ(status.last()->last_rejection(),
            "rejected command from 'raw_peer': ActuatorCommand.answers_frame 1000000002 is ahead of the sim's frame 2 "
            "(it answers no frame the sim has published)");
  // Per writer: every refusal, undeserializable or wrong, is raw_peer's.
  const msg::SimStatus final_status = *status.last();
  ASSERT_EQ(final_status.rejections().size(), 1u);
  const msg::RejectionCount& r = final_status.rejections()[0];
  EXPECT_EQ(r.topic(), dds::kActuatorsTopic);
  EXPECT_EQ(r.writer(), "raw_peer");
  EXPECT_EQ(r.count(), bad.size() + 3);
  EXPECT_EQ(r.last_reason(), "ActuatorCommand.answers_frame 1000000002 is ahead of the sim's frame 2 (it answers no "
                             "frame the sim has published)");
  EXPECT_EQ(status.last()->frame(), 4u);
  const std::string log = sim.log();
  EXPECT_NE(log.find("rt/evtol/actuators: sample refused"), std::string::npos) << log;
  EXPECT_NE(log.find("rejected command from 'raw_peer': ActuatorCommand.rotor_speed_radps[2] is not finite"),
            std::string::npos) << log;
  EXPECT_EQ(log.find("terminate called"), std::string::npos) << log;
  fs::remove_all(dir);
}

// Issue 21's reproduction: an echo controller commanding 600 rad/s (finite, non-negative, 3.8
// times the aircraft's 157 rad/s) once drove the sim into NaN and a SIGSEGV inside the tip-loss
// factor, the state log ending in a partial row. Every such command is now refused whole against
// the aircraft file's command_limits, named and counted; the frame it answered runs on the last
// good controls (as for any wrong command), and the sim ends its run cleanly with a complete log.
TEST(MalformedSamples, FiniteCommandsBeyondTheAircraftsLimitsAreRefusedAndTheRunEndsCleanly) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_limits_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string log_csv = (dir / "s.csv").string();
  test::Process sim({EVTOL_SIM_EXE, "--scenario", write_scenario(dir, 0.05), "--domain",
                     std::to_string(test::test_domain()), "--frames", "20", "--state-log", log_csv},
                    (dir / "sim.log").string());
  test::Process echo({EVTOL_ECHO_EXE, "--aircraft", kSource + "/config/aircraft/paper_evtol.yaml", "--domain",
                      std::to_string(test::test_domain()), "--rotor-speed", "600", "--collective-deg", "9.7",
                      "--wall-s", "60"},
                     (dir / "echo.log").string());
  EXPECT_EQ(sim.wait(60.0), 0) << sim.log();
  const std::string log = sim.log();
  EXPECT_NE(log.find("rejected command from 'echo_controller': ActuatorCommand.rotor_speed_radps[0] = 600 outside "
                     "0..157, the aircraft file's command_limits.rotor_speed_radps"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("frames run 20"), std::string::npos) << log;
  // The log is whole: a header and a row for each of the 20 frames run, each with the header's columns.
  std::ifstream in(log_csv);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  while (std::getline(in, row)) {
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, 20);
  fs::remove_all(dir);
}

// The divergence guard (sim_core/sim/divergence_guard.h) end to end: the paper aircraft with
// its inertia cut to 20 kg m^2 (200 times too small) is numerically unstable at RK4's 5 ms,
// and a minute of frames on the echo controller's constant commands runs away. The sim stops
// at the step that diverged, names the state and value, exits 4, and its state log holds
// every frame before it whole.
TEST(DivergenceGuard, ARunawayStateStopsTheSimWithExit4AndACompleteLog) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_diverge_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ifstream paper(kSource + "/config/aircraft/paper_evtol.yaml");
  std::string text((std::istreambuf_iterator<char>(paper)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = text.find("../")) != std::string::npos;) text.replace(at, 3, kSource + "/config/");
  const std::string inertia = "inertia_kgm2: {xx: 4100.0, yy: 7000.0, zz: 10500.0, xz: 0.0}";
  ASSERT_NE(text.find(inertia), std::string::npos);
  text.replace(text.find(inertia), inertia.size(), "inertia_kgm2: {xx: 20.0, yy: 20.0, zz: 20.0, xz: 0.0}");
  const std::string aircraft = (dir / "soft.yaml").string();
  std::ofstream(aircraft) << text;
  std::string scenario_text;
  {
    std::ifstream f(write_scenario(dir, 1.0));
    scenario_text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  const std::string paper_file = kSource + "/config/aircraft/paper_evtol.yaml";
  scenario_text.replace(scenario_text.find(paper_file), paper_file.size(), aircraft);
  const std::string hover = "initial: {kind: ground, heading_deg: 0, rotor_speed_radps: 100, collective_deg: 0}";
  scenario_text.replace(scenario_text.find(hover), hover.size(),
                        "initial: {kind: trim, airspeed_mps: 0, altitude_m: 100, heading_deg: 0, rotor_speed_radps: 100}");
  const std::string scenario = (dir / "soft_scenario.yaml").string();
  std::ofstream(scenario) << scenario_text;

  const std::string log_csv = (dir / "s.csv").string();
  test::Process sim({EVTOL_SIM_EXE, "--scenario", scenario, "--domain", std::to_string(test::test_domain()), "--frames",
                     "3000", "--state-log", log_csv},
                    (dir / "sim.log").string());
  test::Process echo({EVTOL_ECHO_EXE, "--aircraft", aircraft, "--domain", std::to_string(test::test_domain()),
                      "--collective-deg", "9.7", "--wall-s", "60"},
                     (dir / "echo.log").string());
  EXPECT_EQ(sim.wait(60.0), 4) << sim.log();
  const std::string log = sim.log();
  const auto at = log.find("the physics diverged in frame ");
  ASSERT_NE(at, std::string::npos) << log;
  const unsigned long frame = std::stoul(log.substr(at + 30));
  EXPECT_GT(frame, 0u) << log;
  // The state and value are named, and the controls being flown.
  EXPECT_TRUE(log.find("above 50 rad/s", at) != std::string::npos || log.find("above 500 m/s", at) != std::string::npos ||
              log.find("is nan", at) != std::string::npos)
      << log;
  EXPECT_NE(log.find("controls speed [100 100 100 100 100 100] rad/s", at), std::string::npos) << log;
  EXPECT_EQ(log.find("terminate called"), std::string::npos) << log;
  std::ifstream in(log_csv);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  const auto columns = std::count(header.begin(), header.end(), ',');
  unsigned long rows = 0;
  while (std::getline(in, row)) {
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns) << "row " << rows;
    EXPECT_EQ(row.find("nan"), std::string::npos) << "row " << rows << " holds a diverged value";
    ++rows;
  }
  EXPECT_EQ(rows, frame) << "a row for each frame before the one that diverged";
  fs::remove_all(dir);
}

// Realtime applies the newest command at each step; one that answers a frame the sim has not
// published (frame + 1e9) or one older than the command timeout (1 s: 50 frames) is refused
// with the frames named, never applied, and does not count as heard: a writer that sends only
// such commands meets the timeout policy.
TEST(MalformedSamples, RealtimeRefusesCommandsForFramesFarFromItsOwn) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_far_" + std::to_string(getpid()));
  fs::create_directories(dir);
  test::Process sim({EVTOL_SIM_EXE, "--scenario", write_scenario(dir, 1.0), "--mode", "realtime", "--domain",
                     std::to_string(test::test_domain()), "--state-log", (dir / "state.csv").string(), "--wall-s",
                     "60"},
                    (dir / "sim.log").string());
  dds::Participant p(dds::default_profiles_file(), test::test_domain(), "far_peer");
  DataWriter* w = p.writer(p.topic<msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic), dds::kActuatorsWriter);
  Latest<msg::SensorSample> sensors;
  Latest<msg::SimStatus> status;
  p.reader(p.topic<msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsReader, &sensors);
  p.reader(p.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  ASSERT_TRUE(until([&] { return sensors.last().has_value(); }, 30.0)) << sim.log();
  // One good command (collective 0) starts the run; then 1.5 s of commands ahead of the
  // sim, then 1.5 s of stale ones, all with 5 deg collective.
  msg::ActuatorCommand good = command(sensors.last()->frame(), true);
  ASSERT_TRUE(w->write(&good));
  ASSERT_TRUE(until([&] { auto s = status.last(); return s && s->run_state() == msg::RUN_STATE_RUNNING; }, 20.0))
      << sim.log();
  const auto send_for = [&](double seconds, const std::function<std::uint64_t(std::uint64_t)>& answers) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      msg::ActuatorCommand c = command(answers(sensors.last()->frame()), true);
      c.rotor_collective_rad(std::vector<double>(6, 5.0 * M_PI / 180.0));
      EXPECT_TRUE(w->write(&c));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  send_for(1.5, [](std::uint64_t k) { return k + 1000000000ull; });
  ASSERT_TRUE(until([&] { return sensors.last()->frame() > 60; }, 20.0));
  send_for(1.5, [](std::uint64_t k) { return k - 55; });
  ASSERT_TRUE(until([&] {
    auto s = status.last();
    return s && s->on_fallback() && !s->rejections().empty() &&
           s->rejections()[0].last_reason().find("frames behind") != std::string::npos;
  }, 10.0)) << sim.log();
  const msg::SimStatus last = *status.last();
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  EXPECT_GE(last.rejected_commands(), 100u) << "about 150 commands in 3 s";
  ASSERT_EQ(last.rejections().size(), 1u);
  EXPECT_EQ(last.rejections()[0].writer(), "far_peer");
  EXPECT_EQ(last.rejections()[0].count(), last.rejected_commands());
  // 55 frames behind when sent, a frame or two more when applied.
  EXPECT_NE(last.rejections()[0].last_reason().find("frames behind the sim's frame"), std::string::npos)
      << last.rejections()[0].last_reason();
  const std::string log = sim.log();
  EXPECT_NE(log.find("rejected command from 'raw_peer': ActuatorCommand.answers_frame 1000000"), std::string::npos)
      << log;
  EXPECT_NE(log.find("realtime: command timeout, holding the last command"), std::string::npos) << log;
  // No refused command was applied: every row of the state log flies collective 0.
  const auto rows = test::read_state_log_csv((dir / "state.csv").string());
  ASSERT_GT(rows.rows.size(), 100u);
  for (const auto& r : rows.rows) ASSERT_EQ(r[rows.col("coll0_cmd_rad")], 0.0) << "frame " << r[0];
  fs::remove_all(dir);
}

// A controller whose writer cannot match (Cyclone DDS's default writer offers an infinite
// deadline and liveliness lease; the sim's reader asks for 250 ms and 1 s) is named in the log and in SimStatus,
// where DDS alone would leave both sides silently unmatched.
TEST(ForeignPeers, AWriterThatCannotMatchIsNamedWithTheReason) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_qos_" + std::to_string(getpid()));
  fs::create_directories(dir);
  test::Process sim({EVTOL_SIM_EXE, "--scenario", write_scenario(dir), "--domain", std::to_string(test::test_domain()),
                     "--wall-s", "30"},
                    (dir / "sim.log").string());
  dds::Participant p(dds::default_profiles_file(), test::test_domain(), "default_qos_controller");
  Latest<msg::SimStatus> status;
  p.reader(p.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;  // the vendor default: AUTOMATIC, infinite lease
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataWriter* w = p.get()->create_publisher(PUBLISHER_QOS_DEFAULT)
                      ->create_datawriter(p.topic<msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic), q);
  ASSERT_NE(w, nullptr);
  const std::string want =
      "default_qos_controller: rt/evtol/actuators: deadline infinite, needs 0.250 s or shorter; liveliness lease "
      "infinite, needs 1.000 s or shorter; ownership SHARED, needs EXCLUSIVE";
  EXPECT_TRUE(until([&] {
    auto s = status.last();
    return s && std::find(s->qos_mismatches().begin(), s->qos_mismatches().end(), want) != s->qos_mismatches().end();
  }, 20.0)) << (status.last() && !status.last()->qos_mismatches().empty() ? status.last()->qos_mismatches()[0] : "none")
            << "\n" << sim.log();
  EXPECT_EQ(status.last()->controllers(), 0u) << "it cannot control the sim";
  EXPECT_NE(sim.log().find("peer writer cannot match: " + want), std::string::npos) << sim.log();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evtol
