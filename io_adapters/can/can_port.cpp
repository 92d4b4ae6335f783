#include "io_adapters/can/can_port.h"

#include <stdexcept>

#include "io_adapters/can/slcan_port.h"
#include "io_adapters/can/socketcan.h"
#include "io_adapters/link/open_link.h"

namespace evtol::can {

void check_can_port_spec(const std::string& spec, const std::string& role) {
  if (spec.rfind("socketcan:", 0) == 0) {
    if (spec.size() == 10) throw std::invalid_argument("CAN link '" + spec + "': expected socketcan:IFNAME, the name is empty");
    return;
  }
  if (spec.rfind("serial:", 0) != 0 && spec.rfind("pty:", 0) != 0) {
    throw std::invalid_argument("CAN link '" + spec + "': expected serial:DEVICE[:BAUD], pty:PATH or socketcan:IFNAME");
  }
  if (!role.empty() && role != "host" && role != "device") {
    throw std::invalid_argument("SLCAN role '" + role + "': expected host or device");
  }
  io::parse_link_spec(spec);
}

std::unique_ptr<CanPort> open_can_port(const std::string& spec, const std::string& role, int bitrate, int timeout_ms,
                                       const ByteLinkWrap& wrap) {
  check_can_port_spec(spec, role);
  if (spec.rfind("socketcan:", 0) == 0) return std::make_unique<SocketCanPort>(spec.substr(10));
  const bool device = role.empty() ? spec.rfind("pty:", 0) == 0 : role == "device";
  std::unique_ptr<io::ByteLink> link = io::open_link(spec, timeout_ms);
  if (wrap) link = wrap(std::move(link));
  return std::make_unique<SlcanPort>(std::move(link), device ? SlcanRole::kDevice : SlcanRole::kHost, bitrate);
}

}  // namespace evtol::can
