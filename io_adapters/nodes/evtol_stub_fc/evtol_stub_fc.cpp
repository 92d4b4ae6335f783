// evtol_stub_fc: the flight-control stub as a "flight controller" on the far side of a
// wire, speaking the MAVLink HIL an autopilot board speaks (issue 7's HIL chain:
// evtol_sim -> DDS -> mavlink_serial_adapter -> serial / pty / TCP -> this -> back), or
// CAN frames by a DBC over SLCAN (--protocol can: evtol_sim -> DDS -> can_adapter ->
// SLCAN -> this; io_adapters/can/can_hil.h, the sync frame ends a sample, the status
// frame ends the answer).
// No DDS here: with MAVLink it sees HIL_SENSOR and HIL_GPS only (io_adapters/mavlink/hil_receiver.h),
// runs one control cycle per HIL_SENSOR and answers it with HIL_ACTUATOR_CONTROLS
// carrying the same time_usec (PX4's lockstep convention), through the channel map's
// inverse. A HIL_SENSOR with the time it has just answered gets the same answer again;
// time going backwards (a sim reset) restarts the controller. HEARTBEAT once per sim
// second, with SAFETY_ARMED when armed.
//
//   evtol_stub_fc --controller FILE --mission FILE --link SPEC
//                 (--channel-map FILE | --protocol can --dbc FILE [--bitrate BPS] [--slcan-role host|device])
//                 [--frame-s S] [--log CSV] [--exit-when-done] [--wall-s S]
//                 [--connect-s S] [--log-level LEVEL]
//   SPEC: pty:PATH (the board end of a pseudo-terminal; the adapter opens PATH),
//         serial:DEVICE[:BAUD], tcp:HOST:PORT (PX4-style, to an adapter listening; MAVLink),
//         socketcan:IFNAME (CAN).
// The controller log's frame column is time / --frame-s (0.02, the sim's frame).
// Exit 0: stopped by a signal, or the mission finished with --exit-when-done;
// 1: aborted, link failure, or not finished by --wall-s; 2: bad input.

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/cli.h"
#include "flight_control_stub/controller_log.h"
#include "idl/lockstep_responder.h"
#include "io_adapters/can/can_hil.h"
#include "io_adapters/can/can_port.h"
#include "io_adapters/can/slcan.h"
#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/progress_log.h"
#include "io_adapters/link/open_link.h"
#include "io_adapters/mavlink/channel_map.h"
#include "io_adapters/mavlink/frame.h"
#include "io_adapters/mavlink/hil_receiver.h"
#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"

namespace {

namespace fcs = evtol::fcs;
namespace mav = evtol::mavlink;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::string controller, mission, channel_map, link, log, protocol = "mavlink", dbc, role;
  double frame_s = 0.02, wall_s = 0.0, connect_s = 30.0;
  int bitrate = 500000;
  bool exit_when_done = false;
};

constexpr const char* kDescription =
    "The flight-control stub as a flight controller on the far side of a wire: MAVLink HIL (HIL_SENSOR and "
    "HIL_GPS in, HIL_ACTUATOR_CONTROLS with the same time_usec out, through the channel map) or, with --protocol "
    "can, CAN frames by a DBC over SLCAN or SocketCAN. No DDS: mavlink_serial_adapter or can_adapter bridge it "
    "to evtol_sim.";

constexpr const char* kFooter =
    "SPEC: pty:PATH (the board end of a pseudo-terminal; the adapter opens PATH) | serial:DEVICE[:BAUD] | "
    "tcp:HOST:PORT (PX4-style, to an adapter listening; MAVLink) | socketcan:IFNAME (CAN).\n"
    "Exit codes: 0 stopped by a signal, or the mission finished with --exit-when-done; 1 aborted, link failure, "
    "or not finished by --wall-s; 2 bad input.";

// The flight controller behind the wire: bytes in, bytes out.
class WireController {
 public:
  WireController(const Options& o, fcs::ControllerConfig config, fcs::Mission mission, mav::ChannelMap map,
                 evtol::ActuatorLayout actuators, std::FILE* log)
      : o_(o), config_(std::move(config)), mission_(std::move(mission)), map_(std::move(map)),
        actuators_(std::move(actuators)), log_(log) {
    restart();
  }

  // The bytes to send back for what came in.
  std::vector<std::uint8_t> receive(std::span<const std::uint8_t> bytes) {
    std::vector<std::uint8_t> out;
    for (const mav::ParsedFrame& f : parser_.push(bytes)) {
      const std::uint32_t id = f.header.message_id;
      if (id == mav::hil_gps().id) {
        rx_->on_hil_gps(f.message);
      } else if (id == mav::hil_sensor().id) {
        const std::uint64_t t = f.message.get_u64("time_usec");
        const std::vector<std::uint8_t>& answer =
            mavlink_answers_.respond(t, [&](std::uint64_t last) { reset_by_sim(t, last); },
                                     [&] { return cycle(f.message, t); });
        out.insert(out.end(), answer.begin(), answer.end());
      }
    }
    return out;
  }

  bool finished() const { return fc_->telemetry().finished; }
  bool aborted() const { return fc_->telemetry().abort_reason.has_value(); }
  const mav::ParserStats& parser_stats() const { return parser_.stats(); }

  // CAN: one control cycle per complete sample; the command frames for it.
  std::vector<evtol::can::CanFrame> can_cycle(evtol::can::CanFcSession& session, const evtol::can::CanFrame& f) {
    const std::optional<evtol::SensorFrame> got = session.receive(f);
    if (!got) return {};
    const std::uint64_t t = static_cast<std::uint64_t>(got->time_ns / 1000);
    return can_answers_.respond(t, [&](std::uint64_t last) { reset_by_sim(t, last); }, [&] {
      evtol::SensorFrame s = *got;
      s.frame = static_cast<std::uint64_t>(std::llround(static_cast<double>(s.time_ns) * 1e-9 / o_.frame_s));
      const fcs::ControllerOutput& out = fc_->step(s);
      if (log_) fcs::write_controller_log_row(log_, s.frame, *fc_);
      progress_.report(*fc_, out, mission_.name);
      return session.encode_command(out.controls, out.armed, t);
    });
  }

 private:
  void restart() {
    fc_ = std::make_unique<fcs::FlightController>(config_, mission_);
    rx_ = std::make_unique<mav::HilReceiver>();
    mavlink_answers_.forget();
    can_answers_.forget();
    progress_.reset();
    next_heartbeat_ns_ = 0;
  }

  void reset_by_sim(std::uint64_t t_usec, std::uint64_t last_usec) {
    spdlog::warn("sample time {} us after {} us: the sim was reset; the controller starts over", t_usec, last_usec);
    restart();
  }

  // One control cycle for a HIL_SENSOR: the frames to send (a HEARTBEAT once per sim
  // second, HIL_ACTUATOR_CONTROLS).
  std::vector<std::uint8_t> cycle(const mav::Message& hil_sensor, std::uint64_t t_usec) {
    evtol::SensorFrame s = rx_->on_hil_sensor(hil_sensor);
    s.frame = static_cast<std::uint64_t>(std::llround(static_cast<double>(s.time_ns) * 1e-9 / o_.frame_s));
    const fcs::ControllerOutput& out = fc_->step(s);
    std::vector<std::uint8_t> bytes;
    if (s.time_ns >= next_heartbeat_ns_) {
      mav::Message h(mav::heartbeat());
      h.set("type", 21);       // MAV_TYPE_VTOL_TILTROTOR
      h.set("autopilot", 0);   // MAV_AUTOPILOT_GENERIC
      h.set("base_mode", 1 + 32 + (out.armed ? 128 : 0));  // custom mode, HIL, armed
      h.set("system_status", out.armed ? 4 : 3);           // active / standby
      h.set("mavlink_version", 3);
      append(bytes, h);
      next_heartbeat_ns_ = s.time_ns + 1000000000;
    }
    const mav::Message cmd = mav::encode_actuator_controls(map_, out.controls, out.armed, t_usec);
    append(bytes, cmd);
    check_carried(cmd, out);
    if (log_) fcs::write_controller_log_row(log_, s.frame, *fc_);
    progress_.report(*fc_, out, mission_.name);
    return bytes;
  }

  void append(std::vector<std::uint8_t>& bytes, const mav::Message& m) {
    const std::vector<std::uint8_t> f = mav::encode_v2(m, seq_.next(), 1, 1);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }

  // A channel map that cannot carry what the controller commands is said once, loudly.
  void check_carried(const mav::Message& cmd, const fcs::ControllerOutput& out) {
    if (warned_map_ || !out.armed) return;
    const mav::MappedCommand back = mav::map_actuator_controls(map_, cmd, actuators_);
    const auto& u = out.controls;
    for (std::size_t i = 0; i < u.rotor_collective_rad.size(); ++i) {
      const double dc = std::abs(back.controls.rotor_collective_rad[i] - u.rotor_collective_rad[i]);
      const double dt = std::abs(back.controls.tilt_cmd_rad[i] - u.tilt_cmd_rad[i]);
      const double dw = std::abs(back.controls.rotor_speed_radps[i] - u.rotor_speed_radps[i]);
      if (dc > 1e-4 || dt > 1e-4 || dw > 0.01) {
        spdlog::error("the channel map cannot carry rotor {}'s command (collective {:.2f} deg, tilt {:.2f} deg, speed "
                      "{:.1f} rad/s arrive as {:.2f}, {:.2f}, {:.1f})",
                      i, evtol::rad_to_deg(u.rotor_collective_rad[i]), evtol::rad_to_deg(u.tilt_cmd_rad[i]),
                      u.rotor_speed_radps[i], evtol::rad_to_deg(back.controls.rotor_collective_rad[i]),
                      evtol::rad_to_deg(back.controls.tilt_cmd_rad[i]), back.controls.rotor_speed_radps[i]);
        warned_map_ = true;
        return;
      }
    }
  }

  Options o_;
  fcs::ControllerConfig config_;
  fcs::Mission mission_;
  mav::ChannelMap map_;
  evtol::ActuatorLayout actuators_;
  std::FILE* log_;
  std::unique_ptr<fcs::FlightController> fc_;
  std::unique_ptr<mav::HilReceiver> rx_;
  mav::Parser parser_;
  mav::SequenceCounter seq_;
  // The answer rule (idl/lockstep_responder.h), keyed by the sample time in us.
  evtol::lockstep::Responder<std::vector<std::uint8_t>> mavlink_answers_;
  evtol::lockstep::Responder<std::vector<evtol::can::CanFrame>> can_answers_;
  std::int64_t next_heartbeat_ns_ = 0;
  bool warned_map_ = false;
  fcs::ProgressLog progress_;
};

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  Options o;
  cli::App app("evtol_stub_fc", kDescription, kFooter);
  app.add_option("--controller", o.controller, "controller config (config/controllers/*.yaml)")
      ->required()
      ->type_name("FILE");
  app.add_option("--mission", o.mission, "mission (config/missions/*.yaml)")->required()->type_name("FILE");
  app.add_option("--link", o.link, "the wire (SPEC below)")->required()->type_name("SPEC");
  app.add_option("--channel-map", o.channel_map, "MAVLink channel map (config/mavlink/*.yaml; required with MAVLink)")
      ->type_name("FILE");
  app.add_option("--protocol", o.protocol, "mavlink (default) or can")
      ->check(cli::one_of({"mavlink", "can"}))
      ->type_name("mavlink|can");
  app.add_option("--dbc", o.dbc, "CAN frame layout (config/can/*.dbc; required with --protocol can)")
      ->type_name("FILE");
  app.add_option("--bitrate", o.bitrate, "CAN bit rate in bit/s (default 500000)")
      ->transform(cli::integer())
      ->type_name("BPS");
  app.add_option("--slcan-role", o.role,
                 "SLCAN seat: device (default on a pty: we play the dongle) or host (default on a serial port)")
      ->check(cli::one_of({"host", "device"}))
      ->type_name("host|device");
  app.add_option("--frame-s", o.frame_s,
                 "the sim's frame in seconds, for the controller log's frame column (time / S; default 0.02)")
      ->transform(cli::positive())
      ->type_name("S");
  app.add_option("--log", o.log, "write the controller log (one row per control cycle) to this CSV file")
      ->type_name("CSV");
  app.add_flag("--exit-when-done", o.exit_when_done, "exit 0 once the mission has finished");
  app.add_option("--wall-s", o.wall_s,
                 "give up (exit 1) if the mission has not finished after S seconds of wall time (default 0: "
                 "no limit)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.add_option("--connect-s", o.connect_s, "seconds to wait for the link to open, 0-1e6 (default 30)")
      ->transform(cli::number(0.0, 1e6))
      ->type_name("S");
  app.add_log_level();
  app.parse_or_exit(argc, argv);
  if (o.protocol == "mavlink" && o.channel_map.empty()) app.fail("--channel-map is required with MAVLink");
  if (o.protocol == "can" && o.dbc.empty()) app.fail("--dbc is required with --protocol can");
  try {
    if (o.protocol == "can") {
      evtol::can::check_can_port_spec(o.link, o.role);
    } else {
      evtol::io::parse_link_spec(o.link);
    }
  } catch (const std::invalid_argument& e) {
    app.fail(std::string("--link: ") + e.what());
  }
  spdlog::set_pattern("[%H:%M:%S.%e] [stub-fc] [%l] %v");
  fcs::ControllerConfig config;
  fcs::Mission mission;
  mav::ChannelMap map;
  evtol::ActuatorLayout actuators;
  std::unique_ptr<evtol::can::CanHilLayout> layout;
  try {
    config = fcs::load_controller_config(o.controller);
    mission = fcs::load_mission_file(o.mission);
    fcs::validate_mission(mission, config);
    actuators = evtol::load_actuator_layout(config.aircraft_file);  // not the physics: its actuators
    if (o.protocol == "can") {
      layout = std::make_unique<evtol::can::CanHilLayout>(evtol::can::load_dbc(o.dbc), actuators.rotor_count(),
                                                           actuators.control_surface_count());
      evtol::can::slcan_bitrate_command(o.bitrate);
    } else {
      map = mav::load_channel_map(o.channel_map);
    }
    if (!layout && (map.rotors != actuators.rotor_count() || map.surfaces != actuators.control_surface_count())) {
      throw std::invalid_argument(o.channel_map + ": a map for " + std::to_string(map.rotors) + " rotors and " +
                                  std::to_string(map.surfaces) + " surfaces; the aircraft has " +
                                  std::to_string(actuators.rotor_count()) + " and " +
                                  std::to_string(actuators.control_surface_count()));
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_stub_fc: mission refused before take-off: " << e.what() << "\n";
    return 2;
  }
  std::FILE* log = nullptr;
  if (!o.log.empty()) {
    log = std::fopen(o.log.c_str(), "w");
    if (!log) {
      std::cerr << "evtol_stub_fc: cannot write " << o.log << "\n";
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
    WireController wc(o, config, mission, map, actuators, log);
    std::unique_ptr<evtol::io::ByteLink> link;
    std::unique_ptr<evtol::can::CanPort> can_port;
    std::unique_ptr<evtol::can::CanFcSession> can_session;
    if (layout) {
      // A board with a CAN port behind a pty plays the dongle (device seat); on a real
      // serial port it is the host of its dongle; or a kernel CAN interface.
      can_port = evtol::can::open_can_port(o.link, o.role, o.bitrate, static_cast<int>(o.connect_s * 1000));
      can_session = std::make_unique<evtol::can::CanFcSession>(*layout);
    } else {
      link = evtol::io::open_link(o.link, static_cast<int>(o.connect_s * 1000));
    }
    spdlog::info("mission {} ({} legs) loaded; flight controller on {} ({})", mission.name, mission.legs.size(),
                 can_port ? can_port->describe() : link->describe(), can_port ? "CAN" : "MAVLink");
    const auto t0 = Clock::now();
    std::optional<Clock::time_point> done_at;
    std::uint8_t buf[4096];
    while (!g_stop.load()) {
      if (can_port) {
        std::vector<evtol::can::CanFrame> out;
        for (const evtol::can::CanFrame& f : can_port->receive(20)) {
          const std::vector<evtol::can::CanFrame> answer = wc.can_cycle(*can_session, f);
          out.insert(out.end(), answer.begin(), answer.end());
        }
        can_port->send(out);
      } else {
        const std::size_t n = link->read(buf, 20);
        if (n > 0) {
          const std::vector<std::uint8_t> out = wc.receive({buf, n});
          if (!out.empty()) link->write(out);
        }
      }
      const auto now = Clock::now();
      if (o.exit_when_done && wc.finished()) {
        if (!done_at) done_at = now;
        if (now - *done_at > std::chrono::milliseconds(300)) break;  // the last answers are out
      }
      if (o.wall_s > 0 && std::chrono::duration<double>(now - t0).count() > o.wall_s) {
        spdlog::error("--wall-s {} reached before the mission finished", o.wall_s);
        rc = 1;
        break;
      }
    }
    if (can_port) {
      const evtol::can::CanPortStats p = can_port->port_stats();
      const evtol::can::CanHilStats& c = can_session->stats();
      spdlog::info("link done: {} frames, bad lines {}, unknown ids {}, wrong lengths {}, saturated {}",
                   p.frames_received, p.bad_input, c.unknown_ids, c.wrong_lengths, c.saturated);
    } else {
      const mav::ParserStats& p = wc.parser_stats();
      spdlog::info("link done: {} frames, crc errors {}, unknown ids {}, skipped bytes {}", p.frames, p.crc_errors,
                   p.unknown_messages, p.skipped_bytes);
    }
    if (wc.aborted()) rc = 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    rc = 1;
  }
  if (log) std::fclose(log);
  return rc;
}
