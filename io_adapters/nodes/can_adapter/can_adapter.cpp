// can_adapter: evtol_sim's DDS topics <-> a flight controller on CAN, the frame layout
// from a DBC file (io_adapters/can/can_hil.h, config/can/paper_evtol.dbc), over SLCAN on a
// serial port or pseudo-terminal (a USB-CAN dongle such as CANable) or a SocketCAN
// interface (io_adapters/can/can_port.h). Each SensorSample goes out as the DBC's sensor
// frames due at that sample time and the sync frame; each complete command set (its
// status frame last) comes back as the ActuatorCommand for the frame whose sample time it
// answers. Lockstep, resend and reconnect: io_adapters/nodes/hil_bridge.h.
//
//   can_adapter --link SPEC --dbc FILE --aircraft FILE [--slcan-role host|device]
//       [--bitrate BPS] [--domain N] [--dds-profiles FILE] [--vehicle ID] [--name NAME]
//       [--resend-ms MS] [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]
//   SPEC: serial:DEVICE[:BAUD] (SLCAN to a dongle: host seat by default), pty:PATH (we play
//         the dongle for a host on PATH, e.g. python-can: device seat by default), or
//         socketcan:IFNAME (a kernel CAN interface: can0, or slcan0 from slcand).
// Exit 0: stopped by a signal or --wall-s; 1: DDS failure; 2: bad input (a DBC error
// names the file and line).

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "common/program_info.h"
#include "io_adapters/can/can_hil.h"
#include "io_adapters/can/can_port.h"
#include "io_adapters/can/slcan.h"
#include "io_adapters/nodes/hil_bridge.h"
#include "idl/contract/actuator_layout.h"

namespace {

using evtol::adapters::BridgeAnswer;

struct CanWire {
  using Link = evtol::can::CanPort;
  using Payload = std::vector<evtol::can::CanFrame>;
  using Received = std::vector<evtol::can::CanFrame>;

  CanWire(std::string spec, std::string role, int bitrate, const evtol::can::CanHilLayout& layout,
          evtol::ActuatorLayout actuators)
      : spec_(std::move(spec)), role_(std::move(role)), bitrate_(bitrate), session_(layout, std::move(actuators)) {}

  std::shared_ptr<Link> open(int timeout_ms) { return evtol::can::open_can_port(spec_, role_, bitrate_, timeout_ms); }
  Payload encode(const evtol::SensorFrame& s) { return session_.encode_sample(s); }
  std::vector<BridgeAnswer> decode(const Received& frames) {
    std::vector<BridgeAnswer> out;
    for (const evtol::can::CanAnswer& a : session_.receive(frames)) out.push_back({a.frame, a.sim_time_ns, a.controls, a.armed});
    return out;
  }
  void reset() { session_.reset(); }
  std::string status() const {
    const auto& s = session_.stats();
    return fmt::format("{} frames sent, {} frames received; stale {}, incomplete {}, unknown ids {}, wrong lengths {}, "
                       "saturated {}, bad lines {}, BEL errors {}",
                       s.frames_sent, s.frames_received, s.stale_answers, s.incomplete_answers, s.unknown_ids,
                       s.wrong_lengths, s.saturated, lost_.bad_input + current_bad_.load(),
                       lost_.errors_received + current_errors_.load());
  }
  Received read(Link& link, int timeout_ms) {
    Received got = link.receive(timeout_ms);
    current_bad_ = link.port_stats().bad_input;  // read() runs unlocked: atomics for status()
    current_errors_ = link.port_stats().errors_received;
    return got;
  }
  void write(Link& link, const Payload& p) { link.send(p); }
  void lost(Link&) {  // may run on the DDS thread: the atomics, not the port
    lost_.bad_input += current_bad_.load();
    lost_.errors_received += current_errors_.load();
    current_bad_ = 0;
    current_errors_ = 0;
  }
  bool wants_state() const { return false; }
  void on_state(const evtol::VehicleTruth&) {}

 private:
  std::string spec_, role_;
  int bitrate_;
  evtol::can::CanSimSession session_;
  evtol::can::CanPortStats lost_;
  std::atomic<std::uint64_t> current_bad_{0}, current_errors_{0};
};

constexpr const char* kUsage =
    "usage: can_adapter --link SPEC --dbc FILE --aircraft FILE [--slcan-role host|device] [--bitrate BPS]\n"
    "         [--domain N] [--dds-profiles FILE] [--vehicle ID] [--name NAME] [--resend-ms MS]\n"
    "         [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]\n"
    "       can_adapter --help | --version\n"
    "  SPEC: serial:DEVICE[:BAUD] | pty:PATH | socketcan:IFNAME\n";

[[noreturn]] void usage(const std::string& e) {
  std::cerr << "can_adapter: " << e << "\n" << kUsage;
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  evtol::program::handle_standard_flags(argc, argv, "can_adapter", kUsage);
  evtol::adapters::BridgeOptions o;
  o.name = "can_adapter";
  std::string dbc, role;
  int bitrate = 500000;
  evtol::adapters::parse_bridge_args(
      argc, argv, o,
      [&](const std::string& a, const std::function<std::string()>& value) {
        if (a == "--dbc") dbc = value();
        else if (a == "--slcan-role") role = value();
        else if (a == "--bitrate") bitrate = std::stoi(value());
        else return false;
        return true;
      },
      usage);
  if (o.link.empty() || dbc.empty() || o.aircraft.empty()) usage("--link, --dbc and --aircraft are required");
  if (!role.empty() && role != "host" && role != "device") usage("--slcan-role: expected host or device");
  if (o.link.rfind("serial:", 0) != 0 && o.link.rfind("pty:", 0) != 0 && o.link.rfind("socketcan:", 0) != 0) {
    usage("--link: expected serial:DEVICE[:BAUD], pty:PATH or socketcan:IFNAME");
  }
  if (const std::string e = evtol::program::set_log_level(o.level); !e.empty()) usage(e);
  spdlog::set_pattern("[%H:%M:%S.%e] [can] [%l] %v");
  std::unique_ptr<evtol::can::CanHilLayout> layout;
  std::unique_ptr<CanWire> wire;
  try {
    // The aircraft's actuators only: the adapter never builds the physics.
    evtol::ActuatorLayout actuators = evtol::load_actuator_layout(o.aircraft);
    layout = std::make_unique<evtol::can::CanHilLayout>(evtol::can::load_dbc(dbc), actuators.rotor_count(),
                                                         actuators.control_surface_count());
    evtol::can::slcan_bitrate_command(bitrate);
    wire = std::make_unique<CanWire>(o.link, role, bitrate, *layout, std::move(actuators));
  } catch (const std::exception& e) {
    std::cerr << "can_adapter: " << e.what() << "\n";
    return 2;
  }
  return evtol::adapters::run_bridge(o, *wire);
}
