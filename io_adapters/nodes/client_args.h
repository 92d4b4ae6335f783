#pragma once
// What every client process (flightgear_bridge, evtol_record, evtol_replay, evtol_monitor)
// and adapter (hil_bridge.h) shares: the DDS options (--domain, default $EVTOL_DDS_DOMAIN or
// 0; --dds-profiles; --name; --log-level; --wall-s) on the program's command line
// (common/cli.h), stop on SIGINT/SIGTERM, and the wait loop.

#include <atomic>
#include <chrono>
#include <csignal>
#include <functional>
#include <string>
#include <thread>

#include "common/cli.h"
#include "idl/dds_context.h"

namespace evtol::node {

struct ClientOptions {
  int domain = 0;
  std::string profiles, name;
  double wall_s = 0.0;  // 0: until stopped
  std::string profiles_file() const { return profiles.empty() ? dds::default_profiles_file() : profiles; }
};

// The options with `name` as the default participant name.
inline ClientOptions client_defaults(const std::string& name) {
  ClientOptions o;
  o.name = name;
  return o;
}

// --domain N, --dds-profiles FILE, --name NAME, --log-level LEVEL, --wall-s S into `o`
// (and spdlog's level).
inline void add_client_options(cli::App& app, ClientOptions& o) {
  app.add_dds_domain(o.domain);
  app.add_option("--dds-profiles", o.profiles,
                 "Fast DDS XML profiles (default: $EVTOL_DDS_PROFILES, else config/dds/evtol_loopback.xml)")
      ->type_name("FILE");
  app.add_option("--name", o.name, "DDS participant name (default " + o.name + ")")->type_name("NAME");
  app.add_option("--wall-s", o.wall_s, "stop after S seconds of wall time (default 0: at SIGINT/SIGTERM)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.add_log_level();
}

inline std::atomic<bool>*& stop_flag() {
  static std::atomic<bool>* flag = nullptr;
  return flag;
}

// SIGINT and SIGTERM set `stop` (systemd's stop signal is SIGTERM).
inline void stop_on_signals(std::atomic<bool>& stop) {
  stop_flag() = &stop;
  struct sigaction sa {};
  sa.sa_handler = [](int) {
    if (stop_flag()) stop_flag()->store(true);
  };
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// Waits in 20 ms steps until `stop`, `done()` or `wall_s` (0: no limit) has passed; true
// when it was the wall time.
inline bool wait_for_stop(const std::atomic<bool>& stop, double wall_s, const std::function<bool()>& done = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!stop.load() && !(done && done())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (wall_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > wall_s) return true;
  }
  return false;
}

}  // namespace evtol::node
