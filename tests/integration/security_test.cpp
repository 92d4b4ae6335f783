// DDS Security (deploy/dds_security.sh; Fast DDS's PKI-DH, Access-Permissions and
// AES-GCM-GMAC plugins) judged by what each participant got: a secure sim holding on the
// ground; an authenticated client receives its state; a participant with an identity from
// another CA, and one without security, discover and receive nothing; a client whose
// permissions do not allow writing actuator commands cannot command the sim, while a
// controller's identity can.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "support/data_file.h"
#include "support/process.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

struct Dir {
  fs::path p = fs::temp_directory_path() / ("evtol_sec_" + std::to_string(getpid()));
  Dir() { fs::create_directories(p); }
  ~Dir() { fs::remove_all(p); }
  std::string operator/(const std::string& f) const { return (p / f).string(); }
};

// A recorder as the client: its closing line counts what it received per topic.
std::string record(const Dir& d, const std::string& profiles, const std::string& name) {
  test::Process rec({EVTOL_RECORD_EXE, "--out", d / (name + ".mcap"), "--domain", std::to_string(test::test_domain()),
                     "--dds-profiles", profiles, "--name", name, "--wall-s", "3"},
                    d / (name + ".log"));
  EXPECT_EQ(rec.wait(30.0), 0) << rec.log();
  return rec.log();
}

long count(const std::string& log, const std::string& topic) {
  const std::size_t k = log.find(topic + " ");
  if (k == std::string::npos) return -1;
  return std::stol(log.substr(k + topic.size() + 1));
}

TEST(DdsSecurity, OnlyAuthenticatedPermittedParticipantsReceiveOrCommand) {
  Dir d;
  const std::string script = test::source_path("deploy/dds_security.sh");
  ASSERT_EQ(sh(script + " " + (d / "bench") + " sim:sim stub:controller viewer:client > " + (d / "gen.log") + " 2>&1"), 0)
      << test::read_file(d / "gen.log");
  // The same node name under a CA of its own: a valid certificate, not from the bench's CA.
  ASSERT_EQ(sh(script + " " + (d / "rogue") + " viewer:client > " + (d / "gen2.log") + " 2>&1"), 0);
  const std::string domain = std::to_string(test::test_domain());
  const std::string aircraft = test::source_path("config/aircraft/paper_evtol.yaml");
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain, "--dds-profiles", d / "bench/sim.xml"},
                    d / "sim.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  const std::string viewer = record(d, d / "bench/viewer.xml", "viewer");
  EXPECT_GT(count(viewer, "rt/evtol/state"), 50) << viewer;  // the held frame, republished at 50 Hz
  EXPECT_GT(count(viewer, "rt/evtol/sim_status"), 2) << viewer;
  const std::string rogue = record(d, d / "rogue/viewer.xml", "rogue");
  EXPECT_EQ(count(rogue, "rt/evtol/state"), 0) << rogue;
  EXPECT_EQ(count(rogue, "rt/evtol/sim_status"), 0) << rogue;
  const std::string plain = record(d, test::source_path("config/dds/evtol_loopback.xml"), "plain");
  EXPECT_EQ(count(plain, "rt/evtol/state"), 0) << plain;
  EXPECT_EQ(count(plain, "rt/evtol/sensors"), 0) << plain;

  // A client identity may not write commands: whatever it tries, the sim keeps holding.
  {
    test::Process cmd({EVTOL_ECHO_EXE, "--aircraft", aircraft, "--domain", domain, "--dds-profiles",
                       d / "bench/viewer.xml", "--name", "viewer_cmd", "--wall-s", "3"},
                      d / "viewer_cmd.log");
    cmd.wait(30.0);
    EXPECT_EQ(sim.log().find("holding -> running"), std::string::npos) << sim.log() << cmd.log();
  }
  // A controller identity may: the sim runs on its commands.
  {
    test::Process cmd({EVTOL_ECHO_EXE, "--aircraft", aircraft, "--domain", domain, "--dds-profiles",
                       d / "bench/stub.xml", "--name", "stub_cmd", "--wall-s", "3"},
                      d / "stub_cmd.log");
    EXPECT_EQ(cmd.wait(60.0), 0) << cmd.log();
  }
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  const std::string log = sim.log();
  EXPECT_NE(log.find("holding -> running"), std::string::npos) << log;
  EXPECT_NE(log.find("peer joined: viewer"), std::string::npos) << log;
  EXPECT_NE(log.find("peer joined: stub_cmd"), std::string::npos) << log;
  EXPECT_EQ(log.find("peer joined: rogue"), std::string::npos) << log;
  EXPECT_EQ(log.find("peer joined: plain"), std::string::npos) << log;
  EXPECT_NE(log.find("peer refused: rogue"), std::string::npos) << log;
}

TEST(DdsSecurity, TheScriptRefusesWhatItCannotMake) {
  Dir d;
  const std::string script = test::source_path("deploy/dds_security.sh");
  EXPECT_NE(sh(script + " " + (d / "x") + " sim:pilot 2> " + (d / "e1")), 0);
  EXPECT_NE(test::read_file(d / "e1").find("'sim:pilot': role must be sim, controller or client"), std::string::npos);
  EXPECT_NE(sh(script + " " + (d / "x") + " --base /nonexistent.xml sim:sim 2> " + (d / "e2")), 0);
  EXPECT_NE(test::read_file(d / "e2").find("/nonexistent.xml': no such file"), std::string::npos);
}

}  // namespace
}  // namespace evtol
