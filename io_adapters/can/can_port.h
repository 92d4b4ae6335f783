#pragma once
// A CAN interface the adapters send frames on and receive frames from: SLCAN on a byte
// link (slcan_port.h) or a SocketCAN raw socket (socketcan.h), opened from a spec:
//   serial:DEVICE[:BAUD] | pty:PATH   SLCAN (see SlcanRole for the seat)
//   socketcan:IFNAME                  a kernel CAN interface (can0, vcan0, slcan0), FD on
// Throws io::LinkError when it cannot be opened, std::invalid_argument for a bad spec.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io_adapters/can/can_frame.h"
#include "io_adapters/link/byte_link.h"

namespace evtol::can {

struct CanPortStats {
  std::uint64_t frames_received = 0, bad_input = 0, errors_received = 0;
};

class CanPort {
 public:
  virtual ~CanPort() = default;
  virtual void send(const std::vector<CanFrame>& frames) = 0;         // throws io::LinkError
  virtual std::vector<CanFrame> receive(int timeout_ms) = 0;          // throws io::LinkError when gone
  virtual CanPortStats port_stats() const = 0;
  virtual std::string describe() const = 0;
};

enum class SlcanRole { kHost, kDevice };

// Checks a spec and role without opening anything (a program's command line, before it
// starts): throws std::invalid_argument saying what was expected.
void check_can_port_spec(const std::string& spec, const std::string& role_override);

// role_override "host" / "device" / "" (SLCAN only: device on a pty, host on a serial port).
// `wrap` (optional) is given SLCAN's byte link and returns the link to use (a bad wire on
// purpose: io_adapters/link/impaired_link.h).
using ByteLinkWrap = std::function<std::unique_ptr<io::ByteLink>(std::unique_ptr<io::ByteLink>)>;
std::unique_ptr<CanPort> open_can_port(const std::string& spec, const std::string& role_override, int bitrate,
                                       int timeout_ms, const ByteLinkWrap& wrap = {});

}  // namespace evtol::can
