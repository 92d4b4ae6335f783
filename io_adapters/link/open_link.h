#pragma once
// A link from its command-line spec:
//   serial:DEVICE[:BAUD]   a serial port, raw 8N1 (default 921600 baud)
//   pty:PATH               the board end of a pseudo-terminal; PATH links to its slave
//   tcp-listen:HOST:PORT   the simulator side of PX4's convention (127.0.0.1:4560)
//   tcp:HOST:PORT          the autopilot side
//   udp:HOST:PORT          the simulator side of PX4's UDP mode (-u PORT): sends to the autopilot
//   udp-bind:HOST:PORT     the autopilot side: binds, answers the last sender
// parse_link_spec reads a spec without opening anything, so a program checks its command
// line before it starts (a bad --link exits 2, not from inside a reconnect loop).

#include <memory>
#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

struct LinkSpec {
  enum class Kind { kSerial, kPty, kTcpListen, kTcp, kUdp, kUdpBind };
  Kind kind = Kind::kSerial;
  std::string path_or_host;  // serial device, pty path or IPv4 host
  int number = 0;            // serial: baud; tcp/udp: port 1..65535; pty: unused
};

// Throws std::invalid_argument naming the spec and what was expected: an unknown kind, a
// port that is not wholly a number in 1..65535, a host
// that is not an IPv4 address, a baud rate the serial port cannot set, an
// empty device, path or host.
LinkSpec parse_link_spec(const std::string& spec);

// Throws LinkError when the link cannot be opened within timeout_ms.
std::unique_ptr<ByteLink> open_link(const LinkSpec& spec, int timeout_ms);

// parse_link_spec, then open_link.
std::unique_ptr<ByteLink> open_link(const std::string& spec, int timeout_ms);

}  // namespace evtol::io
