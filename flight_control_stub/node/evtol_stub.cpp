// evtol_stub: the flight-control stub as a DDS participant. One control cycle per
// SensorSample (a frame it has already answered gets the same answer again, so a
// lockstep sim's republished frame costs nothing and runs stay deterministic); a frame
// number that goes backwards (a sim RESET) restarts the controller. It may start
// before or after the sim: it just waits for samples. Prints its mode changes and any
// abort; writes the controller log (flight_control_stub/controller_log.h).
//
//   evtol_stub --controller FILE --mission FILE [--domain N] [--dds-profiles FILE]
//              [--vehicle ID] [--name NAME] [--ownership-strength N] [--log CSV]
//              [--exit-when-done] [--wall-s S] [--log-level LEVEL]
//              (evtol_stub --help says what each means)
// Exit 0: stopped by a signal, or the mission finished with --exit-when-done;
// 1: DDS failure, or aborted / not finished by --wall-s; 2: bad input.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "common/cli.h"
#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "flight_control_stub/controller_log.h"
#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/progress_log.h"
#include "idl/dds_context.h"
#include "idl/lockstep_responder.h"
#include "sim_core/math/units.h"
#include "idl/conversions.h"

namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
namespace fcs = evtol::fcs;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::string controller, mission, profiles, log, name = "evtol_stub";
  int domain = 0;
  std::uint32_t vehicle = 1;
  std::uint32_t ownership_strength = 0;  // exclusive ownership of the vehicle's commands
  bool exit_when_done = false;
  double wall_s = 0.0;
};

msg::FlightMode to_msg(fcs::Mode m) {
  switch (m) {
    case fcs::Mode::kOnGround: return msg::FLIGHT_MODE_ON_GROUND;
    case fcs::Mode::kTakeoff: return msg::FLIGHT_MODE_TAKEOFF;
    case fcs::Mode::kClimb: return msg::FLIGHT_MODE_CLIMB;
    case fcs::Mode::kHover: return msg::FLIGHT_MODE_HOVER;
    case fcs::Mode::kTransition: return msg::FLIGHT_MODE_TRANSITION;
    case fcs::Mode::kFixedWing: return msg::FLIGHT_MODE_FIXED_WING;
    case fcs::Mode::kDeceleration: return msg::FLIGHT_MODE_DECELERATION;
    case fcs::Mode::kBackTransition: return msg::FLIGHT_MODE_BACK_TRANSITION;
    case fcs::Mode::kDescent: return msg::FLIGHT_MODE_DESCENT;
    case fcs::Mode::kLanding: return msg::FLIGHT_MODE_LANDING;
  }
  return msg::FLIGHT_MODE_UNKNOWN;
}

class Stub : public DataReaderListener {
 public:
  Stub(const Options& o, fcs::ControllerConfig config, fcs::Mission mission, DataWriter* w, std::FILE* log)
      : o_(o), config_(std::move(config)), mission_(std::move(mission)), w_(w), log_(log) {
    restart();
  }

  void on_data_available(DataReader* reader) override {
    // Take and answer under one lock: DDS delivers on one receive thread per transport
    // (shared memory and UDP), and a sample taken first but handled second would look
    // like a frame from the past, which restarts the controller (a sim reset).
    std::lock_guard<std::mutex> lock(mutex_);
    msg::SensorSample s;
    SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.vehicle_id() != o_.vehicle) continue;
      msg::ActuatorCommand& answer = responder_.respond(
          s.frame(),
          [&](std::uint64_t last) {
            spdlog::warn("frame {} after {}: the sim was reset; the controller starts over", s.frame(), last);
            restart();
          },
          [&] {
            const fcs::ControllerOutput& out = fc_->step(evtol::from_msg(s));
            msg::ActuatorCommand c =
                evtol::to_msg(out.controls, o_.vehicle, s.frame(), s.sim_time_ns(), out.armed, o_.name);
            c.flight_mode(to_msg(out.mode));
            if (log_) fcs::write_controller_log_row(log_, s.frame(), *fc_);
            progress_.report(*fc_, out, mission_.name);
            return c;
          });
      w_->write(&answer);
    }
  }

  bool finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return fc_->telemetry().finished;
  }
  bool aborted() {
    std::lock_guard<std::mutex> lock(mutex_);
    return fc_->telemetry().abort_reason.has_value();
  }

 private:
  void restart() {
    fc_ = std::make_unique<fcs::FlightController>(config_, mission_);
    responder_.forget();
    progress_.reset();
  }

  Options o_;
  fcs::ControllerConfig config_;
  fcs::Mission mission_;
  DataWriter* w_;
  std::FILE* log_;
  std::mutex mutex_;
  std::unique_ptr<fcs::FlightController> fc_;
  evtol::lockstep::Responder<msg::ActuatorCommand> responder_;  // the answer rule (idl/lockstep_responder.h)
  fcs::ProgressLog progress_;
};

constexpr const char* kDescription =
    "The flight-control stub as a DDS participant: one control cycle per SensorSample of its vehicle, the "
    "ActuatorCommand for that frame back (a frame already answered gets the same answer again; a frame number "
    "that goes backwards, a sim reset, restarts the controller). It may start before or after the sim.";

constexpr const char* kFooter =
    "Exit codes: 0 stopped by a signal, or the mission finished with --exit-when-done; 1 DDS failure, or "
    "aborted / not finished by --wall-s; 2 bad input.";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  Options o;
  cli::App app("evtol_stub", kDescription, kFooter);
  app.add_option("--controller", o.controller, "controller config (config/controllers/*.yaml)")
      ->required()
      ->type_name("FILE");
  app.add_option("--mission", o.mission, "mission (config/missions/*.yaml)")->required()->type_name("FILE");
  app.add_dds_domain(o.domain);
  app.add_option("--dds-profiles", o.profiles,
                 "Fast DDS XML profiles (default: $EVTOL_DDS_PROFILES, else config/dds/evtol_loopback.xml)")
      ->type_name("FILE");
  app.add_option("--vehicle", o.vehicle, "vehicle_id to fly (default 1)")
      ->transform(cli::integer<std::uint32_t>())
      ->type_name("ID");
  app.add_option("--name", o.name, "DDS participant name, also the commands' controller field (default evtol_stub)")
      ->type_name("NAME");
  app.add_option("--ownership-strength", o.ownership_strength,
                 "the command writer's exclusive-ownership strength: the sim follows the strongest live "
                 "controller of its vehicle (a primary above a standby; default 0)")
      ->transform(cli::integer<std::uint32_t>())
      ->type_name("N");
  app.add_option("--log", o.log, "write the controller log (one row per control cycle) to this CSV file")
      ->type_name("CSV");
  app.add_flag("--exit-when-done", o.exit_when_done, "exit 0 once the mission has finished");
  app.add_option("--wall-s", o.wall_s,
                 "give up (exit 1) if the mission has not finished after S seconds of wall time (default 0: "
                 "no limit)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.add_log_level();
  app.parse_or_exit(argc, argv);
  spdlog::set_pattern("[%H:%M:%S.%e] [stub] [%l] %v");
  fcs::ControllerConfig config;
  fcs::Mission mission;
  try {
    config = fcs::load_controller_config(o.controller);
    mission = fcs::load_mission_file(o.mission);
    fcs::validate_mission(mission, config);
  } catch (const std::exception& e) {
    std::cerr << "evtol_stub: mission refused before take-off: " << e.what() << "\n";
    return 2;
  }
  std::FILE* log = nullptr;
  if (!o.log.empty()) {
    log = std::fopen(o.log.c_str(), "w");
    if (!log) {
      std::cerr << "evtol_stub: cannot write " << o.log << "\n";
      return 2;
    }
    fcs::write_controller_log_header(log);
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  int rc = 0;
  try {
    std::unique_ptr<Stub> stub;  // outlives the participant that calls it
    {
      evtol::dds::Participant p(o.profiles.empty() ? evtol::dds::default_profiles_file() : o.profiles, o.domain, o.name);
      DataWriter* w = p.writer(p.topic<msg::ActuatorCommandPubSubType>(evtol::dds::kActuatorsTopic),
                               evtol::dds::kActuatorsWriter, nullptr, [&](DataWriterQos& q) {
                                 q.ownership_strength().value = o.ownership_strength;
                               });
      stub = std::make_unique<Stub>(o, config, mission, w, log);
      p.reader(p.topic<msg::SensorSamplePubSubType>(evtol::dds::kSensorsTopic), evtol::dds::kSensorsReader, stub.get());
      spdlog::info("mission {} ({} legs) loaded; waiting for sensor samples on domain {}", mission.name,
                   mission.legs.size(), o.domain);
      const auto t0 = std::chrono::steady_clock::now();
      while (!g_stop.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (o.exit_when_done && stub->finished()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last answers go out
          break;
        }
        if (o.wall_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.wall_s) {
          spdlog::error("--wall-s {} reached before the mission finished", o.wall_s);
          rc = 1;
          break;
        }
      }
    }
    if (stub->aborted()) rc = 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    rc = 1;
  }
  if (log) std::fclose(log);
  return rc;
}
