// mavlink_serial_adapter: evtol_sim's DDS topics <-> a flight controller speaking MAVLink
// v2 HIL on a serial port, a pseudo-terminal or TCP (io_adapters/link/open_link.h).
// Each SensorSample goes out as HIL_GPS (on a new fix), HIL_SENSOR, HIL_STATE_QUATERNION
// (from the latest VehicleState) and, once per sim second, SYSTEM_TIME and HEARTBEAT;
// each HIL_ACTUATOR_CONTROLS comes back as the ActuatorCommand for the frame it answers
// (io_adapters/mavlink/hil_session.h), through the YAML channel map. Lockstep, resend
// and reconnect: io_adapters/nodes/hil_bridge.h.
//
//   mavlink_serial_adapter --link SPEC --channel-map FILE --aircraft FILE [--domain N]
//       [--dds-profiles FILE] [--vehicle ID] [--name NAME] [--state-every N]
//       [--profile generic|px4|auto]
//       [--resend-ms MS] [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]
// --profile (io_adapters/mavlink/hil_session.h, docs/px4.md): auto (default) takes PX4's
// conventions when the peer's heartbeat says it is PX4.
// Exit 0: stopped by a signal or --wall-s; 1: DDS failure; 2: bad input.

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "common/cli.h"
#include "io_adapters/link/open_link.h"
#include "io_adapters/mavlink/hil_session.h"
#include "io_adapters/nodes/hil_bridge.h"
#include "idl/contract/actuator_layout.h"

namespace {

using evtol::adapters::BridgeAnswer;

struct MavlinkWire {
  using Link = evtol::io::ByteLink;
  using Payload = std::vector<std::uint8_t>;
  using Received = std::vector<std::uint8_t>;

  MavlinkWire(const evtol::adapters::BridgeOptions& o, evtol::mavlink::ChannelMap map, evtol::ActuatorLayout actuators,
              const evtol::mavlink::HilSessionConfig& config)
      : o_(o), session_(std::move(map), std::move(actuators), config) {}

  std::shared_ptr<Link> open(int timeout_ms) { return o_.wrap(evtol::io::open_link(o_.link, timeout_ms)); }
  Payload encode(const evtol::SensorFrame& s) { return session_.encode_sample(s, truth_ ? &*truth_ : nullptr); }
  // A resend is encoded afresh: new sequence numbers (the session knows the sample).
  Payload again(const evtol::SensorFrame& s, const Payload&) { return encode(s); }
  Payload replies() { return session_.take_replies(); }
  std::vector<BridgeAnswer> decode(const Received& bytes) {
    std::vector<BridgeAnswer> out;
    const evtol::mavlink::HilProfile before = session_.profile();
    for (const evtol::mavlink::HilAnswer& a : session_.receive(bytes)) {
      out.push_back({a.frame, a.sim_time_ns, a.command.controls, a.command.armed});
    }
    if (session_.profile() != before) {
      spdlog::info("the peer's heartbeat says PX4: PX4's simulator conventions (docs/operations/px4.md)");
    }
    return out;
  }
  void reset() { session_.reset(); }
  std::string status() const {
    const auto& s = session_.stats();
    const auto& p = session_.parser_stats();
    return fmt::format("profile {}; {} bytes sent, {} bytes received; stale {}, bad {}, by arrival {}, commands "
                       "acknowledged {}; crc errors {}, unknown ids {}, oversize {}, v1 frames {}, skipped bytes {}",
                       session_.profile() == evtol::mavlink::HilProfile::kPx4 ? "px4" : "generic", s.bytes_sent,
                       s.bytes_received, s.stale_answers, s.bad_answers, s.answers_by_arrival, s.commands_acked,
                       p.crc_errors, p.unknown_messages, p.oversize_payloads, p.v1_frames, p.skipped_bytes);
  }
  Received read(Link& link, int timeout_ms) {
    Received buf(4096);
    buf.resize(link.read(buf, timeout_ms));
    return buf;
  }
  void write(Link& link, const Payload& p) { link.write(p); }
  void lost(Link&) { session_.peer_lost(); }  // the session keeps the counts
  bool wants_state() const { return true; }
  void on_state(const evtol::VehicleTruth& t) { truth_ = t; }

 private:
  const evtol::adapters::BridgeOptions& o_;
  evtol::mavlink::HilSimSession session_;
  std::optional<evtol::VehicleTruth> truth_;
};

constexpr const char* kDescription =
    "evtol_sim's DDS topics <-> a flight controller speaking MAVLink v2 HIL: each SensorSample goes out as "
    "HIL_GPS (on a new fix), HIL_SENSOR, HIL_STATE_QUATERNION and, once per sim second, SYSTEM_TIME and "
    "HEARTBEAT; each HIL_ACTUATOR_CONTROLS comes back, through the channel map, as the ActuatorCommand for the "
    "frame it answers.";

constexpr const char* kFooter =
    "SPEC: serial:DEVICE[:BAUD] | pty:PATH | tcp-listen:HOST:PORT | tcp:HOST:PORT | udp:HOST:PORT | udp-bind:HOST:PORT\n"
    "Exit codes: 0 stopped by a signal or --wall-s; 1 DDS failure; 2 bad input.";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  evtol::adapters::BridgeOptions o;
  o.name = "mavlink_adapter";
  std::string channel_map, profile = "auto";
  int state_every = 1;
  cli::App app("mavlink_serial_adapter", kDescription, kFooter);
  evtol::adapters::add_bridge_options(app, o);
  app.add_option("--channel-map", channel_map, "MAVLink channel map (config/mavlink/*.yaml)")
      ->required()
      ->type_name("FILE");
  app.add_option("--state-every", state_every, "HIL_STATE_QUATERNION every N frames (default 1; 0: never)")
      ->transform(cli::integer(0))
      ->type_name("N");
  app.add_option("--profile", profile, "generic, px4 (PX4's simulator conventions) or auto (default: px4 when the "
                                      "peer's heartbeat says PX4)")
      ->check(CLI::IsMember({"generic", "px4", "auto"}))
      ->type_name("NAME");
  app.parse_or_exit(argc, argv);
  evtol::mavlink::HilSessionConfig config{state_every, 1.0, 1, 51};
  config.profile = profile == "px4"       ? evtol::mavlink::HilProfile::kPx4
                   : profile == "generic" ? evtol::mavlink::HilProfile::kGeneric
                                          : evtol::mavlink::HilProfile::kAuto;
  try {
    evtol::io::parse_link_spec(o.link);
  } catch (const std::invalid_argument& e) {
    app.fail(std::string("--link: ") + e.what());
  }
  evtol::adapters::check_bridge_options(app, o);
  spdlog::set_pattern("[%H:%M:%S.%e] [mavlink] [%l] %v");
  std::unique_ptr<MavlinkWire> wire;
  try {
    // The aircraft's actuators only: the adapter never builds the physics.
    wire = std::make_unique<MavlinkWire>(o, evtol::mavlink::load_channel_map(channel_map),
                                         evtol::load_actuator_layout(o.aircraft), config);
  } catch (const std::exception& e) {
    std::cerr << "mavlink_serial_adapter: " << e.what() << "\n";
    return 2;
  }
  return evtol::adapters::run_bridge(o, *wire);
}
