// The ROS_DISCOVERY_SERVER way (Fast DDS: the variable turns participants of a SIMPLE
// discovery profile into clients of the servers it lists): the sim and the echo controller on
// the default loopback profile, both with ROS_DISCOVERY_SERVER=127.0.0.1:PORT. With no server
// there they never find each other (the sim keeps holding); with deploy/discovery_server.sh on
// that port they do (the sim runs on the controller's commands).
#include <unistd.h>

#include <cstdlib>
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

// Runs the sim and the controller for a few seconds; the sim's log.
std::string sim_with_controller(const fs::path& dir, const std::string& tag) {
  const std::string domain = std::to_string(test::test_domain());
  test::Process sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode",
                     "lockstep", "--domain", domain},
                    (dir / ("sim_" + tag + ".log")).string());
  test::Process ctl({EVTOL_ECHO_EXE, "--aircraft", test::source_path("config/aircraft/paper_evtol.yaml"), "--domain",
                     domain, "--wall-s", "4"},
                    (dir / ("echo_" + tag + ".log")).string());
  ctl.wait(30.0);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  return sim.log();
}

TEST(RosDiscoveryServer, TheVariableMakesClientsThatFindEachOtherOnlyThroughTheServer) {
  const fs::path dir = fs::temp_directory_path() / ("evtol_rds_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string port = std::to_string(test::test_port(2));
  ::setenv("ROS_DISCOVERY_SERVER", ("127.0.0.1:" + port).c_str(), 1);  // inherited by the processes started below
  const std::string alone = sim_with_controller(dir, "alone");
  EXPECT_EQ(alone.find("holding -> running"), std::string::npos) << "matched without the server:\n" << alone;
  std::string served;
  {
    test::Process server({test::source_path("deploy/discovery_server.sh"), "127.0.0.1", port},
                         (dir / "server.log").string());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    served = sim_with_controller(dir, "served");
    server.signal(SIGTERM);
    server.wait(10.0);
  }
  ::unsetenv("ROS_DISCOVERY_SERVER");
  EXPECT_NE(served.find("holding -> running"), std::string::npos) << served;
  EXPECT_NE(served.find("peer joined: echo_controller"), std::string::npos) << served;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evtol
