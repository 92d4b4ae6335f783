// evtol_sim: the simulation node. See sim_node.h for what it does per frame and
// README.md ("Running the simulation node") for how to use it.
//
//   evtol_sim --scenario config/scenarios/paper_hover.yaml [--mode lockstep|realtime]
//             [--domain N] [--dds-profiles FILE] [--state-log FILE.csv]
//             [--frames N] [--wall-s S] [--name NAME] [--log-level trace|debug|info|warn|error]
//             [--rt-priority P]   (SCHED_FIFO priority 1-99 and locked memory, for benches)
//             [--wait-state-readers N]  (hold until N readers of the state topic are matched,
//                                        e.g. a recorder that must have the run from frame 0)
//
// Exit codes: 0 done, 1 error (the log says which file/key), 2 bad arguments,
// 3 stopped by the lockstep timeout policy "stop".

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <string>

#include <spdlog/spdlog.h>

#include "common/program_info.h"
#include "sim_core/node/sim_node.h"

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop.store(true); }

constexpr const char* kUsage =
    "usage: evtol_sim --scenario FILE [--mode lockstep|realtime] [--domain N] [--dds-profiles FILE]\n"
    "                 [--state-log FILE] [--frames N] [--wall-s S] [--name NAME] [--log-level LEVEL]\n"
    "                 [--rt-priority 1-99] [--interference on|off] [--wait-state-readers N]\n"
    "       evtol_sim --help | --version\n";

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "evtol_sim: " << error << "\n" << kUsage;
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  evtol::program::handle_standard_flags(argc, argv, "evtol_sim", kUsage);
  evtol::SimNodeOptions o;
  if (const char* d = std::getenv("EVTOL_DDS_DOMAIN")) o.domain_id = std::atoi(d);
  std::string level = "info";
  int rt_priority = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    auto number = [&](const std::string& v, double lo, double hi) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || x < lo || x > hi) {
        usage(a + ": expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + v + "'");
      }
      return x;
    };
    if (a == "--scenario") {
      o.scenario_file = value();
    } else if (a == "--interference") {
      const std::string v = value();
      if (v != "on" && v != "off") usage("--interference: expected on or off, got '" + v + "'");
      o.interference_off = v == "off";
    } else if (a == "--mode") {
      const std::string m = value();
      if (m == "lockstep") o.mode = evtol::SimModeKind::kLockstep;
      else if (m == "realtime") o.mode = evtol::SimModeKind::kRealtime;
      else usage("--mode: expected lockstep or realtime, got '" + m + "'");
    } else if (a == "--domain") {
      o.domain_id = static_cast<int>(number(value(), 0, 232));
    } else if (a == "--dds-profiles") {
      o.dds_profiles = value();
    } else if (a == "--state-log") {
      o.state_log = value();
    } else if (a == "--wait-state-readers") {
      o.wait_state_readers = static_cast<int>(number(value(), 0, 1000));
    } else if (a == "--frames") {
      o.max_frames = static_cast<std::uint64_t>(number(value(), 1, 1e12));
    } else if (a == "--wall-s") {
      o.max_wall_s = number(value(), 0.001, 1e7);
    } else if (a == "--name") {
      o.participant_name = value();
    } else if (a == "--rt-priority") {
      rt_priority = static_cast<int>(number(value(), 1, 99));
    } else if (a == "--log-level") {
      level = value();
    } else {
      usage("unknown argument '" + a + "'");
    }
  }
  if (o.scenario_file.empty()) usage("--scenario is required");
  if (const std::string e = evtol::program::set_log_level(level); !e.empty()) usage(e);
  spdlog::set_pattern("[%H:%M:%S.%e] [evtol_sim] [%l] %v");

  if (rt_priority > 0) {
    // Real-time scheduling for a bench: page faults and lower-priority work no longer
    // delay a frame. Needs root or CAP_SYS_NICE; without it the sim runs on, and says so.
    sched_param sp{};
    sp.sched_priority = rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
      spdlog::warn("--rt-priority {}: SCHED_FIFO refused ({}); running with normal scheduling", rt_priority,
                   std::strerror(errno));
    } else if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
      spdlog::warn("--rt-priority: mlockall failed ({})", std::strerror(errno));
    } else {
      spdlog::info("SCHED_FIFO priority {}, memory locked", rt_priority);
    }
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const int rc = evtol::run_sim_node(o, g_stop);
  spdlog::shutdown();
  return rc;
}
