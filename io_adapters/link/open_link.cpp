#include "io_adapters/link/open_link.h"

#include <stdexcept>

#include "io_adapters/link/pty_link.h"
#include "io_adapters/link/tcp_link.h"
#include "io_adapters/link/udp_link.h"
#include "io_adapters/link/serial_port.h"

namespace evtol::io {
namespace {

int number(const std::string& text, const std::string& spec, const char* what) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::invalid_argument("link '" + spec + "': " + what + " '" + text + "' is not a number");
  }
  return v;
}

// HOST:PORT
std::pair<std::string, int> host_port(const std::string& rest, const std::string& spec) {
  const auto c = rest.rfind(':');
  if (c == std::string::npos || c == 0) throw std::invalid_argument("link '" + spec + "': expected HOST:PORT");
  return {rest.substr(0, c), number(rest.substr(c + 1), spec, "port")};
}

}  // namespace

std::unique_ptr<ByteLink> open_link(const std::string& spec, int timeout_ms) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (colon == std::string::npos || rest.empty()) {
    throw std::invalid_argument("link '" + spec + "': expected serial:DEVICE[:BAUD], pty:PATH, tcp-listen:HOST:PORT, tcp:HOST:PORT, "
                                "udp:HOST:PORT or udp-bind:HOST:PORT");
  }
  if (kind == "serial") {
    const auto c = rest.rfind(':');
    if (c != std::string::npos && c > 0) {
      return std::make_unique<SerialPort>(rest.substr(0, c), number(rest.substr(c + 1), spec, "baud"));
    }
    return std::make_unique<SerialPort>(rest, 921600);
  }
  if (kind == "pty") return std::make_unique<PtyLink>(rest);
  if (kind == "tcp-listen") {
    const auto [host, port] = host_port(rest, spec);
    return TcpLink::listen(host, port, timeout_ms);
  }
  if (kind == "tcp") {
    const auto [host, port] = host_port(rest, spec);
    return TcpLink::connect(host, port, timeout_ms);
  }
  if (kind == "udp") {
    const auto [host, port] = host_port(rest, spec);
    return UdpLink::to(host, port);
  }
  if (kind == "udp-bind") {
    const auto [host, port] = host_port(rest, spec);
    return UdpLink::bind(host, port);
  }
  throw std::invalid_argument("link '" + spec + "': unknown kind '" + kind +
                              "' (serial, pty, tcp-listen, tcp, udp, udp-bind)");
}

}  // namespace evtol::io
