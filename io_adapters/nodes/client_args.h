#pragma once
// What every client process (flightgear_bridge, evtol_record, evtol_replay, evtol_monitor)
// shares: the DDS options (--domain, default $EVTOL_DDS_DOMAIN or 0; --dds-profiles;
// --name; --log-level; --wall-s), a command-line reader that answers --help and --version
// and whose errors end in the program's usage (exit 2), stop on SIGINT/SIGTERM, and the
// wait loop.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "common/program_info.h"
#include "idl/dds_context.h"

namespace evtol::node {

struct ClientOptions {
  int domain = 0;
  std::string profiles, name, level = "info";
  double wall_s = 0.0;
  std::string profiles_file() const { return profiles.empty() ? dds::default_profiles_file() : profiles; }
};

class ArgReader {
 public:
  // Answers --help and --version before anything else is read (common/program_info.h:
  // `usage` to stdout, exit 0); an error prints "<program>: <error>" and `usage` to stderr
  // and exits 2.
  ArgReader(int argc, char** argv, std::string_view program, std::string_view usage)
      : argc_(argc), argv_(argv), program_(program), usage_(usage) {
    evtol::program::handle_standard_flags(argc, argv, program, usage);
  }
  bool next() {
    if (++i_ >= argc_) return false;
    arg_ = argv_[i_];
    return true;
  }
  const std::string& arg() const { return arg_; }
  std::string value() {
    if (i_ + 1 >= argc_) fail(arg_ + " needs a value");
    return argv_[++i_];
  }
  int int_value() { return number([](const std::string& s, std::size_t* n) { return std::stoi(s, n); }); }
  double double_value() { return number([](const std::string& s, std::size_t* n) { return std::stod(s, n); }); }
  std::uint32_t u32_value() {
    return number([](const std::string& s, std::size_t* n) {
      const unsigned long long v = std::stoull(s, n);
      if (s.find('-') != std::string::npos || v > 0xFFFFFFFFull) throw std::out_of_range(s);
      return static_cast<std::uint32_t>(v);
    });
  }
  // Takes one of the shared options; false if the argument is not one of them.
  bool common(ClientOptions& o) {
    if (arg_ == "--domain") o.domain = int_value();
    else if (arg_ == "--dds-profiles") o.profiles = value();
    else if (arg_ == "--name") o.name = value();
    else if (arg_ == "--wall-s") o.wall_s = double_value();
    else if (arg_ == "--log-level") o.level = value();
    else return false;
    return true;
  }
  [[noreturn]] void fail(const std::string& e) {
    std::cerr << program_ << ": " << e << "\n" << usage_;
    std::exit(2);
  }
  [[noreturn]] void unknown() { fail("unknown argument '" + arg_ + "'"); }

 private:
  template <class F>
  auto number(F parse) -> decltype(parse(std::string(), nullptr)) {
    const std::string v = value();
    try {
      std::size_t used = 0;
      const auto x = parse(v, &used);
      if (used == v.size()) return x;
    } catch (const std::logic_error&) {
    }
    fail(arg_ + ": expected a number, got '" + v + "'");
  }
  int argc_, i_ = 0;
  char** argv_;
  std::string arg_;
  std::string program_, usage_;
};

inline ClientOptions client_defaults(const std::string& name) {
  ClientOptions o;
  o.name = name;
  if (const char* d = std::getenv("EVTOL_DDS_DOMAIN")) o.domain = std::atoi(d);
  return o;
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
