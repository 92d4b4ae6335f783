// Two aircraft on one DDS domain: two lockstep sims (vehicle_id 1 and 2, different sensor
// noise seeds) and two stubs (--vehicle 1 and 2) fly the hover hop at the same time. The
// contract is keyed by vehicle_id; each side must take only its own vehicle's samples.
// Judged the strong way: vehicle 1's state log with vehicle 2 flying beside it is byte for
// byte the log of vehicle 1 flying alone (vehicle 2's sensors differ, so a stub that read
// them, or a sim that applied the other stub's commands, would change it), and each sim
// counts exactly one controller of its own. A recorder on the domain records both.

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "idl/dds_context.h"
#include "io_adapters/recording/mcap_reader.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
namespace fs = std::filesystem;

// The hop's frames up to its touchdown (docs/design.md, "Behaviour fingerprint"): what
// follows depends on when the stub exits.
constexpr int kHopFrames = 2115;

// The shipped ground scenario for another vehicle and noise seed, written beside the test.
std::string scenario_for(const fs::path& dir, int vehicle, int seed) {
  std::ifstream in(kSource + "/config/scenarios/paper_ground.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto put = [&](const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  put("vehicle_id: 1", "vehicle_id: " + std::to_string(vehicle));
  put("seed: 42", "seed: " + std::to_string(seed));
  for (std::size_t at = s.find("../"); at != std::string::npos; at = s.find("../", at)) {
    s.replace(at, 3, kSource + "/config/");
  }
  const std::string file = (dir / ("vehicle" + std::to_string(vehicle) + ".yaml")).string();
  std::ofstream(file) << s;
  return file;
}

class Statuses : public DataReaderListener {
 public:
  void on_data_available(DataReader* r) override {
    msg::SimStatus s;
    SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m_);
      auto& max = max_controllers_[s.vehicle_id()];
      max = std::max(max, s.controllers());
    }
  }
  std::uint32_t max_controllers(std::uint32_t vehicle) {
    std::lock_guard<std::mutex> lock(m_);
    return max_controllers_[vehicle];
  }

 private:
  std::mutex m_;
  std::map<std::uint32_t, std::uint32_t> max_controllers_;
};

struct Pair {
  std::unique_ptr<test::Process> sim, stub;
};

Pair fly(const fs::path& dir, const std::string& tag, const std::string& scenario, int vehicle,
         bool wait_for_recorder = false) {
  const std::string domain = std::to_string(test::test_domain());
  Pair p;
  p.stub = std::make_unique<test::Process>(
      std::vector<std::string>{EVTOL_STUB_EXE, "--controller", kSource + "/config/controllers/paper_evtol_stub.yaml",
                               "--mission", kSource + "/config/missions/hover_hop.yaml", "--domain", domain,
                               "--vehicle", std::to_string(vehicle), "--name", "stub_" + tag, "--wall-s", "120"},
      (dir / ("stub_" + tag + ".log")).string());
  p.sim = std::make_unique<test::Process>(
      std::vector<std::string>{EVTOL_SIM_EXE, "--scenario", scenario, "--mode", "lockstep", "--domain", domain,
                               "--name", "sim_" + tag, "--state-log", (dir / (tag + ".csv")).string(), "--frames",
                               std::to_string(kHopFrames), "--wait-state-readers", wait_for_recorder ? "1" : "0"},
      (dir / ("sim_" + tag + ".log")).string());
  return p;
}

TEST(TwoVehicles, FlyOneDomainWithoutCrossTalk) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_two_vehicles_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string one = scenario_for(dir, 1, 42), two = scenario_for(dir, 2, 43);

  {  // vehicle 1 alone: the reference
    Pair alone = fly(dir, "alone", one, 1);
    ASSERT_EQ(alone.sim->wait(120.0), 0) << alone.sim->log();
  }
  dds::Participant probe(dds::default_profiles_file(), test::test_domain(), "two_vehicle_probe");
  Statuses status;
  probe.reader(probe.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  test::Process recorder({EVTOL_RECORD_EXE, "--out", (dir / "both.mcap").string(), "--domain",
                          std::to_string(test::test_domain())},
                         (dir / "record.log").string());
  Pair a = fly(dir, "one", one, 1, true);
  Pair b = fly(dir, "two", two, 2, true);
  ASSERT_EQ(a.sim->wait(180.0), 0) << a.sim->log();
  ASSERT_EQ(b.sim->wait(180.0), 0) << b.sim->log();
  recorder.signal(SIGTERM);
  ASSERT_EQ(recorder.wait(30.0), 0) << recorder.log();

  const std::string ref = test::read_file((dir / "alone.csv").string());
  const std::string log1 = test::read_file((dir / "one.csv").string());
  const std::string log2 = test::read_file((dir / "two.csv").string());
  EXPECT_EQ(std::count(log1.begin(), log1.end(), '\n'), kHopFrames + 1);
  EXPECT_TRUE(log1 == ref) << "vehicle 1's flight changed with vehicle 2 on the domain";
  EXPECT_NE(log2, ref) << "vehicle 2 has its own noise seed: its flight differs";
  EXPECT_EQ(std::count(log2.begin(), log2.end(), '\n'), kHopFrames + 1);
  for (const auto* sim : {a.sim.get(), b.sim.get()}) {
    EXPECT_NE(sim->log().find("timeouts 0"), std::string::npos) << sim->log();
    EXPECT_NE(sim->log().find("rejected 0"), std::string::npos) << sim->log();
  }
  EXPECT_EQ(status.max_controllers(1), 1u) << "sim 1 counts only its own controller";
  EXPECT_EQ(status.max_controllers(2), 1u) << "sim 2 counts only its own controller";
  // The recording holds both vehicles' states (the topic is keyed: vehicle_id, the first
  // field, little-endian after the 4-byte encapsulation). Best effort: a few may be lost.
  const recording::McapContents m = recording::read_mcap((dir / "both.mcap").string());
  const recording::McapChannel* state = m.channel(dds::kStateTopic);
  ASSERT_NE(state, nullptr);
  std::map<std::uint32_t, int> states;
  for (const recording::McapMessage& r : m.messages) {
    if (r.channel_id != state->id || r.data.size() < 8) continue;
    ++states[r.data[4] | r.data[5] << 8 | r.data[6] << 16 | static_cast<std::uint32_t>(r.data[7]) << 24];
  }
  EXPECT_GT(states[1], kHopFrames * 9 / 10) << recorder.log();
  EXPECT_GT(states[2], kHopFrames * 9 / 10) << recorder.log();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evtol
