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
//       [--resend-ms MS] [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]
// Exit 0: stopped by a signal or --wall-s; 1: DDS failure; 2: bad input.

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "common/program_info.h"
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

  MavlinkWire(std::string spec, evtol::mavlink::ChannelMap map, evtol::ActuatorLayout actuators, int state_every)
      : spec_(std::move(spec)), session_(std::move(map), std::move(actuators), {state_every, 1.0, 1, 51}) {}

  std::shared_ptr<Link> open(int timeout_ms) { return evtol::io::open_link(spec_, timeout_ms); }
  Payload encode(const evtol::SensorFrame& s) { return session_.encode_sample(s, truth_ ? &*truth_ : nullptr); }
  std::vector<BridgeAnswer> decode(const Received& bytes) {
    std::vector<BridgeAnswer> out;
    for (const evtol::mavlink::HilAnswer& a : session_.receive(bytes)) {
      out.push_back({a.frame, a.sim_time_ns, a.command.controls, a.command.armed});
    }
    return out;
  }
  void reset() { session_.reset(); }
  std::string status() const {
    const auto& s = session_.stats();
    const auto& p = session_.parser_stats();
    return fmt::format("{} bytes sent, {} bytes received; stale {}, bad {}, crc errors {}, unknown ids {}, oversize "
                       "{}, v1 frames {}, skipped bytes {}",
                       s.bytes_sent, s.bytes_received, s.stale_answers, s.bad_answers, p.crc_errors, p.unknown_messages,
                       p.oversize_payloads, p.v1_frames, p.skipped_bytes);
  }
  Received read(Link& link, int timeout_ms) {
    Received buf(4096);
    buf.resize(link.read(buf, timeout_ms));
    return buf;
  }
  void write(Link& link, const Payload& p) { link.write(p); }
  void lost(Link&) {}  // the session keeps the counts
  bool wants_state() const { return true; }
  void on_state(const evtol::VehicleTruth& t) { truth_ = t; }

 private:
  std::string spec_;
  evtol::mavlink::HilSimSession session_;
  std::optional<evtol::VehicleTruth> truth_;
};

constexpr const char* kUsage =
    "usage: mavlink_serial_adapter --link SPEC --channel-map FILE --aircraft FILE [--domain N]\n"
    "         [--dds-profiles FILE] [--vehicle ID] [--name NAME] [--state-every N] [--resend-ms MS]\n"
    "         [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]\n"
    "       mavlink_serial_adapter --help | --version\n"
    "  SPEC: serial:DEVICE[:BAUD] | pty:PATH | tcp-listen:HOST:PORT | tcp:HOST:PORT\n";

[[noreturn]] void usage(const std::string& e) {
  std::cerr << "mavlink_serial_adapter: " << e << "\n" << kUsage;
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  evtol::program::handle_standard_flags(argc, argv, "mavlink_serial_adapter", kUsage);
  evtol::adapters::BridgeOptions o;
  o.name = "mavlink_adapter";
  std::string channel_map;
  int state_every = 1;
  evtol::adapters::parse_bridge_args(
      argc, argv, o,
      [&](const std::string& a, const std::function<std::string()>& value) {
        if (a == "--channel-map") channel_map = value();
        else if (a == "--state-every") state_every = std::stoi(value());
        else return false;
        return true;
      },
      usage);
  if (o.link.empty() || channel_map.empty() || o.aircraft.empty()) {
    usage("--link, --channel-map and --aircraft are required");
  }
  if (state_every < 0) usage("--state-every must be >= 0");
  if (const std::string e = evtol::program::set_log_level(o.level); !e.empty()) usage(e);
  spdlog::set_pattern("[%H:%M:%S.%e] [mavlink] [%l] %v");
  std::unique_ptr<MavlinkWire> wire;
  try {
    // The aircraft's actuators only: the adapter never builds the physics.
    wire = std::make_unique<MavlinkWire>(o.link, evtol::mavlink::load_channel_map(channel_map),
                                         evtol::load_actuator_layout(o.aircraft), state_every);
  } catch (const std::exception& e) {
    std::cerr << "mavlink_serial_adapter: " << e.what() << "\n";
    return 2;
  }
  return evtol::adapters::run_bridge(o, *wire);
}
