// flightgear_bridge: VehicleState -> FlightGear's native FDM packet (version 24, 408 bytes,
// network byte order; io_adapters/flightgear/net_fdm.h) over UDP, so a FlightGear on this
// or another machine draws the flight:
//   fgfs --fdm=null --native-fdm=socket,in,50,127.0.0.1,5502,udp
// One packet per --every frames of sim time (default 1: 50 Hz at the paper's 20 ms frame).
// --origin LAT_DEG,LON_DEG,ALT_M draws the sim's NED origin at that point instead of the
// scenario's origin (which the samples carry), e.g. on the scenery FlightGear has.
// A pluggable client: start and stop it at any time; it never writes to the sim.
// Usage: `flightgear_bridge --help` (the options: main() below).
// Exit 0: stopped by a signal or --wall-s, or --help / --version; 1: DDS failure; 2: bad input.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "common/cli.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "io_adapters/flightgear/net_fdm.h"
#include "io_adapters/flightgear/origin_option.h"
#include "io_adapters/nodes/client_args.h"
#include "io_adapters/link/udp_link.h"
#include "idl/conversions.h"

namespace {

using namespace eprosima::fastdds::dds;
std::atomic<bool> g_stop{false};

struct Options {
  evtol::node::ClientOptions c = evtol::node::client_defaults("flightgear_bridge");
  std::string host = "127.0.0.1";
  int port = 5502, every = 1;
  std::uint32_t vehicle = 1;
  std::optional<evtol::GeodeticOrigin> origin;  // --origin; none: the scenario's
};

constexpr const char* kDescription =
    "Sends the VehicleState of one vehicle as FlightGear's FGNetFDM v24 over UDP, for\n"
    "  fgfs --fdm=null --native-fdm=socket,in,50,127.0.0.1,5502,udp\n"
    "A pluggable client: start and stop it at any time; it never writes to the sim.";

constexpr const char* kFooter = "Exit codes: 0 stopped by a signal or --wall-s; 1 DDS failure; 2 bad input.";

class Bridge : public DataReaderListener {
 public:
  Bridge(const Options& o, std::unique_ptr<evtol::io::UdpLink> link) : o_(o), link_(std::move(link)) {}
  void on_data_available(DataReader* reader) override {
    evtol_msgs::msg::VehicleState v;
    SampleInfo info;
    while (reader->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || v.vehicle_id() != o_.vehicle) continue;
      if (v.frame() % static_cast<std::uint64_t>(o_.every) != 0 || (have_ && v.frame() == last_frame_)) continue;
      evtol::flightgear::NetFdmExtras x;
      x.weight_on_wheels = v.weight_on_wheels();
      x.agl_m = -v.position_ned_m().z();  // above the origin's ground (flat field)
      x.render_origin = o_.origin;
      const auto packet = evtol::flightgear::encode_net_fdm(evtol::from_msg(v), x);
      try {
        link_->write(packet);
        ++sent_;
      } catch (const evtol::io::LinkError& e) {
        ++failed_;
        if (failed_ == 1) spdlog::warn("{}", e.what());
      }
      last_frame_ = v.frame();
      have_ = true;
    }
  }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  Options o_;
  std::unique_ptr<evtol::io::UdpLink> link_;
  std::atomic<std::uint64_t> sent_{0}, failed_{0};
  std::uint64_t last_frame_ = 0;
  bool have_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  Options o;
  cli::App app("flightgear_bridge", kDescription, kFooter);
  app.add_option("--host", o.host, "where fgfs listens (default 127.0.0.1)")->type_name("IPV4");
  app.add_option("--port", o.port, "its UDP port (default 5502)")->transform(cli::integer(1, 65535))->type_name("N");
  app.add_option("--every", o.every, "one packet every N sim frames (default 1)")->transform(cli::integer(1))->type_name("N");
  app.add_option_function<std::string>(
         "--origin",
         [&o](const std::string& text) {
           try {
             o.origin = evtol::flightgear::parse_origin(text);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--origin", e.what());
           }
         },
         "draw the sim's NED origin at this point (degrees, degrees, metres MSL) instead of the scenario's "
         "origin, e.g. on scenery FlightGear has: --origin 37.6189,-122.3750,4 is KSFO, the area Debian's "
         "flightgear-data-base ships")
      ->type_name("LAT_DEG,LON_DEG,ALT_M");
  app.add_option("--vehicle", o.vehicle, "vehicle_id to draw (default 1)")
      ->transform(cli::integer<std::uint32_t>())
      ->type_name("ID");
  evtol::node::add_client_options(app, o.c);
  app.parse_or_exit(argc, argv);
  spdlog::set_pattern("[%H:%M:%S.%e] [flightgear] [%l] %v");
  std::unique_ptr<evtol::io::UdpLink> link;
  try {
    link = evtol::io::UdpLink::to(o.host, o.port);
  } catch (const std::exception& e) {
    std::cerr << "flightgear_bridge: " << e.what() << "\n";
    return 2;
  }
  evtol::node::stop_on_signals(g_stop);
  try {
    std::unique_ptr<Bridge> bridge;
    {
      evtol::dds::Participant p(o.c.profiles_file(), o.c.domain, o.c.name);
      bridge = std::make_unique<Bridge>(o, std::move(link));
      p.reader(p.topic<evtol_msgs::msg::VehicleStatePubSubType>(evtol::dds::kStateTopic), evtol::dds::kStateReader,
               bridge.get());
      spdlog::info("VehicleState of vehicle {} on domain {} -> FGNetFDM v24 to {}:{} every {} frames, drawn at {}",
                   o.vehicle, o.c.domain, o.host, o.port, o.every,
                   o.origin ? fmt::format("--origin {},{},{}", o.origin->latitude_deg, o.origin->longitude_deg,
                                          o.origin->altitude_msl_m)
                            : std::string("the scenario's origin"));
      evtol::node::wait_for_stop(g_stop, o.c.wall_s);
    }
    spdlog::info("done: {} packets sent, {} failed", bridge->sent(), bridge->failed());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
