// evtol_sim: the simulation node. See sim_node.h for what it does per frame and
// README.md ("Running the simulation node") for how to use it; `evtol_sim --help` lists
// the options (--scenario FILE, --mode, --domain, --frames, --wall-s, --rt-priority, ...).
//
// Exit codes: 0 done, 1 error (the log says which file/key), 2 bad arguments,
// 3 stopped by the lockstep timeout policy "stop", 4 the physics diverged (the log names
// the state and its value; the state log ends with the last full frame).

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <string>

#include <spdlog/spdlog.h>

#include "common/cli.h"
#include "sim_core/node/sim_node.h"

namespace {

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop.store(true); }

constexpr const char* kDescription =
    "The simulation node: flies the scenario's aircraft and meets its controllers over DDS, in lockstep "
    "(each frame waits for the commands that answer it) or in real time (README.md, \"Running the simulation "
    "node\").";

constexpr const char* kFooter =
    "Exit codes: 0 done, 1 error (the log says which file/key), 2 bad arguments, 3 stopped by the lockstep "
    "timeout policy \"stop\", 4 the physics diverged (the log names the state and its value).";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  evtol::SimNodeOptions o;
  std::string mode, interference = "on";
  int rt_priority = 0;
  cli::App app("evtol_sim", kDescription, kFooter);
  app.add_option("--scenario", o.scenario_file, "the scenario (config/scenarios/*.yaml)")->required()->type_name("FILE");
  app.add_option("--mode", mode, "lockstep or realtime (default: the scenario's)")
      ->check(cli::one_of({"lockstep", "realtime"}))
      ->type_name("lockstep|realtime");
  app.add_dds_domain(o.domain_id);
  app.add_option("--dds-profiles", o.dds_profiles,
                 "Fast DDS XML profiles (default: $EVTOL_DDS_PROFILES, else config/dds/evtol_loopback.xml)")
      ->type_name("FILE");
  app.add_option("--state-log", o.state_log, "write the state of every frame to this CSV file")->type_name("FILE");
  app.add_option("--frames", o.max_frames, "stop after N frames, 1-1e12 (default: run until stopped)")
      ->transform(cli::integer<std::uint64_t>(1, 1000000000000))
      ->type_name("N");
  app.add_option("--wall-s", o.max_wall_s, "stop after S seconds of wall time, 0.001-1e7 (default: no limit)")
      ->transform(cli::number(0.001, 1e7))
      ->type_name("S");
  app.add_option("--name", o.participant_name, "DDS participant name (default evtol_sim)")->type_name("NAME");
  app.add_log_level();
  app.add_option("--rt-priority", rt_priority,
                 "SCHED_FIFO priority 1-99 and locked memory, for benches (needs root or CAP_SYS_NICE; without "
                 "it the sim runs on with normal scheduling and says so)")
      ->transform(cli::integer(1, 99))
      ->type_name("1-99");
  app.add_option("--interference", interference, "on (default) or off: every interference class off")
      ->check(cli::one_of({"on", "off"}))
      ->type_name("on|off");
  app.add_turbulence(o.turbulence, o.turbulence_seed);
  app.add_option("--wait-state-readers", o.wait_state_readers,
                 "hold until N readers of the state topic are matched, 0-1000 (e.g. a recorder that must have "
                 "the run from frame 0; default 0)")
      ->transform(cli::integer(0, 1000))
      ->type_name("N");
  app.parse_or_exit(argc, argv);
  if (mode == "lockstep") o.mode = evtol::SimModeKind::kLockstep;
  else if (mode == "realtime") o.mode = evtol::SimModeKind::kRealtime;
  o.interference_off = interference == "off";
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
