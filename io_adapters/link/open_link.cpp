#include "io_adapters/link/open_link.h"

#include <arpa/inet.h>

#include <charconv>
#include <stdexcept>

#include "io_adapters/link/pty_link.h"
#include "io_adapters/link/serial_port.h"
#include "io_adapters/link/tcp_link.h"
#include "io_adapters/link/udp_link.h"

namespace evtol::io {
namespace {

constexpr const char* kExpected =
    "expected serial:DEVICE[:BAUD], pty:PATH, tcp-listen:HOST:PORT, tcp:HOST:PORT, udp:HOST:PORT or "
    "udp-bind:HOST:PORT";

[[noreturn]] void bad(const std::string& spec, const std::string& what) {
  throw std::invalid_argument("link '" + spec + "': " + what);
}

// `text` wholly a decimal integer in [lo, hi].
int whole_number(const std::string& text, const std::string& spec, const char* what, int lo, int hi) {
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
    bad(spec, std::string(what) + " '" + text + "' is not a whole number in " + std::to_string(lo) + ".." +
                  std::to_string(hi));
  }
  return v;
}

// HOST:PORT
LinkSpec host_port(LinkSpec::Kind kind, const std::string& rest, const std::string& spec) {
  const auto c = rest.rfind(':');
  if (c == std::string::npos || c == 0) bad(spec, "expected HOST:PORT");
  in_addr address{};
  if (::inet_pton(AF_INET, rest.substr(0, c).c_str(), &address) != 1) {
    bad(spec, "host '" + rest.substr(0, c) + "' is not an IPv4 address (a.b.c.d)");
  }
  return {kind, rest.substr(0, c), whole_number(rest.substr(c + 1), spec, "port", 1, 65535)};
}

}  // namespace

LinkSpec parse_link_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (colon == std::string::npos || rest.empty()) bad(spec, kExpected);
  if (kind == "serial") {
    const auto c = rest.rfind(':');
    if (c == std::string::npos) return {LinkSpec::Kind::kSerial, rest, 921600};
    if (c == 0) bad(spec, "expected serial:DEVICE[:BAUD], the device is empty");
    const int baud = whole_number(rest.substr(c + 1), spec, "baud", 1, 1 << 30);
    if (!SerialPort::supported_baud(baud)) bad(spec, "baud " + std::to_string(baud) + " is not a termios rate");
    return {LinkSpec::Kind::kSerial, rest.substr(0, c), baud};
  }
  if (kind == "pty") return {LinkSpec::Kind::kPty, rest, 0};
  if (kind == "tcp-listen") return host_port(LinkSpec::Kind::kTcpListen, rest, spec);
  if (kind == "tcp") return host_port(LinkSpec::Kind::kTcp, rest, spec);
  if (kind == "udp") return host_port(LinkSpec::Kind::kUdp, rest, spec);
  if (kind == "udp-bind") return host_port(LinkSpec::Kind::kUdpBind, rest, spec);
  bad(spec, "unknown kind '" + kind + "' (serial, pty, tcp-listen, tcp, udp, udp-bind)");
}

std::unique_ptr<ByteLink> open_link(const LinkSpec& s, int timeout_ms) {
  switch (s.kind) {
    case LinkSpec::Kind::kSerial:
      return std::make_unique<SerialPort>(s.path_or_host, s.number);
    case LinkSpec::Kind::kPty:
      return std::make_unique<PtyLink>(s.path_or_host);
    case LinkSpec::Kind::kTcpListen:
      return TcpLink::listen(s.path_or_host, s.number, timeout_ms);
    case LinkSpec::Kind::kTcp:
      return TcpLink::connect(s.path_or_host, s.number, timeout_ms);
    case LinkSpec::Kind::kUdp:
      return UdpLink::to(s.path_or_host, s.number);
    case LinkSpec::Kind::kUdpBind:
      return UdpLink::bind(s.path_or_host, s.number);
  }
  throw std::logic_error("open_link: unknown link kind");
}

std::unique_ptr<ByteLink> open_link(const std::string& spec, int timeout_ms) {
  return open_link(parse_link_spec(spec), timeout_ms);
}

}  // namespace evtol::io
