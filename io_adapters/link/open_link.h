#pragma once
// A link from its command-line spec:
//   serial:DEVICE[:BAUD]   a serial port, raw 8N1 (default 921600 baud)
//   pty:PATH               the board end of a pseudo-terminal; PATH links to its slave
//   tcp-listen:HOST:PORT   the simulator side of PX4's convention (127.0.0.1:4560)
//   tcp:HOST:PORT          the autopilot side
//   udp:HOST:PORT          the simulator side of PX4's UDP mode (-u PORT): sends to the autopilot
//   udp-bind:HOST:PORT     the autopilot side: binds, answers the last sender
// Throws std::invalid_argument for a malformed spec (saying what was expected) and
// LinkError when the link cannot be opened within timeout_ms.

#include <memory>
#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

std::unique_ptr<ByteLink> open_link(const std::string& spec, int timeout_ms);

}  // namespace evtol::io
