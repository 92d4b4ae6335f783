// Controllers that come and go. Two controllers of one vehicle: a primary and a standby evtol_stub fly the hover hop with
// exclusive ownership of the command topic (strengths 20 and 10). The sim applies only the
// primary's commands; when the primary dies in the air (SIGKILL, no goodbye), it misses the
// command topic's deadline, the standby owns the topic within it and the hop lands. Judged by what the sim reports: the
// owner in SimStatus before and after, the owner changes in its log, and the state log.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "idl/dds_context.h"
#include "support/latest_sample.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
namespace fs = std::filesystem;

std::unique_ptr<test::Process> stub(const fs::path& dir, const std::string& name, int strength) {
  return std::make_unique<test::Process>(
      std::vector<std::string>{EVTOL_STUB_EXE, "--controller", kSource + "/config/controllers/paper_evtol_stub.yaml",
                               "--mission", kSource + "/config/missions/hover_hop.yaml", "--domain",
                               std::to_string(test::test_domain()), "--name", name, "--ownership-strength",
                               std::to_string(strength), "--wall-s", "120"},
      (dir / (name + ".log")).string());
}

// Whether the latest SimStatus meets `pred` within `s` seconds.
template <class Pred>
bool status_until(test::Latest<msg::SimStatus>& status, Pred pred, double s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
  while (std::chrono::steady_clock::now() < end) {
    if (auto st = status.last(); st && pred(*st)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The height above the start (-d) in the state log's last row.
double last_height_m(const std::string& csv) {
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  std::vector<double> cols;
  std::stringstream ss(last);
  // strtod, not stod: a state at rest decays to subnormal numbers (2.5e-323), which stod
  // refuses as out of range.
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(std::strtod(c.c_str(), nullptr));
  return -cols.at(4);  // d_m
}

TEST(Arbitration, TheStandbyTakesOverWhenThePrimaryDiesAndTheHopLands) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_arbitration_" + std::to_string(getpid()));
  fs::create_directories(dir);
  dds::Participant probe(dds::default_profiles_file(), test::test_domain(), "arbitration_probe");
  test::Latest<msg::SimStatus> status;
  probe.reader(probe.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  auto primary = stub(dir, "primary", 20);
  auto standby = stub(dir, "standby", 10);
  // Both controllers must be up before the run starts: a controller that joins in the air
  // starts its mission late (the hardening issue's case). Their command writers matched by
  // the probe say they are; the sim then finds both within a few frames of each other.
  class Quiet : public DataReaderListener {
  } quiet;
  DataReader* commands = probe.reader(probe.topic<msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic),
                                      dds::kActuatorsReader, &quiet);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  for (SubscriptionMatchedStatus m; commands->get_subscription_matched_status(m), m.current_count < 2;) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "both stubs' writers within 30 s";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  test::Process sim({EVTOL_SIM_EXE, "--scenario", kSource + "/config/scenarios/paper_ground.yaml", "--mode", "lockstep",
                     "--domain", std::to_string(test::test_domain()), "--state-log", (dir / "state.csv").string(),
                     "--frames", "4500"},  // 90 s: the hop lands by about 45 s, later when the takeover
                                           // leaves it drifting (the landing waits for the drift)
                    (dir / "sim.log").string());
  const auto until = [&](auto pred, double s) { return status_until(status, pred, s); };
  // In the air (the hop climbs to 10 m and hovers): the primary owns the commands.
  ASSERT_TRUE(until([](const msg::SimStatus& s) { return s.frame() >= 800; }, 90.0)) << sim.log();
  EXPECT_EQ(status.last()->command_owner(), "primary");
  primary->signal(SIGKILL);
  ASSERT_TRUE(until([](const msg::SimStatus& s) { return s.command_owner() == "standby"; }, 30.0)) << sim.log();
  EXPECT_EQ(sim.wait(120.0), 0) << sim.log();
  const std::string log = sim.log();
  // The held frame was answered by the standby: the owner's missed 250 ms deadline moved
  // ownership before the scenario's 1 s command timeout, so no frame ran on the timeout
  // policy (the sim's closing report, frame_stats.cpp).
  EXPECT_NE(log.find("missed 0, timeouts 0, rejected 0;"), std::string::npos) << log;
  EXPECT_EQ(log.find("no command for frame"), std::string::npos) << log;
  // (Before both are discovered the first commands may be the standby's: it owns until the
  // primary is matched.)
  const auto first = log.find("commands from 'primary' (ownership strength 20)");
  const auto second = log.rfind("commands from 'standby' (ownership strength 10)");
  EXPECT_NE(first, std::string::npos) << log;
  EXPECT_NE(second, std::string::npos) << log;
  EXPECT_LT(first, second) << log;
  // Back on the ground: the standby flew the rest of the hop.
  EXPECT_LT(last_height_m(test::read_file((dir / "state.csv").string())), 1.6) << log;  // the CG at rest: 1.1 m
  EXPECT_NE(standby->log().find("mission hover_hop finished"), std::string::npos) << standby->log();
  fs::remove_all(dir);
}

// Issue 21's reproduction: the only controller is killed in the air and a new stub is started
// with the same mission. The sim holds the frame (the dead controller's liveliness goes before
// the command timeout's verdict wait ends: no frame runs on the fallback); the new stub finds
// itself in the air (GNSS height above the mission's home), never takes off, resumes the hop at
// the leg that fits (its landing) and lands.
TEST(Arbitration, AControllerStartedInTheAirResumesTheMissionInsteadOfTakingOff) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_rejoin_" + std::to_string(getpid()));
  fs::create_directories(dir);
  dds::Participant probe(dds::default_profiles_file(), test::test_domain(), "rejoin_probe");
  test::Latest<msg::SimStatus> status;
  probe.reader(probe.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  auto first = stub(dir, "first", 0);
  test::Process sim({EVTOL_SIM_EXE, "--scenario", kSource + "/config/scenarios/paper_ground.yaml", "--mode", "lockstep",
                     "--domain", std::to_string(test::test_domain()), "--state-log", (dir / "state.csv").string(),
                     "--frames", "4000"},
                    (dir / "sim.log").string());
  const auto until = [&](auto pred, double s) { return status_until(status, pred, s); };
  // 20 s into the hop: hovering at its 20 m.
  ASSERT_TRUE(until([](const msg::SimStatus& s) { return s.frame() >= 1000; }, 90.0)) << sim.log();
  first->signal(SIGKILL);
  ASSERT_TRUE(until([](const msg::SimStatus& s) { return s.run_state() == msg::RUN_STATE_HOLDING; }, 30.0)) << sim.log();
  auto second = stub(dir, "second", 0);
  EXPECT_EQ(sim.wait(120.0), 0) << sim.log();
  const std::string log = sim.log();
  EXPECT_EQ(log.find("no command for frame"), std::string::npos) << "a frame ran on the fallback:\n" << log;
  const std::string second_log = second->log();
  EXPECT_NE(second_log.find("joined in the air at"), std::string::npos) << second_log;
  EXPECT_NE(second_log.find("resuming mission hover_hop at leg 2 (land"), std::string::npos) << second_log;
  EXPECT_EQ(second_log.find("takeoff"), std::string::npos) << "a take-off in the air:\n" << second_log;
  EXPECT_NE(second_log.find("mission hover_hop finished"), std::string::npos) << second_log;
  EXPECT_LT(last_height_m(test::read_file((dir / "state.csv").string())), 1.6) << log;  // the CG at rest: 1.1 m
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evtol
