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
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "common/cli.h"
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

  CanWire(const evtol::adapters::BridgeOptions& o, std::string role, int bitrate, const evtol::can::CanHilLayout& layout,
          evtol::ActuatorLayout actuators)
      : o_(o), spec_(o.link), role_(std::move(role)), bitrate_(bitrate), session_(layout, std::move(actuators)) {}

  std::shared_ptr<Link> open(int timeout_ms) {
    return evtol::can::open_can_port(spec_, role_, bitrate_, timeout_ms,
                                     [this](std::unique_ptr<evtol::io::ByteLink> l) { return o_.wrap(std::move(l)); });
  }
  Payload encode(const evtol::SensorFrame& s) { return session_.encode_sample(s); }
  Payload again(const evtol::SensorFrame&, const Payload& sent) { return sent; }  // CAN has no sequence numbers
  Payload replies() { return {}; }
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
                       lost_.errors_received + current_errors_.load()) +
           (bus_load_fps_ > 0.0 ? fmt::format("; bus load: {} foreign frames", load_frames_.load()) : std::string());
  }
  Received read(Link& link, int timeout_ms) {
    Received got = link.receive(timeout_ms);
    current_bad_ = link.port_stats().bad_input;  // read() runs unlocked: atomics for status()
    current_errors_ = link.port_stats().errors_received;
    return got;
  }
  void write(Link& link, const Payload& p) {
    if (bus_load_fps_ <= 0.0) return link.send(p);
    // Foreign traffic on the bus (--bus-load-fps): frames of an extended id no DBC of ours
    // uses, at the rate asked in wall time, sent with the sample's frames.
    const auto now = std::chrono::steady_clock::now();
    if (last_load_ == std::chrono::steady_clock::time_point{}) last_load_ = now;
    load_due_ += bus_load_fps_ * std::chrono::duration<double>(now - last_load_).count();
    last_load_ = now;
    Payload out = p;
    for (; load_due_ >= 1.0; load_due_ -= 1.0) {
      evtol::can::CanFrame f;
      f.id = kBusLoadId;
      f.extended = true;
      f.len = 8;
      for (int i = 0; i < 8; ++i) f.data[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(load_frames_ >> (8 * i));
      ++load_frames_;
      out.push_back(f);
    }
    link.send(out);
  }
  void set_bus_load(double fps) { bus_load_fps_ = fps; }
  std::uint64_t bus_load_frames() const { return load_frames_; }
  void lost(Link&) {  // may run on the DDS thread: the atomics, not the port
    lost_.bad_input += current_bad_.load();
    lost_.errors_received += current_errors_.load();
    current_bad_ = 0;
    current_errors_ = 0;
  }
  bool wants_state() const { return false; }
  void on_state(const evtol::VehicleTruth&) {}

 private:
  const evtol::adapters::BridgeOptions& o_;
  std::string spec_, role_;
  int bitrate_;
  evtol::can::CanSimSession session_;
  evtol::can::CanPortStats lost_;
  std::atomic<std::uint64_t> current_bad_{0}, current_errors_{0};
  static constexpr std::uint32_t kBusLoadId = 0x1FFFFF00;
  double bus_load_fps_ = 0.0, load_due_ = 0.0;
  std::chrono::steady_clock::time_point last_load_{};
  std::atomic<std::uint64_t> load_frames_{0};
};

constexpr const char* kDescription =
    "evtol_sim's DDS topics <-> a flight controller on CAN, the frame layout from a DBC file: each SensorSample "
    "goes out as the DBC's sensor frames due at that sample time and the sync frame; each complete command set "
    "(its status frame last) comes back as the ActuatorCommand for the frame whose sample time it answers.";

constexpr const char* kFooter =
    "SPEC: serial:DEVICE[:BAUD] (SLCAN to a dongle: host seat by default) | pty:PATH (we play the dongle for a "
    "host on PATH, e.g. python-can: device seat by default) | socketcan:IFNAME (a kernel CAN interface: can0, or "
    "slcan0 from slcand)\n"
    "Exit codes: 0 stopped by a signal or --wall-s; 1 DDS failure; 2 bad input (a DBC error names the file and "
    "line).";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  evtol::adapters::BridgeOptions o;
  o.name = "can_adapter";
  std::string dbc, role;
  int bitrate = 500000;
  cli::App app("can_adapter", kDescription, kFooter);
  evtol::adapters::add_bridge_options(app, o);
  app.add_option("--dbc", dbc, "the CAN frame layout (config/can/*.dbc)")->required()->type_name("FILE");
  app.add_option("--slcan-role", role, "SLCAN seat, host or device (default: by SPEC, below)")
      ->check(cli::one_of({"host", "device"}))
      ->type_name("host|device");
  app.add_option("--bitrate", bitrate, "CAN bit rate in bit/s (default 500000)")->transform(cli::integer())->type_name("BPS");
  double bus_load_fps = 0.0;
  app.add_option("--bus-load-fps", bus_load_fps,
                 "test a busy bus: add N foreign frames a second (extended id 0x1FFFFF00) to the traffic (default 0)")
      ->transform(cli::number(0.0, 100000.0))
      ->type_name("N");
  app.parse_or_exit(argc, argv);
  try {
    evtol::can::check_can_port_spec(o.link, role);
  } catch (const std::invalid_argument& e) {
    app.fail(std::string("--link: ") + e.what());
  }
  evtol::adapters::check_bridge_options(app, o);
  if (o.impair.any() && o.link.rfind("socketcan:", 0) == 0) {
    app.fail("--impair-*: a bad wire is made on SLCAN's bytes; a SocketCAN interface has none (use serial: or pty:)");
  }
  spdlog::set_pattern("[%H:%M:%S.%e] [can] [%l] %v");
  std::unique_ptr<evtol::can::CanHilLayout> layout;
  std::unique_ptr<CanWire> wire;
  try {
    // The aircraft's actuators only: the adapter never builds the physics.
    evtol::ActuatorLayout actuators = evtol::load_actuator_layout(o.aircraft);
    layout = std::make_unique<evtol::can::CanHilLayout>(evtol::can::load_dbc(dbc), actuators.rotor_count(),
                                                         actuators.control_surface_count());
    evtol::can::slcan_bitrate_command(bitrate);
    wire = std::make_unique<CanWire>(o, role, bitrate, *layout, std::move(actuators));
    wire->set_bus_load(bus_load_fps);
  } catch (const std::exception& e) {
    std::cerr << "can_adapter: " << e.what() << "\n";
    return 2;
  }
  return evtol::adapters::run_bridge(o, *wire);
}
