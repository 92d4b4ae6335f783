// The bounded soak (issue 21): evtol_sim in lockstep flown by evtol_stub through a mission that
// alternates hovers and 60 m/s cruise legs, a sensor fault set and cleared every 10 s, the
// controller killed and replaced every 40 s (the replacement joins in the air, in the first
// steady hover or cruise after that), the sim reset to the ground after every 10 minutes of
// flight (the sim's time: within the pack's charge; the stub flies its mission again). The
// sim's resident memory, open descriptors and threads are sampled every 5 s: after the first 20 s
// they stay flat (memory within 4 MiB, descriptors and threads within 2 of where they were),
// no frame meets the timeout policy, and every replacement resumes the mission.
// EVTOL_SOAK_S sets the length (default 120 s; tools/soak/soak.sh runs it for an hour).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "support/latest_sample.h"
#include "support/process.h"
#include "support/source_dir.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;
namespace msg = evtol_msgs::msg;
using Clock = std::chrono::steady_clock;

struct Usage {
  double t_s = 0.0;
  long rss_kib = 0, threads = 0, fds = 0;
};

Usage usage_of(pid_t pid, double t_s) {
  Usage u;
  u.t_s = t_s;
  std::ifstream st("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(st, line);) {
    if (line.rfind("VmRSS:", 0) == 0) u.rss_kib = std::stol(line.substr(6));
    if (line.rfind("Threads:", 0) == 0) u.threads = std::stol(line.substr(8));
  }
  std::error_code ec;
  for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    ++u.fds;
  }
  return u;
}

// Hovers and cruise legs at heights that differ, so that a controller joining in the air
// finds the leg it is on.
std::string write_mission(const fs::path& dir) {
  const std::string file = (dir / "soak_mission.yaml").string();
  std::ofstream f(file);
  f << "mission:\n  name: soak\n  start: ground\n  home_altitude_msl_m: 520\n  legs:\n"
    << "    - {takeoff: {height_m: 30}}\n";
  for (int i = 0; i < 40; ++i) {
    f << "    - {fly: {speed_mps: 0, height_m: " << 100 + 5 * i << ", hold_s: 5}}\n"
      << "    - {fly: {speed_mps: 60, hold_s: 10}}\n";
  }
  return file;
}

TEST(Soak, LockstepFlightWithFaultsAndReplacedControllersStaysFlat) {
  const double duration_s = std::getenv("EVTOL_SOAK_S") ? std::atof(std::getenv("EVTOL_SOAK_S")) : 120.0;
  const fs::path dir = fs::temp_directory_path() / ("evtol_soak_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string mission = write_mission(dir);
  const std::string domain = std::to_string(test::test_domain());
  dds::Participant probe(dds::default_profiles_file(), test::test_domain(), "soak_probe");
  test::Latest<msg::SimStatus> status;
  probe.reader(probe.topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, &status);
  test::Latest<msg::VehicleState> state;
  probe.reader(probe.topic<msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateReader, &state);
  eprosima::fastdds::dds::DataWriter* control =
      probe.writer(probe.topic<msg::SimControlPubSubType>(dds::kSimControlTopic), dds::kControlWriter);
  std::uint32_t request = 0;
  const auto send = [&](msg::SimCommand command, msg::FaultKind fault = msg::FAULT_SENSOR_NOISE_SCALE) {
    msg::SimControl c;
    c.vehicle_id(1);
    c.request_id(++request);
    c.command(command);
    c.reset_trim_airspeed_mps(-1.0);
    c.fault(fault);
    c.fault_index(3);  // the barometer
    c.fault_value(2.0);
    control->write(&c);
  };
  test::Process sim({EVTOL_SIM_EXE, "--scenario", kSource + "/config/scenarios/paper_ground.yaml", "--mode", "lockstep",
                     "--domain", domain, "--wall-s", std::to_string(duration_s + 60.0)},
                    (dir / "sim.log").string());
  int generation = 0;
  const auto start_stub = [&] {
    return std::make_unique<test::Process>(
        std::vector<std::string>{EVTOL_STUB_EXE, "--controller", kSource + "/config/controllers/paper_evtol_stub.yaml",
                                 "--mission", mission, "--domain", domain, "--wall-s",
                                 std::to_string(duration_s + 60.0)},
        (dir / ("stub" + std::to_string(generation++) + ".log")).string());
  };
  std::vector<std::unique_ptr<test::Process>> stubs;
  stubs.push_back(start_stub());
  std::vector<Usage> samples;
  const auto t0 = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  double next_sample = 0.0, next_fault = 10.0, next_replace = 40.0;
  // Reset after 10 minutes of flight (the sim's time, not the wall's: lockstep's speed
  // changes with the model's cost), within the pack's charge.
  constexpr std::int64_t kFlightPerReset_ns = 600'000'000'000;
  std::int64_t reset_requested_at_ns = 0;   // the sim time when the last reset was asked for
  bool reset_pending = false;               // asked for, its frame 0 not yet seen
  int resets = 0;
  bool fault_on = false;
  while (elapsed() < duration_s) {
    const double t = elapsed();
    if (t >= next_sample) {
      samples.push_back(usage_of(sim.pid(), t));
      next_sample += 5.0;
    }
    if (t >= next_fault) {
      send(fault_on ? msg::SIM_COMMAND_CLEAR_FAULTS : msg::SIM_COMMAND_INJECT_FAULT);
      fault_on = !fault_on;
      next_fault += 10.0;
    }
    if (const auto st = status.last()) {
      if (reset_pending && st->sim_time_ns() < reset_requested_at_ns) reset_pending = false;
      if (!reset_pending && st->sim_time_ns() >= kFlightPerReset_ns) {
        send(msg::SIM_COMMAND_RESET);
        reset_requested_at_ns = st->sim_time_ns();
        reset_pending = true;
        ++resets;
      }
    }
    // The replacement joins in a steady leg: in a hover (under 2 m/s) or at the cruise's
    // 60 m/s, not while the aircraft accelerates through a transition, where a joining
    // controller levels its attitude estimate from a specific force that holds the
    // acceleration too (estimator.h assumes a steady first sample; seen once: an abort at 30
    // deg of pitch 2 s after joining a back transition at 34 m/s, docs/hardening.md).
    const auto v = state.last();
    const double speed = v ? std::hypot(v->vel_ned_mps().x(), v->vel_ned_mps().y()) : 0.0;
    const bool steady = v && (speed < 2.0 || std::abs(speed - 60.0) < 2.0) && std::abs(v->accel_ned_mps2().x()) < 0.5 &&
                        std::abs(v->accel_ned_mps2().y()) < 0.5;
    if (t >= next_replace && steady) {
      stubs.back()->signal(SIGKILL);
      stubs.back()->wait(10.0);
      stubs.push_back(start_stub());
      next_replace += 40.0;
    }
    ASSERT_EQ(sim.wait(0.0), -1) << "the sim ended early:\n" << sim.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(status.last()) << sim.log();
  const msg::SimStatus last = *status.last();
  send(msg::SIM_COMMAND_STOP);
  EXPECT_EQ(sim.wait(30.0), 0) << sim.log();

  std::ostringstream table;
  for (const Usage& u : samples) {
    table << "  t " << u.t_s << " s: rss " << u.rss_kib << " KiB, threads " << u.threads << ", fds " << u.fds << "\n";
  }
  std::printf("soak %.0f s, %d controllers, %d resets, sim frame %llu:\n%s", duration_s, generation, resets,
              static_cast<unsigned long long>(last.frame()), table.str().c_str());
  // Flat after the first 20 s (DDS discovery, the first controller's matching).
  const Usage* base = nullptr;
  for (const Usage& u : samples) {
    if (u.t_s >= 20.0 && !base) base = &u;
    if (!base) continue;
    EXPECT_LT(u.rss_kib - base->rss_kib, 4096) << table.str();
    EXPECT_LE(std::abs(u.fds - base->fds), 2) << table.str();
    EXPECT_LE(std::abs(u.threads - base->threads), 2) << table.str();
  }
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(last.timeouts(), 0u) << sim.log();
  EXPECT_GT(last.frame(), 500u) << "flying since the last reset";
  for (int g = 0; g < generation; ++g) {
    const std::string log = stubs[static_cast<std::size_t>(g)]->log();
    // A replacement started in the air resumes the mission (one started while the sim is on
    // the ground after a reset takes off).
    if (g > 0 && log.find("joined in the air") != std::string::npos) {
      EXPECT_NE(log.find("resuming mission soak at leg"), std::string::npos) << "controller " << g << ":\n" << log;
    }
    EXPECT_EQ(log.find("ABORT"), std::string::npos) << "controller " << g << ":\n" << log;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evtol
