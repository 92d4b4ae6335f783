// The bench services (deploy/systemd, deploy/install_services.sh): the installed units
// pass systemd's own checker (systemd-analyze verify: syntax, and that every ExecStart
// program exists and is executable; a unit pointing at a missing build fails it), and the
// command lines they run, expanded from the installed evtol.env as systemd expands them,
// fly: the sim and stub services' lines (lockstep, the hop mission, a test domain) run a
// hop over DDS, and SIGTERM, the units' stop signal, ends the sim cleanly.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/data_file.h"
#include "support/process.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& cmd, int* rc) {
  std::string s;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) s += buf;
  const int st = pclose(p);
  *rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return s;
}

std::map<std::string, std::string> read_env(const std::string& path) {
  std::map<std::string, std::string> env;
  std::ifstream f(path);
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq != std::string::npos) env[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return env;
}

// ExecStart of a unit, split on spaces, ${VAR} replaced from env as one word and $VAR split
// at spaces into zero or more words (systemd's two expansions of whole-word variables).
std::vector<std::string> exec_start(const std::string& unit, const std::map<std::string, std::string>& env) {
  std::ifstream f(unit);
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("ExecStart=", 0) != 0) continue;
    std::istringstream words(line.substr(10));
    std::vector<std::string> argv;
    for (std::string w; words >> w;) {
      if (w.size() > 3 && w[0] == '$' && w[1] == '{' && w.back() == '}') {
        const auto it = env.find(w.substr(2, w.size() - 3));
        EXPECT_NE(it, env.end()) << unit << ": " << w << " is not in evtol.env";
        w = it == env.end() ? "" : it->second;
      } else if (w.size() > 1 && w[0] == '$') {
        const auto it = env.find(w.substr(1));
        EXPECT_NE(it, env.end()) << unit << ": " << w << " is not in evtol.env";
        std::istringstream parts(it == env.end() ? "" : it->second);
        for (std::string part; parts >> part;) argv.push_back(part);
        continue;
      }
      argv.push_back(w);
    }
    return argv;
  }
  ADD_FAILURE() << unit << " has no ExecStart";
  return {};
}

std::string build_dir() { return fs::path(EVTOL_SIM_EXE).parent_path().parent_path().string(); }

TEST(BenchServices, InstalledUnitsPassSystemdsCheckAndTheirCommandsFly) {
  int rc = 0;
  run("command -v systemd-analyze", &rc);
  if (rc != 0) GTEST_SKIP() << "systemd-analyze is not installed (deploy/bootstrap.sh installs it)";
  const fs::path d = fs::temp_directory_path() / ("evtol_services_" + std::to_string(getpid()));
  fs::remove_all(d);
  const std::string install = test::source_path("deploy/install_services.sh");
  std::string out = run(install + " --build " + build_dir() + " --dest " + (d / "units").string() + " --env-dir " +
                            (d / "etc").string(),
                        &rc);
  ASSERT_EQ(rc, 0) << out;
  int units = 0;
  for (const auto& e : fs::directory_iterator(d / "units")) {
    out = run("systemd-analyze verify " + e.path().string(), &rc);
    EXPECT_EQ(rc, 0) << e.path() << ": " << out;
    ++units;
  }
  EXPECT_EQ(units, 9);  // sim, stub, both adapters, FlightGear bridge, discovery server, monitor, recorder; the target
  // A unit pointing at a build that is not there fails the check, naming the program.
  out = run(install + " --build /nonexistent/build --dest " + (d / "bad").string() + " --env-dir " +
                (d / "etc_bad").string(),
            &rc);
  ASSERT_EQ(rc, 0) << out;
  out = run("systemd-analyze verify " + (d / "bad" / "evtol-sim.service").string(), &rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("/nonexistent/build/sim_core/evtol_sim"), std::string::npos) << out;

  // The sim and stub services' command lines, with the bench's settings edited for a test.
  auto env = read_env((d / "etc" / "evtol.env").string());
  // The FlightGear bridge's extra options: none by default, any number when set.
  const std::string bridge_unit = (d / "units" / "evtol-flightgear-bridge.service").string();
  EXPECT_EQ(exec_start(bridge_unit, env).back(), env["EVTOL_DDS_PROFILES"]);
  auto fg_env = env;
  fg_env["EVTOL_FLIGHTGEAR_ARGS"] = "--origin 37.6189,-122.3750,4";
  const std::vector<std::string> bridge_argv = exec_start(bridge_unit, fg_env);
  ASSERT_GE(bridge_argv.size(), 2u);
  EXPECT_EQ(bridge_argv[bridge_argv.size() - 2], "--origin");
  EXPECT_EQ(bridge_argv.back(), "37.6189,-122.3750,4");
  EXPECT_EQ(env["EVTOL_SIM_MODE"], "realtime");
  env["EVTOL_SIM_MODE"] = "lockstep";
  env["EVTOL_DDS_DOMAIN"] = std::to_string(test::test_domain());
  env["EVTOL_MISSION"] = test::source_path("config/missions/hover_hop.yaml");
  const std::vector<std::string> sim_argv = exec_start((d / "units" / "evtol-sim.service").string(), env);
  const std::vector<std::string> stub_argv = exec_start((d / "units" / "evtol-stub.service").string(), env);
  ASSERT_FALSE(sim_argv.empty());
  ASSERT_FALSE(stub_argv.empty());
  EXPECT_EQ(sim_argv[0], EVTOL_SIM_EXE);
  EXPECT_EQ(stub_argv[0], EVTOL_STUB_EXE);
  {
    test::Process stub(stub_argv, (d / "stub.log").string());
    test::Process sim(sim_argv, (d / "sim.log").string());
    // The hop lands after about 45 s of flight (about 5 s of lockstep wall time).
    for (int i = 0; i < 600 && stub.log().find("mission hover_hop finished") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_NE(stub.log().find("mission hover_hop finished"), std::string::npos) << stub.log();
    // systemctl stop evtol-bench.target: SIGTERM to each (the controller first here).
    stub.signal(SIGTERM);
    EXPECT_EQ(stub.wait(30.0), 0) << stub.log();
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
    EXPECT_NE(sim.log().find("late 0, missed 0, timeouts 0"), std::string::npos) << sim.log();
  }
  // The monitor's and the discovery server's lines start and serve (on test ports).
  env["EVTOL_MONITOR_PORT"] = std::to_string(test::test_port(3));
  env["EVTOL_DISCOVERY_PORT"] = std::to_string(test::test_port(4));
  {
    test::Process monitor(exec_start((d / "units" / "evtol-monitor.service").string(), env), (d / "monitor.log").string());
    test::Process server(exec_start((d / "units" / "evtol-discovery-server.service").string(), env),
                         (d / "server.log").string());
    for (int i = 0; i < 100 && monitor.log().find("ws://127.0.0.1:" + env["EVTOL_MONITOR_PORT"]) == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_NE(monitor.log().find("ws://127.0.0.1:" + env["EVTOL_MONITOR_PORT"]), std::string::npos) << monitor.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(server.wait(0.0), -1) << "the discovery server is still up\n" << server.log();
    monitor.signal(SIGTERM);
    EXPECT_EQ(monitor.wait(10.0), 0) << monitor.log();
    server.signal(SIGTERM);
    server.wait(10.0);
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace evtol
